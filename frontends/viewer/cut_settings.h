// frontends/viewer/cut_settings.h: the cut sections a user asked for (`--cut*`), and the same
// resolved for one scene, as a frame draws them.
//
// Contract
// - CutSettings (ViewSettings::cut) is the choice, independent of any scene: up to
//   kMaxClipPlanes planes in the order given, each explicit world coefficients (A, B, C, D: the
//   part where A x + B y + C z + D >= 0 is kept) or a plane named by its two axes through the
//   bounding-box centre (xy: z = centre, keeping smaller z; keepLarger: the other half);
//   namedOffset moves every named plane along +z (xy), +y (xz) or +x (yz). `cap` fills the cut
//   faces, `capColor` unset is 0.6 x the front material's diffuse, `hatch` adds lines over the
//   cap. The defaults (no plane) draw as without cuts.
// - CutSections is what DrawSettings carries to the draw: frontends/viewer/cut_sections.h
//   resolveCutSections() fills it from a CutSettings, the scene and its bounds, once per frame.
//   World coordinates are the scene's (an STL's own, VRML's after the shapes' transforms: those
//   of formats/scene.h sceneBounds). planeCount == 0: nothing is cut, and nothing is drawn
//   differently.
// - Plain data: thread-safe to read.
#pragma once

#include "formats/scene.h"
#include "raster/state.h"

#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <optional>
#include <vector>

namespace facet {

// Which plane a --cut names: explicit coefficients, or xy / xz / yz through the box centre.
enum class CutPlaneKind : std::uint8_t { Explicit, XY, XZ, YZ };

struct CutPlaneChoice {
    CutPlaneKind kind = CutPlaneKind::Explicit;
    glm::vec4 coefficients{0}; // Explicit: A, B, C, D in world coordinates, (A, B, C) non-zero
    bool keepLarger = false;   // named with '-' (-xy): keep the half with the larger coordinate
};

struct CutSettings {
    std::vector<CutPlaneChoice> planes; // at most kMaxClipPlanes, in command-line order
    float namedOffset = 0;              // --cut-offset: along the named planes' axis
    bool cap = false;                   // --cut-cap
    std::optional<glm::vec3> capColor;  // --cut-cap-color
    bool hatch = false;                 // --cut-hatch (drawn on the cap)
};

// One frame's cuts, resolved (see above).
struct CutSections {
    std::array<glm::vec4, kMaxClipPlanes> worldPlanes{}; // the first planeCount are used
    int planeCount = 0;
    bool cap = false;
    bool hatch = false;
    glm::vec3 capColor{0};
    glm::vec3 hatchColor{0};
    float hatchSpacing = 0; // world units between neighbouring hatch lines
    Bounds bounds;          // the scene's world bounds: each cap quad covers them
};

} // namespace facet
