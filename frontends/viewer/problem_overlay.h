// frontends/viewer/problem_overlay.h: what `facet check` finds (formats/check/mesh_check.h),
// drawn over the picture of the model in warning colours, with a legend (`facet render
// --show-problems`).
//
// Contract
// - One ProblemLayer per shown rule, in kProblemRules order, each its own colour (the
//   Okabe-Ito palette, told apart with the common colour-vision deficiencies): facets whose
//   stored normal disagrees with the vertex order and duplicate facets as filled triangles;
//   inconsistently oriented neighbours' shared edges, open edges and non-manifold edges as
//   lines; degenerate facets as their longest edge plus their corners as points; T-junctions
//   as points at the vertex. Positions are the stored facets' (formats/check/stored_facets.h:
//   world coordinates, where the scene draws the same file). Not shown: positive-octant,
//   inside-out and self-intersections (rules about the whole part, not a place on it).
// - appendProblemOverlay() checks one part with every place kept (MeshCheckOptions::maxPlaces
//   unlimited; the other options as given) and adds its places; a layer's count is the
//   check's count (summed over parts). buildProblemOverlay() does it for every part of a file.
// - drawProblemOverlay(): over what fb holds (the scene drawn from `camera` over the whole fb,
//   its depth buffer kept), lighting off, no culling, depth test LEQUAL without writes for
//   lines and points, with writes for triangles, and the camera's projection followed by
//   z' = z - 2 d w in clip space (window depth d nearer the eye, the same pixels: GL's depth
//   range only scales), d = kProblemDepthShift for triangles and lines, kProblemPointDepthShift
//   for the wide points, so that a place wins over the surface it lies on and hidden ones stay
//   hidden; triangles, then lines (width s + 2), then points (size 3 s + 4), s = labelScale()
//   (frontends/viewer/measure_overlay.h).
//   Then the legend at the top left: one line per layer with a count above 0, a colour swatch
//   and "NAME: COUNT", white text (frontends/viewer/caption.h) on kLabelBackground. An empty
//   overlay draws nothing: the picture stays byte-identical. Finishes before returning.
// - Not thread-safe for drawing (one Renderer per thread); building is a pure function.
#pragma once

#include "formats/check/check_report.h"
#include "formats/check/mesh_check.h"
#include "formats/check/stored_facets.h"
#include "frontends/viewer/camera.h"
#include "raster/framebuffer.h"
#include "raster/renderer.h"

#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace facet {

inline constexpr std::array<Rule, 7> kProblemRules{
    Rule::NormalDirection,  Rule::Orientation,     Rule::OpenEdges,     Rule::NonManifoldEdges,
    Rule::DegenerateFacets, Rule::DuplicateFacets, Rule::VertexToVertex};
inline constexpr float kProblemDepthShift = 1e-3f;      // window depth, triangles and lines
inline constexpr float kProblemPointDepthShift = 1e-2f; // points, which cover a square

struct ProblemLayer {
    Rule rule = Rule::NormalDirection;
    std::uint64_t count = 0;          // the check's count
    std::vector<glm::vec3> triangles; // 3 per facet
    std::vector<glm::vec3> lines;     // 2 per edge
    std::vector<glm::vec3> points;
};

struct ProblemOverlay {
    std::array<ProblemLayer, kProblemRules.size()> layers;
    ProblemOverlay();
    bool empty() const; // every count 0
};

// The legend's name of a shown rule ("open edges", ...) and its colour.
std::string_view problemName(Rule rule);
glm::vec3 problemColor(Rule rule);

void appendProblemOverlay(ProblemOverlay& overlay, const FacetPart& part,
                          const MeshCheckOptions& options = {});
ProblemOverlay buildProblemOverlay(const StoredFacets& stored,
                                   const MeshCheckOptions& options = {});

// "open edges: 2, degenerate facets: 1" (the legend's lines), or "no problems found".
std::string problemSummary(const ProblemOverlay& overlay);

void drawProblemOverlay(Renderer& renderer, Framebuffer& fb, const Camera& camera,
                        const ProblemOverlay& overlay);

} // namespace facet
