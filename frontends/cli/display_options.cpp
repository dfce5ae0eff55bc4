#include "frontends/cli/display_options.h"

#include "frontends/cli/option_checks.h"

#include <CLI/CLI.hpp>

namespace facet {

namespace {

constexpr const char* kModes[] = {"solid", "wireframe", "points", "solid+edges", "solid+wireframe"};

DisplayStyle styleOf(const std::string& mode) {
    if (mode == "wireframe") return DisplayStyle::Wireframe;
    if (mode == "points") return DisplayStyle::Points;
    if (mode == "solid+edges") return DisplayStyle::SolidEdges;
    if (mode == "solid+wireframe") return DisplayStyle::SolidWireframe;
    return DisplayStyle::Solid;
}

} // namespace

void addDisplayOptions(CLI::App& command, DisplayCommandLine& line) {
    std::string modes;
    for (const char* m : kModes) modes += std::string(modes.empty() ? "" : "|") + m;
    line.modeOption =
        command
            .add_option("--mode", line.mode,
                        "Display mode " + modes +
                            ": wireframe / points are GL polygon modes, lit (every triangle "
                            "edge of an STL, every polygon edge of a VRML shape); "
                            "solid+wireframe: the solid with polygon offset (factor 1, units 1; "
                            "o = max(|dz/dx|, |dz/dy|) + 2^-24 in window depth), then every "
                            "polygon edge in --edge-color, unlit, untextured; solid+edges: the "
                            "same solid, then only the feature edges: where two facets meet at "
                            "more than 30 degrees, and open edges (STL and VRML alike)")
            ->capture_default_str()
            ->check(CLI::IsMember(std::vector<std::string>(std::begin(kModes), std::end(kModes))));
    command.add_flag("-e,--edges", line.edges, "Same as --mode solid+edges");
    command
        .add_option("--line-width", line.lineWidth,
                    "Width in pixels of the lines the mode draws (wireframe and edges), in "
                    "(0, 255], rounded to an integer, at least 1")
        ->capture_default_str()
        ->check(finiteNumberIn(0, 255, true, false));
    command
        .add_option("--point-size", line.pointSize,
                    "Size in pixels of the points of --mode points, in (0, 255], rounded to an "
                    "integer, at least 1")
        ->capture_default_str()
        ->check(finiteNumberIn(0, 255, true, false));
    command
        .add_option("--edge-color", line.edgeColor,
                    "Colour R,G,B (each 0..1) of the edges of solid+edges and solid+wireframe "
                    "(default: black)")
        ->delimiter(',')
        ->check(finiteNumberIn(0, 1, false, false));
}

void applyDisplayOptions(const DisplayCommandLine& line, ViewSettings& settings) {
    DisplayMode& mode = settings.display;
    const bool modeGiven = optionGiven(line.modeOption);
    if (line.edges && modeGiven && line.mode != "solid+edges")
        throw CLI::ValidationError("--edges", "-e/--edges is --mode solid+edges; it contradicts "
                                              "--mode " +
                                                  line.mode);
    mode.style = line.edges ? DisplayStyle::SolidEdges : styleOf(line.mode);
    mode.lineWidth = line.lineWidth;
    mode.pointSize = line.pointSize;
    mode.edgeColor = {line.edgeColor[0], line.edgeColor[1], line.edgeColor[2]};
}

} // namespace facet
