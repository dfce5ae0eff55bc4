// frontends/cli/main.cpp: the `facet` executable, nothing but frontends/cli/cli.h's
// runFacetCommandLine() on the process's arguments and streams (tests call the same function
// in-process). One CLI11 subcommand per job: render (frontends/cli/render_command.h), info
// (info_command.h), convert (convert_command.h), view; the exit code is theirs (0 ok, 1 bad input,
// 2 bad command line).
//
// `facet view` runs in another executable, `facet-view` (frontends/window/main.cpp), started from
// the directory of this one with the same arguments once they have parsed here: the window's
// libraries (SDL2 and the ~50 it loads: X11, Wayland, PulseAudio, ...) cost every `facet render`
// ~18 ms of start-up (of a 47 ms thumbnail) when they are linked in, and `facet` links none of
// them. A build without SDL2 has no facet-view, and `facet view` says so.
#include "frontends/cli/cli.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <unistd.h>
#include <vector>

namespace {

char** processArguments = nullptr;

#if defined(FACET_HAVE_WINDOW)
// The ViewRunner: exec facet-view beside this executable with this process's own arguments (it
// parses them again, the same way: frontends/cli is its command line too). Returns only on error.
int execWindow(const facet::ViewRequest&, std::ostream&, std::ostream& err) {
    std::error_code error;
    const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
    const std::filesystem::path window =
        (error ? std::filesystem::path(processArguments[0]) : self).parent_path() / "facet-view";
    std::cout.flush();
    ::execv(window.c_str(), processArguments);
    err << "facet view: cannot start " << window.string() << ": " << std::strerror(errno) << "\n";
    return 1;
}
#endif

} // namespace

int main(int argc, char** argv) {
    processArguments = argv;
    std::vector<std::string> args(argv + 1, argv + argc);
#if defined(FACET_HAVE_WINDOW)
    return facet::runFacetCommandLine(args, std::cout, std::cerr, execWindow);
#else
    return facet::runFacetCommandLine(args, std::cout, std::cerr);
#endif
}
