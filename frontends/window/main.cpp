// frontends/window/main.cpp: the `facet` executable of a build with SDL2: frontends/cli/cli.h's
// runFacetCommandLine() on the process's arguments, with `facet view` run by the window
// (frontends/window/view_window.h). Without SDL2 the executable is frontends/cli/main.cpp's.
#include "frontends/cli/cli.h"
#include "frontends/window/view_window.h"

#include <iostream>
#include <string>
#include <vector>

int main(int argc, char** argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
    return facet::runFacetCommandLine(args, std::cout, std::cerr, facet::runView);
}
