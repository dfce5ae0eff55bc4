#include "frontends/viewer/transparency.h"

#include "frontends/viewer/scene_draw.h"

#include <algorithm>

namespace facet {

bool isTransparent(const PipelineState& state) {
    if (state.colorMaterial) return false;
    const float alpha = state.lighting ? state.frontMaterial.diffuse.a : state.currentColor.a;
    return alpha < 1.0f;
}

float linesAlpha(const Scene& scene, const SceneLines& lines, const DrawSettings& settings) {
    if (settings.overrideFileMaterials || !lines.material ||
        *lines.material >= scene.materials.size())
        return 1.0f;
    return scene.materials[*lines.material].diffuse.a;
}

float eyeDepthOfCentre(const glm::mat4& modelview, std::span<const glm::vec3> positions) {
    if (positions.empty()) return 0.0f;
    glm::vec3 lo = positions.front(), hi = positions.front();
    for (const glm::vec3& p : positions) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    const glm::vec3 centre = 0.5f * (lo + hi);
    return (modelview * glm::vec4(centre, 1.0f)).z;
}

void sortBackToFront(std::vector<TransparentDraw>& draws) {
    std::sort(draws.begin(), draws.end(), [](const TransparentDraw& a, const TransparentDraw& b) {
        if (a.eyeDepth != b.eyeDepth) return a.eyeDepth < b.eyeDepth; // farthest first
        if (a.lines != b.lines) return !a.lines;                      // shapes first
        return a.index < b.index;
    });
}

PipelineState transparentPassState(const PipelineState& state) {
    PipelineState out = state;
    out.depthMask = false;
    out.colorMask.a = false;
    out.blend.enabled = true;
    out.blend.src = BlendFactor::SrcAlpha;
    out.blend.dst = BlendFactor::OneMinusSrcAlpha;
    out.blend.equation = BlendEquation::Add;
    return out;
}

} // namespace facet
