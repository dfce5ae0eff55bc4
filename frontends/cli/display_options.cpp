#include "frontends/cli/display_options.h"

#include "frontends/cli/option_checks.h"

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace facet {

namespace {

std::vector<std::string> modeNames() {
    std::vector<std::string> names;
    for (int i = 0; i < kDisplayStyleCount; ++i) names.push_back(displayStyleName(DisplayStyle(i)));
    return names;
}

DisplayStyle styleOf(const std::string& mode) {
    for (int i = 0; i < kDisplayStyleCount; ++i)
        if (mode == displayStyleName(DisplayStyle(i))) return DisplayStyle(i);
    return DisplayStyle::Solid;
}

} // namespace

void addDisplayOptions(CLI::App& command, DisplayCommandLine& line) {
    std::string modes;
    for (const std::string& m : modeNames()) modes += (modes.empty() ? "" : "|") + m;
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
                            "more than --feature-angle, and open edges (STL and VRML alike)")
            ->capture_default_str()
            ->check(CLI::IsMember(modeNames()));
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
    command
        .add_option("--feature-angle", line.featureAngle,
                    "Crease angle in degrees of solid+edges, in (0, 180] (default 30 degrees): "
                    "an edge shared by two facets is drawn when their normals (from the corner "
                    "order) differ by more than it; open and non-manifold edges always are, and "
                    "at 180 only they are")
        ->capture_default_str()
        ->check(finiteNumberIn(0, 180, true, false));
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
    // The check reads a double; a positive value below the floats' range would be 0 here.
    if (!(line.featureAngle > 0))
        throw CLI::ValidationError("--feature-angle", "'" + std::to_string(line.featureAngle) +
                                                          "' is not a number in (0, 180]");
    mode.featureAngleDegrees = line.featureAngle;
}

} // namespace facet
