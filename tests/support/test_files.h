// tests/support/test_files.h: the file and command-line helpers several test files share.
//
// Contract
// - readText(): a whole file's bytes in a std::string (binary mode); "" when it cannot be read.
//   writeText(): writes `text` as the whole file (binary mode).
// - scratchPath(folder, name): testOutputPath(folder + "/" + name) (tests/support/
//   image_compare.h), its directory created.
// - runCapturing(entry, args): runs a command-line entry point (frontends/cli/cli.h's signature)
//   in-process and returns its exit code with what it printed on out and err.
// - Header-only; thread-safety: as the files and entry points used.
#pragma once

#include "tests/support/image_compare.h"

#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

namespace facet::test {

inline std::string readText(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

inline void writeText(const std::string& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

inline std::string scratchPath(const std::string& folder, const std::string& name) {
    std::string path = testOutputPath(folder + "/" + name);
    std::filesystem::create_directories(std::filesystem::path(path).parent_path());
    return path;
}

struct RunResult {
    int code = -1;
    std::string out, err;
};

using CommandLineEntry = int (*)(const std::vector<std::string>& args, std::ostream& out,
                                 std::ostream& err);

inline RunResult runCapturing(CommandLineEntry entry, const std::vector<std::string>& args) {
    std::ostringstream out, err;
    RunResult r;
    r.code = entry(args, out, err);
    r.out = out.str();
    r.err = err.str();
    return r;
}

} // namespace facet::test
