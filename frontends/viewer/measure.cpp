#include "frontends/viewer/measure.h"

#include "formats/scene_view.h"
#include "frontends/viewer/scene_draw.h"
#include "frontends/viewer/view_controller.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace facet {

namespace {

glm::mat4 cellMatrix(const Camera& camera, int width, int height) {
    const float aspect = static_cast<float>(width) / static_cast<float>(height);
    return projectionMatrix(camera, aspect) * viewMatrix(camera);
}

CellPoint toWindow(glm::vec4 clip, int width, int height) {
    const glm::vec3 ndc = glm::vec3(clip) / clip.w;
    return CellPoint{glm::vec2((ndc.x + 1.0f) * 0.5f * static_cast<float>(width),
                               (ndc.y + 1.0f) * 0.5f * static_cast<float>(height)),
                     (ndc.z + 1.0f) * 0.5f};
}

// Whether the frame shows a vertex at window position `p` (see the header).
bool shownAt(const Framebuffer& fb, const CellRect& cell, const CellPoint& p) {
    if (!(p.depth >= 0.0f && p.depth <= 1.0f)) return false; // outside near..far (2.12)
    const int x = static_cast<int>(std::floor(p.window.x));
    const int y = static_cast<int>(std::floor(p.window.y));
    if (x < 0 || y < 0 || x >= cell.width || y >= cell.height) return false;
    float low = 1.0f, high = 0.0f;
    for (int j = std::max(0, y - 1); j <= std::min(cell.height - 1, y + 1); ++j)
        for (int i = std::max(0, x - 1); i <= std::min(cell.width - 1, x + 1); ++i) {
            const float d = fb.depthAt(cell.x + i, cell.y + j);
            low = std::min(low, d);
            high = std::max(high, d);
        }
    return p.depth <= fb.depthAt(cell.x + x, cell.y + y) + (high - low) + kSnapDepthTolerance;
}

bool keptByPlanes(glm::vec3 world, std::span<const glm::vec4> planes) {
    for (const glm::vec4& plane : planes)
        if (glm::dot(plane, glm::vec4(world, 1.0f)) < 0.0f) return false;
    return true;
}

// snprintf, not string concatenation: GCC 12 warns falsely (-Wrestrict) inside operator+.
std::string format(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", v);
    return text;
}

std::string triple(glm::dvec3 v) {
    char text[112];
    std::snprintf(text, sizeof text, "(%.6g, %.6g, %.6g)", v.x, v.y, v.z);
    return text;
}

} // namespace

std::optional<CellPoint> projectToCell(const Camera& camera, int width, int height,
                                       glm::vec3 world) {
    const glm::vec4 clip = cellMatrix(camera, width, height) * glm::vec4(world, 1.0f);
    if (!(clip.w > 0.0f)) return std::nullopt;
    return toWindow(clip, width, height);
}

std::optional<glm::vec3> nearestVertexOnScreen(const Scene& scene, const Camera& camera,
                                               const Framebuffer& fb, const CellRect& cell,
                                               glm::vec2 point, float radiusPixels,
                                               std::span<const glm::vec4> clipPlanes) {
    if (cell.width <= 0 || cell.height <= 0) return std::nullopt;
    std::vector<ShapeView> views;
    if (!scene.viewNodes.empty()) views = resolveView(scene, sceneViewer(camera));
    const glm::mat4 viewProjection = cellMatrix(camera, cell.width, cell.height);
    const float halfWidth = 0.5f * static_cast<float>(cell.width);
    // The early test on x uses a radius one pixel larger, so that rounding in its form
    // (no division) never rejects a vertex the exact test below would keep.
    const float coarseRadius = radiusPixels + 1.0f;
    const float radius2 = radiusPixels * radiusPixels;
    std::optional<glm::vec3> best;
    float bestDistance2 = 0.0f, bestDepth = 0.0f;
    for (std::size_t s = 0; s < scene.shapes.size(); ++s) {
        const Shape& shape = scene.shapes[s];
        if (!views.empty() && !views[s].drawn) continue;
        if (views.empty() && !drawnWithoutViewer(scene, shape)) continue;
        if (shape.mesh >= scene.meshes.size()) continue;
        const glm::mat4 toWorld = views.empty() ? shape.transform : views[s].transform;
        const glm::mat4 m = viewProjection * toWorld;
        // Row 0 and row 3 of m (glm is column-major): clip x and w.
        const glm::vec4 rowX(m[0][0], m[1][0], m[2][0], m[3][0]);
        const glm::vec4 rowW(m[0][3], m[1][3], m[2][3], m[3][3]);
        for (const glm::vec3& p : scene.meshes[shape.mesh].positions) {
            const float w = rowW.x * p.x + rowW.y * p.y + rowW.z * p.z + rowW.w;
            if (!(w > 0.0f)) continue;
            const float x = rowX.x * p.x + rowX.y * p.y + rowX.z * p.z + rowX.w;
            // |window x - point.x| <= r, multiplied by w > 0: no division for most vertices.
            if (std::abs(x * halfWidth + w * (halfWidth - point.x)) > coarseRadius * w) continue;
            const CellPoint at = toWindow(m * glm::vec4(p, 1.0f), cell.width, cell.height);
            const glm::vec2 d = at.window - point;
            const float distance2 = d.x * d.x + d.y * d.y;
            if (!(distance2 <= radius2)) continue;
            if (best && (distance2 > bestDistance2 ||
                         (distance2 == bestDistance2 && !(at.depth < bestDepth))))
                continue;
            const glm::vec3 world = glm::vec3(toWorld * glm::vec4(p, 1.0f));
            if (!shownAt(fb, cell, at) || !keptByPlanes(world, clipPlanes)) continue;
            best = world;
            bestDistance2 = distance2;
            bestDepth = at.depth;
        }
    }
    return best;
}

std::optional<glm::vec3> pickMeasurePoint(const Scene& scene, const Camera& camera,
                                          const Framebuffer& fb, const CellRect& cell,
                                          glm::ivec2 pixel, bool snap,
                                          std::span<const glm::vec4> clipPlanes) {
    if (pixel.x < 0 || pixel.y < 0 || pixel.x >= cell.width || pixel.y >= cell.height)
        return std::nullopt;
    if (snap)
        if (std::optional<glm::vec3> vertex = nearestVertexOnScreen(
                scene, camera, fb, cell, glm::vec2(pixel) + 0.5f, kSnapRadiusPixels, clipPlanes))
            return vertex;
    return unprojectDepth(camera, pixel.x, pixel.y, fb.depthAt(cell.x + pixel.x, cell.y + pixel.y),
                          cell.width, cell.height);
}

MeasuredDistance measureDistance(glm::vec3 from, glm::vec3 to) {
    MeasuredDistance m;
    m.delta = glm::dvec3(to) - glm::dvec3(from);
    m.distance = std::sqrt(m.delta.x * m.delta.x + m.delta.y * m.delta.y + m.delta.z * m.delta.z);
    return m;
}

std::string measurementText(glm::vec3 from, glm::vec3 to) {
    const MeasuredDistance m = measureDistance(from, to);
    std::string text = "distance ";
    text += format(m.distance);
    text += ' ';
    text += triple(m.delta);
    text += " from ";
    text += triple(glm::dvec3(from));
    text += " to ";
    text += triple(glm::dvec3(to));
    return text;
}

std::string measurementLabel(glm::vec3 from, glm::vec3 to) {
    const MeasuredDistance m = measureDistance(from, to);
    std::string text = format(m.distance);
    text += ' ';
    text += triple(m.delta);
    return text;
}

} // namespace facet
