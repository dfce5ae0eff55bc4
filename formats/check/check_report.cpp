#include "formats/check/check_report.h"

namespace facet {

std::string_view ruleName(Rule rule) {
    switch (rule) {
    case Rule::NormalDirection:
        return "normal-direction";
    case Rule::Orientation:
        return "orientation";
    case Rule::VertexToVertex:
        return "vertex-to-vertex";
    case Rule::OpenEdges:
        return "open-edges";
    case Rule::NonManifoldEdges:
        return "non-manifold-edges";
    case Rule::DegenerateFacets:
        return "degenerate-facets";
    case Rule::DuplicateFacets:
        return "duplicate-facets";
    case Rule::PositiveOctant:
        return "positive-octant";
    case Rule::InsideOut:
        return "inside-out";
    case Rule::SelfIntersections:
        return "self-intersections";
    }
    return "";
}

std::string_view ruleUnit(Rule rule) {
    switch (rule) {
    case Rule::Orientation:
    case Rule::OpenEdges:
    case Rule::NonManifoldEdges:
        return "edges";
    case Rule::VertexToVertex:
        return "vertices on edges";
    case Rule::InsideOut:
        return "parts";
    case Rule::SelfIntersections:
        return "facet pairs";
    default:
        return "facets";
    }
}

bool ruleBroken(const PartReport& report, Rule rule, bool strict) {
    if (report[rule].count == 0) return false;
    if (rule == Rule::PositiveOctant) return strict;
    return true;
}

bool rulesHold(const PartReport& report, bool strict) {
    for (std::size_t r = 0; r < kRuleCount; ++r)
        if (ruleBroken(report, Rule(r), strict)) return false;
    return true;
}

} // namespace facet
