// frontends/cli/main.cpp: the `facet` executable, nothing but frontends/cli/cli.h's
// runFacetCommandLine() on the process's arguments and streams (tests call the same function
// in-process). One CLI11 subcommand per job: render (frontends/cli/render_command.h), info
// (info_command.h), convert (convert_command.h); the exit code is theirs (0 ok, 1 bad input,
// 2 bad command line).
#include "frontends/cli/cli.h"

#include <iostream>
#include <string>
#include <vector>

int main(int argc, char** argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
    return facet::runFacetCommandLine(args, std::cout, std::cerr);
}
