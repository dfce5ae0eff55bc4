#include "frontends/cli/cut_options.h"

#include "frontends/cli/option_checks.h"
#include "frontends/viewer/cut_sections.h"

#include <CLI/CLI.hpp>

namespace facet {

void addCutOptions(CLI::App& command, CutCommandLine& line) {
    command
        .add_option("--cut", line.cuts,
                    "Cut the model with a plane, keeping the part where A x + B y + C z + D >= 0 "
                    "in world coordinates (an STL's own; VRML after the transforms: the bounds "
                    "'facet info' prints): A,B,C,D, or xy, xz, yz (the plane z, y or x = the "
                    "bounding-box centre, keeping the smaller side), -xy, -xz, -yz (keeping the "
                    "larger side). Repeat for up to 6 planes (GL's user clip planes). Shapes and "
                    "lines are cut, a floor grid is not")
        ->allow_extra_args(false);
    line.offsetOption =
        command
            .add_option("--cut-offset", line.offset,
                        "Move every named --cut plane by D along +z (xy), +y (xz) or +x (yz)")
            ->check(finiteNumber());
    command.add_flag("--cut-cap", line.cap,
                     "Fill the cut faces in a flat colour so a section looks solid (stencil "
                     "parity: closed meshes; an open mesh's cap may be partial or spill)");
    line.capColorOption =
        command
            .add_option("--cut-cap-color", line.capColor,
                        "Cap colour R,G,B, each 0..1 (default: 0.6 x the diffuse colour of the "
                        "first shape's front material; implies --cut-cap)")
            ->delimiter(',')
            ->check(finiteNumberIn(0, 1, false, false));
    command.add_flag("--cut-hatch", line.hatch,
                     "Hatch the caps: 45-degree lines in the cut plane (between its two axes), "
                     "1 pixel wide, in 0.5 x the cap colour, every S model units, S the largest "
                     "1, 2 or 5 x 10^k not above the bounding-box diagonal / 20; implies "
                     "--cut-cap");
}

void applyCutOptions(const CutCommandLine& line, ViewSettings& settings) {
    CutSettings& cut = settings.cut;
    const bool capColorGiven = optionGiven(line.capColorOption);
    const bool offsetGiven = optionGiven(line.offsetOption);
    if (line.cuts.size() > std::size_t(kMaxClipPlanes))
        throw CLI::ValidationError("--cut", "at most " + std::to_string(kMaxClipPlanes) +
                                                " planes (GL's user clip planes), got " +
                                                std::to_string(line.cuts.size()));
    bool named = false;
    for (const std::string& text : line.cuts) {
        std::optional<CutPlaneChoice> choice = parseCutPlane(text);
        if (!choice)
            throw CLI::ValidationError(
                "--cut", "'" + text +
                             "' is not xy, xz, yz, -xy, -xz, -yz or A,B,C,D with finite numbers "
                             "and (A, B, C) not zero");
        named |= choice->kind != CutPlaneKind::Explicit;
        cut.planes.push_back(*choice);
    }
    const char* needsCut = line.hatch      ? "--cut-hatch"
                           : capColorGiven ? "--cut-cap-color"
                           : line.cap      ? "--cut-cap"
                           : offsetGiven   ? "--cut-offset"
                                           : nullptr;
    if (needsCut && line.cuts.empty()) throw CLI::ValidationError(needsCut, "needs a --cut plane");
    if (offsetGiven && !named)
        throw CLI::ValidationError("--cut-offset",
                                   "moves only named planes (xy, xz, yz, -xy, -xz, -yz); no "
                                   "--cut names one");
    cut.namedOffset = line.offset;
    cut.cap = line.cap || capColorGiven || line.hatch;
    cut.hatch = line.hatch;
    if (capColorGiven)
        cut.capColor = glm::vec3(line.capColor[0], line.capColor[1], line.capColor[2]);
}

} // namespace facet
