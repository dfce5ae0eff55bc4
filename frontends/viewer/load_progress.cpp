#include "frontends/viewer/load_progress.h"

#include "frontends/viewer/caption.h"

#include <algorithm>
#include <cmath>

namespace facet {

namespace {

// A filled rectangle: glScissor + glClear of the colour (4.1.2, 4.2.3).
void fillRect(Renderer& renderer, Framebuffer& fb, int x, int y, int width, int height,
              glm::vec3 color) {
    if (width <= 0 || height <= 0) return;
    PipelineState state;
    state.scissor = Scissor{true, x, y, width, height};
    ClearValues values;
    values.color = glm::vec4(color, 1.0f);
    renderer.clear(fb, kClearColor, values, state);
}

} // namespace

float loadFraction(const LoadProgress& progress) {
    if (progress.files <= 0) return 0.0f;
    return std::clamp(float(progress.done) / float(progress.files), 0.0f, 1.0f);
}

std::string loadProgressText(const LoadProgress& progress) {
    const std::size_t slash = progress.path.find_last_of('/');
    std::string text =
        "loading " +
        (slash == std::string::npos ? progress.path : progress.path.substr(slash + 1)) + " ...";
    if (progress.files > 1)
        text += " (" + std::to_string(std::min(progress.done + 1, progress.files)) + " of " +
                std::to_string(progress.files) + ")";
    return text;
}

ProgressBarLayout progressBarLayout(int width, int height) {
    ProgressBarLayout layout;
    layout.scale = std::max(1, height / 300);
    layout.width = std::max(1, std::min(600, width * 3 / 4));
    layout.height = 12 * layout.scale;
    layout.x = (width - layout.width) / 2;
    layout.y = (height - layout.height) / 2;
    layout.textLeft = layout.x;
    layout.textTop = layout.y + layout.height + (4 + kFontLineUnits) * layout.scale;
    return layout;
}

void drawLoadProgress(Renderer& renderer, Framebuffer& fb, const LoadProgress& progress,
                      double seconds) {
    const ProgressBarLayout bar = progressBarLayout(fb.width, fb.height);
    const int s = bar.scale;
    // A dark panel under the bar and the text, whatever the picture behind them.
    fillRect(renderer, fb, bar.x - 4 * s, bar.y - 4 * s, bar.width + 8 * s,
             bar.textTop - bar.y + 8 * s, kBarPanel);
    fillRect(renderer, fb, bar.x, bar.y, bar.width, bar.height, kBarFrame);
    const int inner = bar.width - 2 * s;
    const int filled = static_cast<int>(std::floor(float(inner) * loadFraction(progress)));
    fillRect(renderer, fb, bar.x + s, bar.y + s, filled, bar.height - 2 * s, kBarFill);
    if (progress.files > 0 && progress.done < progress.files) {
        // The current file's share of the bar, swept by a block a quarter of it wide.
        const int share = std::max(1, inner / progress.files);
        const int block = std::max(1, share / 4);
        const double phase = std::fmod(std::max(0.0, seconds), kSweepSeconds) / kSweepSeconds;
        const int at = filled + static_cast<int>(phase * double(share - block));
        fillRect(renderer, fb, bar.x + s + at, bar.y + s, std::min(block, inner - at),
                 bar.height - 2 * s, kBarSweep);
    }
    TextMesh mesh;
    appendText(mesh, fitText(loadProgressText(progress), fb.width / s - 2 * kTextMarginUnits),
               bar.textLeft, bar.textTop, s);
    drawText(renderer, fb, mesh, glm::vec3(1.0f));
    renderer.finish();
}

} // namespace facet
