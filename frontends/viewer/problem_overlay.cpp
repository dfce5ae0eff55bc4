#include "frontends/viewer/problem_overlay.h"

#include "frontends/viewer/caption.h"
#include "frontends/viewer/measure_overlay.h"
#include "raster/state.h"

#include <algorithm>
#include <glm/gtc/matrix_transform.hpp>
#include <limits>
#include <numeric>

namespace facet {

namespace {

// glOrtho over the whole framebuffer, one pixel per unit (as caption.h drawText).
PipelineState pixelState(const Framebuffer& fb, glm::vec3 color) {
    PipelineState state;
    state.viewport = Viewport{0, 0, fb.width, fb.height, 0.0f, 1.0f};
    state.projection = glm::ortho(0.0f, static_cast<float>(fb.width), 0.0f,
                                  static_cast<float>(fb.height), -1.0f, 1.0f);
    state.currentColor = glm::vec4(color, 1.0f);
    return state;
}

// Clip z' = z - 2 shift w: window depth (z_ndc + 1) / 2 moves `shift` towards the eye, x, y
// and w unchanged (the same pixels); GL's depth range could do it only as a scale.
glm::mat4 towardsEye(float shift) {
    glm::mat4 m(1.0f);
    m[3][2] = -2.0f * shift; // column 3 (w), row 2 (z)
    return m;
}

void appendRect(std::vector<glm::vec3>& triangles, float left, float bottom, float right,
                float top) {
    const glm::vec3 a(left, bottom, 0), b(right, bottom, 0), c(right, top, 0), d(left, top, 0);
    triangles.insert(triangles.end(), {a, b, c, a, c, d});
}

void drawLegend(Renderer& renderer, Framebuffer& fb, const ProblemOverlay& overlay,
                std::span<const std::uint32_t> sequence) {
    const int s = labelScale(fb.width, fb.height);
    std::vector<std::string> lines;
    std::vector<glm::vec3> colors;
    int widest = 0;
    for (const ProblemLayer& layer : overlay.layers) {
        if (layer.count == 0) continue;
        lines.push_back(std::string(problemName(layer.rule)) + ": " + std::to_string(layer.count));
        colors.push_back(problemColor(layer.rule));
        widest = std::max(widest, textWidth(lines.back()));
    }
    constexpr int kSwatchUnits = 7, kGapUnits = 3;
    const int m = kTextMarginUnits * s;
    const int width = (2 * kTextMarginUnits + kSwatchUnits + kGapUnits + widest) * s;
    const int height = (2 * kTextMarginUnits + kFontLineUnits * int(lines.size())) * s;
    const int left = m, top = fb.height - m;
    std::vector<glm::vec3> box;
    appendRect(box, float(left), float(top - height), float(left + width), float(top));
    VertexArrays arrays;
    arrays.positions = box;
    renderer.drawTriangles(fb, pixelState(fb, kLabelBackground), arrays,
                           sequence.first(box.size()));
    std::vector<std::vector<glm::vec3>> swatches(lines.size());
    TextMesh text;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const int lineTop = top - m - int(i) * kFontLineUnits * s;
        appendRect(swatches[i], float(left + m), float(lineTop - (kSwatchUnits + 1) * s),
                   float(left + m + kSwatchUnits * s), float(lineTop - s));
        arrays.positions = swatches[i];
        renderer.drawTriangles(fb, pixelState(fb, colors[i]), arrays,
                               sequence.first(swatches[i].size()));
        appendText(text, lines[i], left + m + (kSwatchUnits + kGapUnits) * s, lineTop, s);
    }
    drawText(renderer, fb, text, contrastingColor(kLabelBackground));
    renderer.finish();
}

} // namespace

ProblemOverlay::ProblemOverlay() {
    for (std::size_t i = 0; i < kProblemRules.size(); ++i) layers[i].rule = kProblemRules[i];
}

bool ProblemOverlay::empty() const {
    return std::all_of(layers.begin(), layers.end(),
                       [](const ProblemLayer& layer) { return layer.count == 0; });
}

std::string_view problemName(Rule rule) {
    switch (rule) {
    case Rule::NormalDirection:
        return "flipped normals";
    case Rule::Orientation:
        return "inconsistent edges";
    case Rule::OpenEdges:
        return "open edges";
    case Rule::NonManifoldEdges:
        return "non-manifold edges";
    case Rule::DegenerateFacets:
        return "degenerate facets";
    case Rule::DuplicateFacets:
        return "duplicate facets";
    case Rule::VertexToVertex:
        return "T-junctions";
    default:
        return ruleName(rule);
    }
}

// Okabe & Ito (2008), "Color Universal Design": distinct under protanopia, deuteranopia and
// tritanopia, and apart from the usual model greys.
glm::vec3 problemColor(Rule rule) {
    switch (rule) {
    case Rule::NormalDirection:
        return {0.902f, 0.624f, 0.0f}; // orange
    case Rule::Orientation:
        return {0.8f, 0.475f, 0.655f}; // reddish purple
    case Rule::OpenEdges:
        return {0.835f, 0.369f, 0.0f}; // vermillion
    case Rule::NonManifoldEdges:
        return {0.0f, 0.447f, 0.698f}; // blue
    case Rule::DegenerateFacets:
        return {0.337f, 0.706f, 0.914f}; // sky blue
    case Rule::DuplicateFacets:
        return {0.0f, 0.620f, 0.451f}; // bluish green
    case Rule::VertexToVertex:
        return {0.941f, 0.894f, 0.259f}; // yellow
    default:
        return {1.0f, 1.0f, 1.0f};
    }
}

