// frontends/cli/stereo_options.h: the `facet render` options of stereo pictures and
// anti-aliasing, into ViewSettings::stereo (frontends/viewer/stereo_settings.h; the pictures:
// frontends/viewer/stereo.h).
//
// Contract
// - addStereoOptions() registers --stereo anaglyph|side-by-side, --anaglyph
//   red-blue|red-cyan|green-magenta, --pop in|out, --eye-separation S, --focal-distance F,
//   --anaglyph-colors, --stereo-method masks|accumulation, --cross-eyed and --anti-aliasing N
//   on `cmd`, writing into `line` (which must outlive the parse).
// - applyStereoOptions() (after the parse) fills settings.stereo, throwing CLI::ValidationError
//   naming the option (exit 2) for: S negative or not finite, F not positive or not finite;
//   --anaglyph, --pop, --anaglyph-colors or --stereo-method without --stereo anaglyph;
//   --cross-eyed without --stereo side-by-side; --eye-separation or --focal-distance without
//   --stereo. (--stereo with --camera-orthographic is refused by makeRenderRequest, which sees
//   both settings.)
//   Out-of-range N and unknown names are CLI11's own errors, naming the option too.
#pragma once

#include "frontends/cli/cli11_fwd.h"
#include "frontends/viewer/view_settings.h"

#include <string>

namespace facet {

struct StereoCommandLine {
    std::string stereo;
    std::string anaglyph = "red-blue";
    std::string pop = "in";
    float eyeSeparation = 0;
    float focalDistance = 0;
    bool anaglyphColors = false;
    std::string method = "masks";
    bool crossEyed = false;
    int antiAliasing = 1;

    CLI::Option* stereoOption = nullptr;
    CLI::Option* anaglyphOption = nullptr;
    CLI::Option* popOption = nullptr;
    CLI::Option* eyeSeparationOption = nullptr;
    CLI::Option* focalDistanceOption = nullptr;
    CLI::Option* anaglyphColorsOption = nullptr;
    CLI::Option* methodOption = nullptr;
    CLI::Option* crossEyedOption = nullptr;
};

void addStereoOptions(CLI::App& cmd, StereoCommandLine& line);

void applyStereoOptions(const StereoCommandLine& line, ViewSettings& settings);

} // namespace facet
