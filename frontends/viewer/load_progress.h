// frontends/viewer/load_progress.h: the progress bar the window shows while models load in the
// background (frontends/window/model_loader.h), drawn by Facet's rasterizer.
//
// Contract
// - LoadProgress is one batch of files being loaded (a command line, a drop): `done` of
//   `files` read, `path` the one being read now. The readers do not report how far into a
//   file they are, so the bar advances file by file, and a block sweeps through the current
//   file's share once every kSweepSeconds so that the window visibly works on it.
// - loadFraction(): done / files, in [0, 1] (0 for an empty batch).
// - loadProgressText(): "loading NAME ..." with " (K of N)" when N > 1, NAME the file name.
// - progressBarLayout(): the bar centred in a framebuffer of width x height (GL rows, y up):
//   3/4 of the width (at most 600 pixels, at least 1), 12 * scale rows high, scale =
//   max(1, height / 300); the text's top 4 * scale rows above the bar.
// - drawLoadProgress(): over `fb` (nothing else changed): a kBarPanel panel 4 * scale pixels
//   around the bar and the text, the bar's frame in kBarFrame, the
//   loaded part in kBarFill, the sweeping block (`seconds` since the batch began) in
//   kBarSweep, and the text in white above it; one renderer.finish(). Scissored clears
//   (4.1.2, 4.2.3) and caption.h's drawText: the same pixels for every thread count.
// - Thread-safe except drawLoadProgress (one Renderer per thread).
#pragma once

#include "raster/framebuffer.h"
#include "raster/renderer.h"

#include <glm/glm.hpp>
#include <string>

namespace facet {

inline constexpr glm::vec3 kBarPanel{0.1f, 0.1f, 0.1f};
inline constexpr glm::vec3 kBarFrame{0.35f, 0.35f, 0.35f};
inline constexpr glm::vec3 kBarFill{0.25f, 0.55f, 0.95f};
inline constexpr glm::vec3 kBarSweep{0.6f, 0.75f, 1.0f};
inline constexpr double kSweepSeconds = 1.5;

struct LoadProgress {
    std::string path; // the file being read
    int done = 0;     // files of the batch read
    int files = 0;    // 0: nothing is loading
};

struct ProgressBarLayout {
    int x = 0, y = 0, width = 1, height = 1; // the bar, GL window pixels
    int textLeft = 0, textTop = 0, scale = 1;
};

float loadFraction(const LoadProgress& progress);
std::string loadProgressText(const LoadProgress& progress);
ProgressBarLayout progressBarLayout(int width, int height);
void drawLoadProgress(Renderer& renderer, Framebuffer& fb, const LoadProgress& progress,
                      double seconds);

} // namespace facet