void appendProblemOverlay(ProblemOverlay& overlay, const FacetPart& part,
                          const MeshCheckOptions& options) {
    MeshCheckOptions every = options;
    every.maxPlaces = std::numeric_limits<std::size_t>::max();
    const PartReport report = checkFacetPart(part, every);
    auto corner = [&](std::uint64_t facet, int k) {
        return part.positions[part.indices[3 * (facet - 1) + std::size_t(k)]];
    };
    for (ProblemLayer& layer : overlay.layers) {
        const ProblemCount& problem = report[layer.rule];
        layer.count += problem.count;
        for (const ProblemPlace& place : problem.places) {
            switch (layer.rule) {
            case Rule::NormalDirection:
            case Rule::DuplicateFacets:
                for (int k = 0; k < 3; ++k) layer.triangles.push_back(corner(place.facet, k));
                break;
            case Rule::DegenerateFacets: {
                const glm::vec3 c[3] = {corner(place.facet, 0), corner(place.facet, 1),
                                        corner(place.facet, 2)};
                int longest = 0;
                float longestLength = -1;
                for (int k = 0; k < 3; ++k) {
                    const float length = glm::length(c[(k + 1) % 3] - c[k]);
                    if (length > longestLength) longest = k, longestLength = length;
                }
                layer.lines.push_back(c[longest]);
                layer.lines.push_back(c[(longest + 1) % 3]);
                layer.points.insert(layer.points.end(), c, c + 3);
                break;
            }
            case Rule::VertexToVertex:
                layer.points.push_back(place.point);
                break;
            default: // the edges
                layer.lines.push_back(place.point);
                layer.lines.push_back(place.to.value_or(place.point));
                break;
            }
        }
    }
}

ProblemOverlay buildProblemOverlay(const StoredFacets& stored, const MeshCheckOptions& options) {
    ProblemOverlay overlay;
    for (const FacetPart& part : stored.parts) appendProblemOverlay(overlay, part, options);
    return overlay;
}

std::string problemSummary(const ProblemOverlay& overlay) {
    std::string text;
    for (const ProblemLayer& layer : overlay.layers)
        if (layer.count > 0)
            text += (text.empty() ? "" : ", ") + std::string(problemName(layer.rule)) + ": " +
                    std::to_string(layer.count);
    return text.empty() ? "no problems found" : text;
}

void drawProblemOverlay(Renderer& renderer, Framebuffer& fb, const Camera& camera,
                        const ProblemOverlay& overlay) {
    if (overlay.empty() || fb.width <= 0 || fb.height <= 0) return;
    std::size_t most = 6 * (kProblemRules.size() + 1); // the legend's rectangles
    for (const ProblemLayer& layer : overlay.layers)
        most = std::max({most, layer.triangles.size(), layer.lines.size(), layer.points.size()});
    std::vector<std::uint32_t> sequence(most);
    std::iota(sequence.begin(), sequence.end(), 0u);
    const std::span<const std::uint32_t> all = sequence;

    PipelineState state;
    state.viewport = Viewport{0, 0, fb.width, fb.height, 0.0f, 1.0f};
    const glm::mat4 projection = projectionMatrix(camera, float(fb.width) / float(fb.height));
    state.projection = towardsEye(kProblemDepthShift) * projection;
    state.modelview = viewMatrix(camera);
    state.depthTest = true;
    state.depthFunc = CompareFunc::LessEqual;
    const int s = labelScale(fb.width, fb.height);
    state.lineWidth = float(s + 2);
    state.pointSize = float(3 * s + 4);
    VertexArrays arrays;
    for (const ProblemLayer& layer : overlay.layers) {
        if (layer.triangles.empty()) continue;
        state.currentColor = glm::vec4(problemColor(layer.rule), 1.0f);
        arrays.positions = layer.triangles;
        renderer.drawTriangles(fb, state, arrays, all.first(layer.triangles.size()));
    }
    state.depthMask = false;
    for (const ProblemLayer& layer : overlay.layers) {
        if (layer.lines.empty()) continue;
        state.currentColor = glm::vec4(problemColor(layer.rule), 1.0f);
        arrays.positions = layer.lines;
        renderer.drawLines(fb, state, arrays, all.first(layer.lines.size()));
    }
    state.projection = towardsEye(kProblemPointDepthShift) * projection;
    for (const ProblemLayer& layer : overlay.layers) {
        if (layer.points.empty()) continue;
        state.currentColor = glm::vec4(problemColor(layer.rule), 1.0f);
        arrays.positions = layer.points;
        renderer.drawPoints(fb, state, arrays, all.first(layer.points.size()));
    }
    renderer.finish();
    drawLegend(renderer, fb, overlay, all);
}

} // namespace facet
