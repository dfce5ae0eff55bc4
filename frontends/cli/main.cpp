// frontends/cli/main.cpp: the `facet` executable. One CLI11 subcommand per job (render, info,
// convert); each registers its options with addXCommand(), is validated with makeXRequest()
// and runs with runX(), which returns the exit code (0 ok, 1 bad input, 2 bad command line).
// frontends/cli/cli.h puts them together.
#include "frontends/cli/cli.h"

#include <iostream>
#include <string>
#include <vector>

int main(int argc, char** argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
    return facet::runFacetCommandLine(args, std::cout, std::cerr);
}
