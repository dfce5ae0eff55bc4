// frontends/window/main.cpp: the `facet-view` executable of a build with SDL2, which `facet view`
// starts (frontends/cli/main.cpp, with the same arguments): frontends/cli/cli.h's
// runFacetCommandLine() on the process's arguments, with `facet view` run by the window
// (frontends/window/view_window.h). It takes the other subcommands too, as `facet` does.
#include "frontends/cli/cli.h"
#include "frontends/window/view_window.h"

#include <iostream>
#include <string>
#include <vector>

int main(int argc, char** argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
    return facet::runFacetCommandLine(args, std::cout, std::cerr, facet::runView);
}
