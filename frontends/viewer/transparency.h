// frontends/viewer/transparency.h: VRML Material transparency drawn as VRML browsers draw it
// with OpenGL 1.x: the opaque shapes first, then the transparent ones sorted back to front and
// blended.
//
// Contract
// - A draw is transparent (isTransparent) when its alpha is below 1: the lit material's
//   diffuse alpha (the reader's 1 - transparency, which GL lighting passes on as the fragment's
//   alpha, 2.14.1), or the current colour's when lighting is off. Draws with per-vertex
//   colours (colour material) count as opaque: their alpha comes from the colours. Scene lines
//   are transparent when their file material's diffuse alpha is below 1 (linesAlpha: that
//   alpha, drawn with the lines' unlit colour; 1 with --material / --color or no material).
// - Order (sortBackToFront): by the eye-space depth of the centre of the draw's bounding box
//   (its positions' box, through the draw's modelview), the farthest (most negative z_eye)
//   first; equal depths keep file order (shapes before lines, each in file order). The key is
//   a total order, so std::sort needs no allocation and the order is deterministic.
// - transparentPassState(): the draw's state for the transparent pass: depth test as before,
//   depth writes off (glDepthMask(FALSE)), blending SRC_ALPHA, ONE_MINUS_SRC_ALPHA with
//   FUNC_ADD (4.1.8), and the alpha channel masked (glColorMask(TRUE, TRUE, TRUE, FALSE)) so
//   the picture keeps the background's alpha and a PNG stays opaque.
// - Pure functions: thread-safe.
#pragma once

#include "formats/scene.h"
#include "raster/state.h"

#include <cstdint>
#include <glm/glm.hpp>
#include <span>
#include <vector>

namespace facet {

struct DrawSettings;

// One transparent draw waiting for the sorted pass.
struct TransparentDraw {
    float eyeDepth = 0; // z_eye of the bounding-box centre (negative in front of the eye)
    bool lines = false; // Scene::lines[index], else Scene::shapes[index]
    std::uint32_t index = 0;
};

bool isTransparent(const PipelineState& state);

float linesAlpha(const Scene& scene, const SceneLines& lines, const DrawSettings& settings);

// z_eye of the centre of the box around `positions` (0 for none).
float eyeDepthOfCentre(const glm::mat4& modelview, std::span<const glm::vec3> positions);

void sortBackToFront(std::vector<TransparentDraw>& draws);

PipelineState transparentPassState(const PipelineState& state);

} // namespace facet
