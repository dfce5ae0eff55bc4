// tests/portable/render_scenes.cpp: facet_render_scenes OUT_DIR renders every golden scene
// (tests/support/golden_scenes.h, the list the golden tests use) with 1, 2 and 8 worker threads
// through the real `facet render` command line, as OUT_DIR/NAME.tTHREADS.png. Scenes of the
// corpus are left out, loudly, when ../shared/corpus is absent.
//
// scripts/test.sh's portable stage runs it in builds for different -march levels and compilers
// and compares the PNG bytes (cmp): README's promise that pixels depend neither on the CPU nor
// on the thread count. Exit 0 when every scene rendered, 1 when one failed (with facet's
// message), 2 on a bad command line.
#include "frontends/cli/cli.h"
#include "tests/support/golden_scenes.h"

#include <filesystem>
#include <iostream>
#include <sstream>

int main(int argc, char** argv) {
    if (argc != 2) {
        std::cerr << "usage: facet_render_scenes OUT_DIR\n";
        return 2;
    }
    const std::filesystem::path outDir = argv[1];
    std::filesystem::create_directories(outDir);
    int rendered = 0, skipped = 0, failed = 0;
    for (const facet::test::GoldenScene& scene : facet::test::goldenScenes()) {
        if (scene.inCorpus && !std::filesystem::exists(facet::test::modelPath(scene))) {
            std::cout << "SKIPPED (no corpus): " << scene.name << "\n";
            ++skipped;
            continue;
        }
        for (const char* threads : {"1", "2", "8"}) {
            const std::string out = (outDir / (scene.name + ".t" + threads + ".png")).string();
            std::ostringstream messages;
            const int code = facet::runFacetCommandLine(
                facet::test::renderArguments(scene, out, {"--threads", threads}), messages,
                messages);
            if (code != scene.exitCode) {
                std::cerr << scene.name << " (" << threads << " threads) failed with exit " << code
                          << ":\n"
                          << messages.str();
                ++failed;
                continue;
            }
            ++rendered;
        }
    }
    std::cout << "facet_render_scenes: " << rendered << " pictures in " << outDir.string() << ", "
              << skipped << " scenes skipped, " << failed << " failed\n";
    return failed ? 1 : 0;
}
