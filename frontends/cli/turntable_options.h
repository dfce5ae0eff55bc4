// frontends/cli/turntable_options.h: `facet render --turntable N [--turntable-delay MS]
// -o spin_%03d.png | -o spin.gif`, and writing its frames.
//
// Contract
// - addTurntableOptions() registers --turntable N (1..3600 frames; camera of each:
//   frontends/viewer/turntable.h) and --turntable-delay MS (GIF only: each frame's display time,
//   10..655350 ms, stored in hundredths of a second rounded to the nearest; default 100).
// - makeTurntableRequest(): frames 0 when --turntable is not given. With it, -o ending in
//   ".gif" (any case) writes one animated GIF (formats/io/gif_writer.h: fixed 6x7x6 colour cube,
//   loops forever); any other -o is a printf pattern holding exactly one integer conversion
//   (%d, %i or %u with optional flags -+ 0# and width, e.g. %03d; %% is a literal %), frame k
//   (0-based) written to the pattern formatted with k, each as a PNG. Throws
//   CLI::ValidationError naming --output for a pattern without exactly one such conversion (or
//   with any other %), naming --turntable without -o or with --benchmark, and naming
//   --turntable-delay given without a GIF output.
// - writeTurntable() renders the N frames with frontends/viewer/frame.h renderFrame and writes
//   them, every file through a temporary name and a rename (writePng, writeFileAtomically);
//   progress "frame k/N" on a terminal (frontends/cli/progress.h). Returns the exit code: 0, or
//   1 when rendering or writing failed (the message names the file); stdout gets "wrote FIRST
//   .. LAST (N frames, WxH)" or "wrote OUT.gif (N frames, WxH)".
// - Not thread-safe (CLI11 state; the Renderer's own threads render).
#pragma once

#include "formats/scene.h"
#include "frontends/cli/cli11_fwd.h"
#include "frontends/viewer/frame.h"
#include "frontends/viewer/view_settings.h"
#include "raster/framebuffer.h"
#include "raster/renderer.h"

#include <iosfwd>
#include <string>

namespace facet {

struct TurntableCommandLine {
    int frames = 0;
    int delayMilliseconds = 100;
    CLI::Option* framesOption = nullptr;
    CLI::Option* delayOption = nullptr;
};

struct TurntableRequest {
    int frames = 0; // 0: no turntable
    std::string output;
    bool gif = false;
    int delayCentiseconds = 10;
};

void addTurntableOptions(CLI::App& render, TurntableCommandLine& line);

TurntableRequest makeTurntableRequest(const TurntableCommandLine& line, const std::string& output,
                                      int benchmark);

// True when `pattern` holds exactly one integer conversion and no other (see above).
bool isFramePattern(const std::string& pattern);
std::string framePath(const std::string& pattern, int frame); // pattern must pass isFramePattern

int writeTurntable(const TurntableRequest& request, Renderer& renderer, const Scene& scene,
                   const ViewSettings& settings, int width, int height, FrameResources& resources,
                   Framebuffer& fb, std::ostream& out, std::ostream& err);

} // namespace facet
