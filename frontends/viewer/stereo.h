// frontends/viewer/stereo.h: stereo pictures (anaglyph, side by side) and anti-aliasing by
// jittered frames: the eye cameras, the colour masks and the passes of one picture.
//
// Contract
// - Eye geometry (eyeCamera), exactly: with right = normalize(cross(focal point - position,
//   view up)) (gluLookAt's s), the left eye sits at position - S/2 * right and looks at focal
//   point - S/2 * right (the right eye: +), view up unchanged; its frustum is glFrustum(-r + k,
//   r + k, -t, t, near, far) with t = near * tan(viewAngle / 2), r = t * aspect and k = +(S/2)
//   near / F for the left eye, -(S/2) near / F for the right (Camera::frustumShift, camera.h):
//   parallel axes, off-axis frustums, so the two views agree on the focal plane at distance F
//   and have no vertical parallax. F and S: stereoFocalDistance(), stereoEyeSeparation().
// - Anaglyph masks (anaglyphMasks): red-blue and red-cyan put red on the first lens and blue /
//   cyan (green + blue) on the second; green-magenta green and magenta (red + blue). Pop in: the
//   left eye through the first colour, the right eye through the second; pop out swaps them.
//   Alpha is in neither mask.
// - Anaglyph frame (method Masks): clear colour (all channels) and depth once to the
//   background; the left eye drawn through its mask; depth cleared; the right eye through its
//   mask. Method Accumulation, as the thesis merged the eyes, gives the same bytes: pass 1
//   clears to the background without the right mask's channels and draws the left eye, LOAD 1;
//   pass 2 clears to the background in only the right mask's channels and draws the right eye,
//   ACCUM 1; RETURN 1. Each channel is then one of the two passes' bytes plus an exact 0, and
//   LOAD/RETURN 1 round trips bytes (raster/accumulation.h). Unless keepColors, surfaces are
//   drawn in the grey of their luminance (frontends/viewer/luma_colors.h, prepared once in
//   StereoResources).
// - Side by side: each eye drawn alone (full colour) into a width x height picture, the left
//   eye's on the left of a 2 width x height image (crossEyed: on the right).
// - Anti-aliasing N > 1 (the Red Book's accumulation method): the accumulation buffer cleared to
//   0, then N frames, frame i with the projection moved by jitterOffset(i) pixels (a frustum
//   shift of -dx * 2r / width, -dy * 2t / height), each followed by ACCUM 1/N; then RETURN 1.
//   A frame is the whole anaglyph (its eyes merged by masks: the accumulation buffer is taken)
//   or one side-by-side eye. jitterOffset(i) = (h2(i + 1) - 1/2, h3(i + 1) - 1/2) pixels, h_b
//   the base-b radical inverse (Halton): 1: (0, -1/6), 2: (-1/4, 1/6), 3: (1/4, -7/18), ...
// - renderStereoFrame() resizes nothing but StereoResources' own eye picture; `fb` must be
//   stereoImageWidth() x height. Not thread-safe (one Renderer and StereoResources per thread).
#pragma once

#include "formats/scene.h"
#include "frontends/viewer/camera.h"
#include "frontends/viewer/luma_colors.h"
#include "frontends/viewer/scene_draw.h"
#include "frontends/viewer/stereo_settings.h"
#include "raster/color_mask.h"
#include "raster/framebuffer.h"
#include "raster/renderer.h"

#include <glm/glm.hpp>

namespace facet {

enum class Eye { Left, Right };

// F: settings.focalDistance, else |camera.focalPoint - camera.position|.
float stereoFocalDistance(const Camera& camera, const StereoSettings& settings);
// S: settings.eyeSeparation, else F / 20.
float stereoEyeSeparation(const Camera& camera, const StereoSettings& settings);

// The camera of one eye (see above); separation S, focalDistance F > 0.
Camera eyeCamera(const Camera& camera, Eye eye, float separation, float focalDistance);

struct EyeMasks {
    ColorMask left, right;
};
EyeMasks anaglyphMasks(AnaglyphGlasses glasses, StereoPop pop);

// Sub-pixel offset of anti-aliasing frame `index` (0-based), in pixels, in (-1/2, 1/2).
glm::vec2 jitterOffset(int index);
// `camera` with its projection moved by `pixels` in a width x height picture.
Camera jitteredCamera(const Camera& camera, glm::vec2 pixels, int width, int height);

// The picture's width for `width` per eye: 2 * width side by side, else width.
int stereoImageWidth(const StereoSettings& settings, int width);

// True when the settings ask for more than one plain frame (stereo or anti-aliasing).
bool needsFramePasses(const StereoSettings& settings);

// What the passes keep between frames of one scene: the grey copies (made at the first
// anaglyph frame, for the scene and textures of that frame) and the eye picture of side by side.
struct StereoResources {
    bool lumaPrepared = false;
    LumaSceneColors luma;
    Framebuffer eye;
};

// The picture of `camera` (the mono camera of a width x height eye) as `stereo` asks, into fb
// (stereoImageWidth(stereo, width) x height). `draw` as drawSettings() gives it.
void renderStereoFrame(Renderer& renderer, const Scene& scene, const Camera& camera,
                       const DrawSettings& draw, const StereoSettings& stereo,
                       StereoResources& resources, DrawScratch& scratch, int width, int height,
                       Framebuffer& fb);

} // namespace facet
