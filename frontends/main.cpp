// frontends/main.cpp: the `facet` executable. One CLI11 subcommand per job; each subcommand
// registers its options with addXCommand(), is validated with makeXRequest() and runs with
// runX(), which returns the exit code (0 ok, 1 bad input, 2 bad command line).
#include "frontends/render_command.h"

#include <CLI/CLI.hpp>
#include <iostream>

int main(int argc, char** argv) {
    CLI::App app{"facet: STL and VRML models on a CPU OpenGL 1.x pipeline", "facet"};
    app.require_subcommand(1);

    facet::RenderCommandLine renderLine;
    CLI::App* render = facet::addRenderCommand(app, renderLine);

    facet::RenderRequest renderRequest;
    try {
        app.parse(argc, argv);
        if (render->parsed()) renderRequest = facet::makeRenderRequest(renderLine);
    } catch (const CLI::ParseError& e) {
        return facet::parseErrorExitCode(app, e, std::cout, std::cerr);
    }
    if (render->parsed()) return facet::runRender(renderRequest, std::cout, std::cerr);
    return 2;
}
