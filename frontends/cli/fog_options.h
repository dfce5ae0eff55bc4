// frontends/cli/fog_options.h: `facet render --fog linear|exp|exp2|none` and its parameters, into
// frontends/viewer/fog_settings.h FogSettings.
//
// Contract
// - addFogOptions() registers --fog, --fog-start, --fog-end, --fog-density, --fog-color on the
//   render subcommand; applyFogOptions() fills ViewSettings::fog after the parse. Options not
//   given stay unset, so fog_settings.h's defaults apply (from the camera and the bounding
//   sphere). --fog none: no fog, the file's VRML Fog included (FogSettings::none).
// - Bad values exit 2 naming the option: --fog not one of the four words; --fog-start or
//   --fog-end not a finite number; --fog-density not a finite number > 0; --fog-color not three
//   numbers in [0, 1] (CLI11 validators). applyFogOptions() throws CLI::ValidationError for:
//   any --fog-* without --fog; --fog-start / --fog-end with a mode other than linear;
//   --fog-density with linear; any --fog-* with --fog none; --fog-end <= --fog-start when both
//   are given.
// - Not thread-safe (CLI11 parsing state).
#pragma once

#include "frontends/cli/cli11_fwd.h"
#include "frontends/viewer/view_settings.h"

#include <array>
#include <string>

namespace facet {

struct FogCommandLine {
    std::string mode;
    float start = 0.0f;
    float end = 1.0f;
    float density = 1.0f;
    std::array<float, 3> color{0, 0, 0};

    CLI::Option* modeOption = nullptr;
    CLI::Option* startOption = nullptr;
    CLI::Option* endOption = nullptr;
    CLI::Option* densityOption = nullptr;
    CLI::Option* colorOption = nullptr;
};

void addFogOptions(CLI::App& render, FogCommandLine& line);
void applyFogOptions(const FogCommandLine& line, ViewSettings& settings);

} // namespace facet
