// bench/write_bench_models.cpp: writes the generated models of bench/bench_models.h to files,
// for the whole-process figures of bench/process_bench.sh:
//     write_bench_models DIR   ->  DIR/torus-binary.stl, DIR/torus-ascii.stl, DIR/sheet.wrl,
//                                 DIR/torus-1k.stl
// Exit status 1 (with a message) when a file cannot be written.
#include "bench/bench_models.h"

#include <cstdio>
#include <string>

namespace {

bool writeFile(const std::string& path, const void* data, std::size_t size) {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return false;
    bool ok = std::fwrite(data, 1, size, f) == size;
    return std::fclose(f) == 0 && ok;
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: write_bench_models DIR\n");
        return 1;
    }
    const std::string dir = argv[1];
    const auto& binary = bench::binaryStl();
    const auto& ascii = bench::asciiStl();
    const auto& vrml = bench::vrmlText();
    const auto& small = bench::smallBinaryStl();
    struct Output {
        std::string path;
        const void* data;
        std::size_t size;
    } outputs[] = {{dir + "/torus-binary.stl", binary.data(), binary.size()},
                   {dir + "/torus-ascii.stl", ascii.data(), ascii.size()},
                   {dir + "/sheet.wrl", vrml.data(), vrml.size()},
                   {dir + "/torus-1k.stl", small.data(), small.size()}};
    for (const Output& o : outputs) {
        if (!writeFile(o.path, o.data, o.size)) {
            std::fprintf(stderr, "write_bench_models: cannot write %s\n", o.path.c_str());
            return 1;
        }
        std::printf("%s %zu bytes\n", o.path.c_str(), o.size);
    }
    return 0;
}
