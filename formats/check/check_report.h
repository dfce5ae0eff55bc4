// formats/check/check_report.h: what checking one part of a model found (formats/check/
// mesh_check.h fills it; frontends/cli/check_command.h prints it as text or JSON).
//
// Contract
// - One ProblemCount per Rule: how many times the rule is broken (counted as the Rule's
//   comment says) and the first few places, in the order the check meets them (facet order,
//   then edge order: the same for the same file on any machine). Facet numbers are 1-based
//   within the part, 0 where a place has no such facet; coordinates are the file's, exactly
//   as stored (a user can search an ASCII file for them).
// - ruleBroken(): the count is not 0, except PositiveOctant, which breaks the rules only with
//   `strict` (nearly every real file has negative coordinates), and SelfIntersections, which
//   is only counted when asked for (selfIntersectionsChecked).
// - Plain values; thread-safety: none needed.
#pragma once

#include "formats/scene.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace facet {

enum class Rule {
    NormalDirection,  // facets whose stored normal is over normalAngle from the vertex order's
                      // (right-hand rule), a zero normal included; degenerate facets not checked
    Orientation,      // edges whose two facets run it the same way (inconsistent neighbours)
    VertexToVertex,   // (vertex, edge) pairs: a vertex within tolerance of the interior of an
                      // open or non-manifold edge, not a corner of its facets (T-junctions)
    OpenEdges,        // edges with one facet (boundary)
    NonManifoldEdges, // edges with more than two facets
    DegenerateFacets, // facets of zero area: a repeated vertex, or three collinear vertices
    DuplicateFacets,  // facets with the same three vertices as an earlier facet (any order)
    PositiveOctant,   // facets with a coordinate <= 0 (the 1989 STL specification: every
                      // vertex coordinate "positive-definite (nonnegative and nonzero)")
    InsideOut,        // closed, consistently oriented connected parts of negative volume
    SelfIntersections // facet pairs that share no vertex and properly intersect
};
inline constexpr std::size_t kRuleCount = 10;

// The rule's name in JSON and in the text report ("normal-direction", ...).
std::string_view ruleName(Rule rule);
// What one unit of the rule's count is, for the text report ("facets", "edges", ...).
std::string_view ruleUnit(Rule rule);

struct ProblemPlace {
    std::uint64_t facet = 0;        // 1-based; 0: none
    std::uint64_t otherFacet = 0;   // the facet it conflicts with; 0: none
    glm::vec3 point{0};             // a vertex (corner, T-junction vertex) or an edge's low end
    std::optional<glm::vec3> to{};  // an edge's other end
    std::uint32_t facetsOnEdge = 0; // NonManifoldEdges: how many facets share the edge
    std::optional<double> angleDegrees{}; // NormalDirection: stored normal vs vertex order
};

struct ProblemCount {
    std::uint64_t count = 0;
    std::vector<ProblemPlace> places; // the first few (MeshCheckOptions::maxPlaces)
};

struct PartReport {
    std::string label; // FacetPart::label
    std::uint64_t facets = 0, vertices = 0, edges = 0;
    std::array<ProblemCount, kRuleCount> problems;
    std::uint64_t zeroNormals = 0;          // of NormalDirection: stored normal (0, 0, 0)
    std::uint64_t repeatedVertexFacets = 0; // of DegenerateFacets: two corners one vertex
    std::uint64_t holes = 0;                // boundary loops: connected sets of open edges
    std::uint64_t components = 0;           // connected parts (facets joined by shared edges)
    bool hasFileNormals = false;            // false: NormalDirection was not checked (VRML)
    bool selfIntersectionsChecked = false;
    bool closed = false;          // facets, no open and no non-manifold edge
    std::optional<double> volume; // closed and consistently oriented: signed, > 0 outward
    double area = 0;              // every facet's
    Bounds bounds;                // of the vertices

    const ProblemCount& operator[](Rule rule) const { return problems[std::size_t(rule)]; }
    ProblemCount& operator[](Rule rule) { return problems[std::size_t(rule)]; }
};

bool ruleBroken(const PartReport& report, Rule rule, bool strict);
bool rulesHold(const PartReport& report, bool strict);

} // namespace facet
