#include "frontends/cli/stereo_options.h"

#include "frontends/cli/option_checks.h"

#include <CLI/CLI.hpp>
#include <cmath>

namespace facet {

void addStereoOptions(CLI::App& cmd, StereoCommandLine& line) {
    line.stereoOption =
        cmd.add_option("--stereo", line.stereo,
                       "Stereo picture: anaglyph (both eyes in one image, through coloured "
                       "glasses) or side-by-side (the two eye images next to each other, left "
                       "eye left, at twice the --resolution width). Eyes at the camera position "
                       "-/+ S/2 along the screen's right, looking at the focal point -/+ S/2, "
                       "off-axis frustums meeting at the focal distance F")
            ->check(CLI::IsMember({"anaglyph", "side-by-side"}));
    line.anaglyphOption =
        cmd.add_option("--anaglyph", line.anaglyph,
                       "Anaglyph glasses, left lens first: red-blue (the thesis'), red-cyan "
                       "(cyan = green + blue) or green-magenta (magenta = red + blue)")
            ->capture_default_str()
            ->check(CLI::IsMember({"red-blue", "red-cyan", "green-magenta"}));
    line.popOption = cmd.add_option("--pop", line.pop,
                                    "in: the left eye drawn in the first colour, the right eye in "
                                    "the second; out: swapped")
                         ->capture_default_str()
                         ->check(CLI::IsMember({"in", "out"}));
    line.eyeSeparationOption = cmd.add_option("--eye-separation", line.eyeSeparation,
                                              "Eye separation S in model units (default: F / 20)");
    line.focalDistanceOption = cmd.add_option(
        "--focal-distance", line.focalDistance,
        "Distance F of the plane where the eyes' views agree (default: the distance from the "
        "camera position to its focal point)");
    line.anaglyphColorsOption =
        cmd.add_flag("--anaglyph-colors", line.anaglyphColors,
                     "Keep the surface colours in an anaglyph (default: every material colour and "
                     "texel becomes its luma 0.299 R + 0.587 G + 0.114 B, grey)");
    line.methodOption =
        cmd.add_option("--stereo-method", line.method,
                       "How an anaglyph's eyes are merged: masks (glColorMask per eye) or "
                       "accumulation (LOAD / ACCUM / RETURN, as the thesis did); the same pixels")
            ->capture_default_str()
            ->check(CLI::IsMember({"masks", "accumulation"}));
    line.crossEyedOption = cmd.add_flag("--cross-eyed", line.crossEyed,
                                        "Side-by-side: the right eye's image on the left");
    cmd.add_option("--anti-aliasing", line.antiAliasing,
                   "N jittered frames merged in the accumulation buffer (the Red Book's method: "
                   "ACCUM 1/N each, then RETURN 1); frame i moved by (h2(i+1) - 1/2, h3(i+1) - "
                   "1/2) pixels, h_b the base-b Halton radical inverse. 1: off, GL-exact")
        ->capture_default_str()
        ->check(CLI::Range(1, kMaxAntiAliasingFrames));
}

void applyStereoOptions(const StereoCommandLine& line, ViewSettings& settings) {
    StereoSettings& s = settings.stereo;
    s.antiAliasing = line.antiAliasing;
    const bool stereo = optionGiven(line.stereoOption);
    const bool anaglyph = stereo && line.stereo == "anaglyph";
    auto requireAnaglyph = [&](const CLI::Option* o, const char* name) {
        if (optionGiven(o) && !anaglyph)
            throw CLI::ValidationError(name, "needs --stereo anaglyph");
    };
    requireAnaglyph(line.anaglyphOption, "--anaglyph");
    requireAnaglyph(line.popOption, "--pop");
    requireAnaglyph(line.anaglyphColorsOption, "--anaglyph-colors");
    requireAnaglyph(line.methodOption, "--stereo-method");
    if (optionGiven(line.crossEyedOption) && !(stereo && line.stereo == "side-by-side"))
        throw CLI::ValidationError("--cross-eyed", "needs --stereo side-by-side");
    if (optionGiven(line.eyeSeparationOption)) {
        if (!stereo) throw CLI::ValidationError("--eye-separation", "needs --stereo");
        if (!std::isfinite(line.eyeSeparation) || line.eyeSeparation < 0)
            throw CLI::ValidationError("--eye-separation", "must be a finite number >= 0, got " +
                                                               std::to_string(line.eyeSeparation));
        s.eyeSeparation = line.eyeSeparation;
    }
    if (optionGiven(line.focalDistanceOption)) {
        if (!stereo) throw CLI::ValidationError("--focal-distance", "needs --stereo");
        if (!std::isfinite(line.focalDistance) || !(line.focalDistance > 0))
            throw CLI::ValidationError("--focal-distance", "must be a finite number > 0, got " +
                                                               std::to_string(line.focalDistance));
        s.focalDistance = line.focalDistance;
    }
    if (!stereo) return;
    s.mode = anaglyph ? StereoMode::Anaglyph : StereoMode::SideBySide;
    s.glasses = line.anaglyph == "red-cyan"        ? AnaglyphGlasses::RedCyan
                : line.anaglyph == "green-magenta" ? AnaglyphGlasses::GreenMagenta
                                                   : AnaglyphGlasses::RedBlue;
    s.pop = line.pop == "out" ? StereoPop::Out : StereoPop::In;
    s.keepColors = line.anaglyphColors;
    s.method = line.method == "accumulation" ? StereoMethod::Accumulation : StereoMethod::Masks;
    s.crossEyed = line.crossEyed;
}

} // namespace facet
