// frontends/cli/texture_options.h: `facet render --texture IMAGE [--texture-mapping M]
// [--texture-repeat K]`, an image wrapped around any model (frontends/viewer/model_texture.h,
// the formulas in frontends/viewer/texture_mapping.h).
//
// Contract
// - addTextureOptions() registers the three options on the render subcommand; their help text
//   gives the defaults and formulas. applyTextureOptions() fills ViewSettings::texture after the
//   parse, throwing CLI::ValidationError naming the option (exit 2): an empty --texture,
//   --texture-mapping or --texture-repeat without --texture. CLI11's checks catch an unknown
//   mapping and a repeat that is not a finite number in (0, 10000].
// - prepareTextureImage() reads the image (and prepares the mapping) before the first frame, so
//   that a missing, unreadable, truncated or oversized image (formats/texture_file.h) is an
//   error of its own: the message names the image, and the caller exits 1. True when there is
//   none or it is ready.
// - Not thread-safe (CLI11 targets).
#pragma once

#include "formats/scene.h"
#include "frontends/cli/cli11_fwd.h"
#include "frontends/viewer/frame.h"
#include "frontends/viewer/view_settings.h"

#include <iosfwd>
#include <string>

namespace facet {

struct TextureCommandLine {
    std::string image;
    std::string mapping;
    float repeat = 1.0f;
    CLI::Option* imageOption = nullptr;
    CLI::Option* mappingOption = nullptr;
    CLI::Option* repeatOption = nullptr;
};

void addTextureOptions(CLI::App& command, TextureCommandLine& line);
void applyTextureOptions(const TextureCommandLine& line, ViewSettings& settings);

bool prepareTextureImage(const Scene& scene, const ViewSettings& settings,
                         FrameResources& resources, std::ostream& err);

} // namespace facet
