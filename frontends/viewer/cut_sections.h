// frontends/viewer/cut_sections.h: cut sections: the `--cut` planes as GL user clip planes, and
// the caps that make a cut solid look solid (the Red Book's stencil parity technique).
//
// Contract
// - Planes. parseCutPlane() reads one --cut value: xy, xz, yz, -xy, -xz, -yz, or A,B,C,D (four
//   finite numbers, (A, B, C) not zero). worldCutPlane() gives its world plane (kept where
//   dot(plane, (x, y, z, 1)) >= 0): A,B,C,D as given; xy = (0, 0, -1, c) with c = centre.z +
//   offset (the plane z = c, keeping z <= c), -xy = (0, 0, 1, -c); xz and yz likewise with y
//   and x. resolveCutSections() resolves a CutSettings for one scene (cut_settings.h).
// - applyCutPlanes() turns them into GL user clip planes 0..n-1 of the base state (2.12:
//   p_eye = p_world * inverse(view), through eyeClipPlane with the view matrix, which
//   base.modelview is), so every draw made from that base (shapes, lines) is cut in world
//   coordinates whatever its own transform.
// - Caps (drawCutCaps, after the model, before finish): for each plane i, the stencil is cleared
//   to 0; every drawn shape again with only plane i on, colour and depth writes off, depth test
//   and culling off, polygons filled, stencil op INVERT (4.1.5): a pixel ends odd (0xff) where
//   its ray crosses the kept surfaces an odd number of times, i.e. where the point of plane i
//   on that ray lies inside the solid (the kept part of the ray starts there). Then, plane i off
//   and the other cut planes on, colour and depth writes on, lighting and texture off (fog as the
//   scene), depth test LESS, stencil test NOTEQUAL 0, capQuad(i) in the cap colour. With hatch, the
//   cap also decrements the stencil where it was drawn (0xff -> 0xfe), and the hatch lines
//   (hatchLines, width 1, in hatchColor = 0.5 x the cap colour) are drawn with depth test and depth
//   writes off where the stencil is 0xfe: exactly on the visible cap, with no depth fight against
//   it.
// - The cap of an open mesh may be partial or spill (parity needs a closed surface); nothing
//   crashes. Lines and points are cut but not capped; they take no part in the parity.
// - Cap colour (capColorFor): --cut-cap-color, else 0.6 x the front diffuse of the material the
//   first shape of the file (Scene::shapes[0]) is drawn with: the viewer's material when it
//   overrides the file's or the shape has none; a VRML file with many materials gets the first
//   shape's on every cap.
// - Pure functions but drawCutCaps (which draws through the Renderer: not thread-safe). No
//   allocation per frame (the raster allocates its stencil plane once, at the first cap).
#pragma once

#include "formats/scene.h"
#include "formats/scene_view.h"
#include "frontends/viewer/cut_settings.h"
#include "frontends/viewer/scene_draw.h"
#include "raster/framebuffer.h"
#include "raster/renderer.h"
#include "raster/state.h"

#include <array>
#include <glm/glm.hpp>
#include <optional>
#include <span>
#include <string_view>

namespace facet {

// nullopt: not one of the forms above (the caller names the option in its message).
std::optional<CutPlaneChoice> parseCutPlane(std::string_view text);

glm::vec4 worldCutPlane(const CutPlaneChoice& choice, const Bounds& bounds, float namedOffset);

// 0.6 x the diffuse of the first shape's front material (see above), alpha dropped.
glm::vec3 capColorFor(const Scene& scene, const Material& viewerMaterial,
                      bool overrideFileMaterials);

// The largest 1, 2 or 5 x 10^k not above |bounds' diagonal| / 20 (0 for empty or flat-to-a-
// point bounds): between 1/50 and 1/20 of the model size, a round number in the model's units.
float hatchSpacing(const Bounds& bounds);

// Everything a frame needs (cut_settings.h CutSections); planeCount 0 when settings has none.
CutSections resolveCutSections(const CutSettings& settings, const Scene& scene,
                               const Bounds& bounds, const Material& viewerMaterial,
                               bool overrideFileMaterials);

// Enables clip planes 0..cut.planeCount-1 of `base` (whose modelview is the view matrix).
void applyCutPlanes(PipelineState& base, const CutSections& cut);

// A plane's own frame: `origin` is the bounding-box centre projected onto it, `normal` its unit
// normal (towards the kept side), u and v unit axes in it with u x v = normal. u is the world
// axis least aligned with the normal (x before y before z on ties) made perpendicular to it:
// for xy and -xy planes u = +x and v = +y or -y.
struct CutPlaneFrame {
    glm::vec3 origin{0};
    glm::vec3 normal{0, 0, 1};
    glm::vec3 u{1, 0, 0};
    glm::vec3 v{0, 1, 0};
    float halfSize = 0; // the bounding sphere's radius: a square of 2 halfSize covers the box
};
CutPlaneFrame cutPlaneFrame(glm::vec4 worldPlane, const Bounds& bounds);

// The cap quad, counter-clockwise seen from the kept side: origin + halfSize * (-u - v,
// u - v, u + v, -u + v). Every point of the box projects into it.
std::array<glm::vec3, 4> capQuad(const CutPlaneFrame& frame);

// The hatch: lines in the plane along (u + v) / sqrt 2 (45 degrees between the plane's axes),
// one through the origin and then every `spacing` along (u - v) / sqrt 2, each 2 sqrt 2
// halfSize long, so that together they cross the whole cap quad. Writes 2 endpoints per line
// into `endpoints` while they fit (the count is limited to kMaxHatchLines by widening the
// spacing by factors of 2) and returns the number of endpoints written.
constexpr int kMaxHatchLines = 127;
int hatchLines(const CutPlaneFrame& frame, float spacing,
               std::span<glm::vec3, 2 * kMaxHatchLines> endpoints);

// The states of plane `plane`'s passes (see above). parityPassState() starts from a shape's
// draw state (shapeDraw()), capPassState() and hatchPassState() from `base`; the colour mask of
// the cap and the hatch is base's (an eye's mask in stereo), everything the cap does not set
// (fog, viewport, scissor, matrices) stays base's.
PipelineState parityPassState(const PipelineState& shapeState, const CutSections& cut, int plane);
PipelineState capPassState(const PipelineState& base, const CutSections& cut, int plane);
PipelineState hatchPassState(const PipelineState& base, const CutSections& cut, int plane);

// The stencil values the passes leave (4.1.5, 8 bits): outside 0, inside 0xff, the visible cap
// with hatch 0xfe.
constexpr int kStencilInside = 0xff;
constexpr int kStencilCapDrawn = 0xfe;

// The caps of every plane (see above); nothing unless cut.cap. `base` is the state the model
// was drawn from (after applyCutPlanes), `views` as drawScene's.
void drawCutCaps(Renderer& renderer, Framebuffer& fb, const Scene& scene, const PipelineState& base,
                 const DrawSettings& settings, std::span<const ShapeView> views = {});

} // namespace facet
