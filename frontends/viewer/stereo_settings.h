// frontends/viewer/stereo_settings.h: what the user chose for stereo pictures and anti-aliasing
// (ViewSettings::stereo, frontends/viewer/view_settings.h), filled by `facet render --stereo*
// --anti-aliasing` (frontends/cli/stereo_options.h) or a window.
//
// Contract
// - The defaults draw as without stereo: mode Off, antiAliasing 1 (one frame, GL-exact).
// - eyeSeparation and focalDistance unset: F = the distance from the camera position to its
//   focal point, S = F / 20 (frontends/viewer/stereo.h resolves them for a camera).
// - Anaglyph pictures draw every surface in the grey of its colour's luminance unless
//   keepColors; side-by-side pictures keep the colours.
// - Plain data: thread-safe to copy and read.
#pragma once

#include <optional>

namespace facet {

enum class StereoMode { Off, Anaglyph, SideBySide };
enum class AnaglyphGlasses { RedBlue, RedCyan, GreenMagenta }; // left lens, right lens
enum class StereoPop { In, Out };
enum class StereoMethod { Masks, Accumulation };

inline constexpr int kMaxAntiAliasingFrames = 16;

struct StereoSettings {
    StereoMode mode = StereoMode::Off;
    AnaglyphGlasses glasses = AnaglyphGlasses::RedBlue;
    StereoPop pop = StereoPop::In;
    std::optional<float> eyeSeparation; // S, world units; unset: F / 20
    std::optional<float> focalDistance; // F, world units; unset: |focal point - position|
    bool keepColors = false;            // --anaglyph-colors
    StereoMethod method = StereoMethod::Masks;
    bool crossEyed = false; // side-by-side: the right eye's image on the left
    int antiAliasing = 1;   // jittered frames merged in the accumulation buffer, 1..16
};

} // namespace facet
