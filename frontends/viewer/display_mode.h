// frontends/viewer/display_mode.h: how the surfaces of a scene are drawn (`facet render --mode`),
// one member of ViewSettings (frontends/viewer/view_settings.h).
//
// Contract
// - DisplayStyle::Solid draws as the viewer always did (filled, lit). Wireframe / Points are
//   GL's polygon modes Line / Point (3.6.4) for both faces, lit as the solid, textured and
//   fogged as the scene; GL edge flags (2.6.2, from Mesh::polygonEdges) keep the diagonals of a
//   VRML polygon out, so every triangle edge of an STL and every polygon edge of a VRML shape
//   shows.
// - SolidWireframe: the solid pass with polygon offset FILL (factor kEdgeOffsetFactor, units
//   kEdgeOffsetUnits: raster/polygon_offset.h), then the same polygons again in Line mode,
//   unlit, in edgeColor, texture off, fog as the scene, depth test LESS, no offset.
// - SolidEdges: the same solid pass, then only the feature edges (frontends/viewer/
//   feature_edges.h: edges whose two facets' normals differ by more than featureAngleDegrees,
//   and open and non-manifold edges) as GL lines in the same state as SolidWireframe's lines.
//   featureAngleDegrees is in (0, 180] (default kFeatureAngleDegrees, 30): at 180 no crease
//   qualifies and only open and non-manifold edges are drawn.
// - lineWidth (pixels) is the width of the lines these modes draw (Wireframe, the edges of
//   SolidWireframe and SolidEdges), pointSize (pixels) the size of Points' points; the scene's
//   own line and point sets keep width and size 1. Defaults draw as today.
// - displayStyleName(): each style as --mode spells it (DisplayStyle order is --mode's list).
// - Plain data: thread-safe.
#pragma once

#include <glm/glm.hpp>

namespace facet {

// glPolygonOffset of the solid pass under edges (3.6.5): o = 1 * m + 1 * 2^-24.
inline constexpr float kEdgeOffsetFactor = 1.0f;
inline constexpr float kEdgeOffsetUnits = 1.0f;
// The default crease angle of feature edges (--feature-angle), for every format.
inline constexpr float kFeatureAngleDegrees = 30.0f;

enum class DisplayStyle { Solid, Wireframe, Points, SolidEdges, SolidWireframe };
inline constexpr int kDisplayStyleCount = 5;

// The --mode spelling ("solid", "wireframe", "points", "solid+edges", "solid+wireframe"), also
// the menus' label and the status line's word.
constexpr const char* displayStyleName(DisplayStyle style) {
    switch (style) {
    case DisplayStyle::Wireframe:
        return "wireframe";
    case DisplayStyle::Points:
        return "points";
    case DisplayStyle::SolidEdges:
        return "solid+edges";
    case DisplayStyle::SolidWireframe:
        return "solid+wireframe";
    default:
        return "solid";
    }
}

struct DisplayMode {
    DisplayStyle style = DisplayStyle::Solid;
    float lineWidth = 1;
    float pointSize = 1;
    glm::vec3 edgeColor{0, 0, 0};
    float featureAngleDegrees = kFeatureAngleDegrees; // --feature-angle
};

} // namespace facet
