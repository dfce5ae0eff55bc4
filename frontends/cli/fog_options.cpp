#include "frontends/cli/fog_options.h"

#include "frontends/cli/option_checks.h"

#include <CLI/CLI.hpp>

namespace facet {

void addFogOptions(CLI::App& render, FogCommandLine& line) {
    line.modeOption =
        render
            .add_option("--fog", line.mode,
                        "GL fog (3.10) by eye-space depth d: linear f = (end - d) / (end - start), "
                        "exp f = e^(-density d), exp2 f = e^(-(density d)^2); replaces the file's "
                        "VRML Fog; none: no fog, not even the file's")
            ->check(CLI::IsMember({"linear", "exp", "exp2", "none"}));
    line.startOption = render
                           .add_option("--fog-start", line.start,
                                       "linear: depth where fog begins (default: the depth of "
                                       "the nearest point of the model's bounding sphere)")
                           ->check(finiteNumber());
    line.endOption = render
                         .add_option("--fog-end", line.end,
                                     "linear: depth where fog is complete (default: the depth of "
                                     "the farthest point of the bounding sphere)")
                         ->check(finiteNumber());
    line.densityOption =
        render
            .add_option("--fog-density", line.density,
                        "exp, exp2: density > 0 (default: 1 / the farthest point's depth, so f = "
                        "1/e there)")
            ->check(finiteNumberIn(0, 3.0e38, true, false));
    line.colorOption = render
                           .add_option("--fog-color", line.color,
                                       "Fog colour R,G,B, each 0..1 (default: the background "
                                       "colour)")
                           ->delimiter(',')
                           ->check(finiteNumberIn(0, 1, false, false));
}

void applyFogOptions(const FogCommandLine& line, ViewSettings& settings) {
    const bool fog = optionGiven(line.modeOption);
    for (const CLI::Option* o :
         {line.startOption, line.endOption, line.densityOption, line.colorOption})
        if (optionGiven(o) && !fog)
            throw CLI::ValidationError(o->get_name(), "needs --fog linear|exp|exp2");
    if (!fog) return;
    FogSettings& f = settings.fog;
    if (line.mode == "none") {
        for (const CLI::Option* o :
             {line.startOption, line.endOption, line.densityOption, line.colorOption})
            if (optionGiven(o))
                throw CLI::ValidationError(o->get_name(), "needs --fog linear|exp|exp2, not none");
        f.none = true;
        return;
    }
    f.mode = line.mode == "linear" ? FogMode::Linear
             : line.mode == "exp"  ? FogMode::Exp
                                   : FogMode::Exp2;
    const bool linear = *f.mode == FogMode::Linear;
    for (const CLI::Option* o : {line.startOption, line.endOption})
        if (optionGiven(o) && !linear)
            throw CLI::ValidationError(o->get_name(), "applies to --fog linear only");
    if (optionGiven(line.densityOption) && linear)
        throw CLI::ValidationError("--fog-density", "applies to --fog exp and exp2 only");
    if (optionGiven(line.startOption)) f.start = line.start;
    if (optionGiven(line.endOption)) f.end = line.end;
    if (f.start && f.end && !(*f.end > *f.start))
        throw CLI::ValidationError("--fog-end", "must be greater than --fog-start");
    if (optionGiven(line.densityOption)) f.density = line.density;
    if (optionGiven(line.colorOption))
        f.color = glm::vec3(line.color[0], line.color[1], line.color[2]);
}

} // namespace facet
