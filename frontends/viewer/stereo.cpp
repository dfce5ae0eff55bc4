#include "frontends/viewer/stereo.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace facet {

namespace {

constexpr ColorMask kRed{true, false, false, false};
constexpr ColorMask kGreen{false, true, false, false};
constexpr ColorMask kBlue{false, false, true, false};
constexpr ColorMask kCyan{false, true, true, false};
constexpr ColorMask kMagenta{true, false, true, false};

// The base-b radical inverse of i (the Halton sequence): i's digits mirrored after the point.
float radicalInverse(int i, int base) {
    float inverse = 1.0f / static_cast<float>(base), scale = inverse, result = 0.0f;
    for (; i > 0; i /= base, scale *= inverse) result += static_cast<float>(i % base) * scale;
    return result;
}

// `c` with the channels of `mask` kept (keep == true) or set to 0 (keep == false).
glm::vec4 channelsOf(glm::vec4 c, ColorMask mask, bool keep) {
    return {mask.r == keep ? c.r : 0.0f, mask.g == keep ? c.g : 0.0f, mask.b == keep ? c.b : 0.0f,
            mask.a == keep ? c.a : 0.0f};
}

struct EyePass {
    Camera camera;
    ColorMask mask;
};

// One anaglyph picture with its eyes merged through the colour masks (a frame: see stereo.h).
void drawAnaglyphWithMasks(Renderer& renderer, const Scene& scene, const EyePass (&eyes)[2],
                           DrawSettings draw, DrawScratch& scratch, Framebuffer& fb) {
    for (int e = 0; e < 2; ++e) {
        draw.clearBits = e == 0 ? kClearColor | kClearDepth : kClearDepth;
        draw.colorMask = eyes[e].mask;
        renderScene(renderer, fb, scene, eyes[e].camera, draw, scratch);
    }
}

// The same picture merged in the accumulation buffer: LOAD after the first eye, ACCUM after the
// second, RETURN (the background's channels split so that their sum is the background).
void drawAnaglyphWithAccumulation(Renderer& renderer, const Scene& scene, const EyePass (&eyes)[2],
                                  DrawSettings draw, DrawScratch& scratch, Framebuffer& fb) {
    const glm::vec4 background = draw.background;
    for (int e = 0; e < 2; ++e) {
        draw.clearBits = kClearColor | kClearDepth;
        draw.colorMask = eyes[e].mask;
        draw.background = channelsOf(background, eyes[1].mask, e == 1);
        renderScene(renderer, fb, scene, eyes[e].camera, draw, scratch);
        renderer.accumulate(fb, e == 0 ? AccumOp::Load : AccumOp::Accum, 1.0f);
    }
    renderer.accumulate(fb, AccumOp::Return, 1.0f);
}

// `frame(camera)` N times with jittered cameras merged in fb's accumulation buffer; once,
// unjittered, for N = 1.
template <typename Frame>
void antiAliased(Renderer& renderer, const Camera& camera, int frames, int width, int height,
                 Framebuffer& fb, Frame frame) {
    if (frames <= 1) {
        frame(camera);
        return;
    }
    renderer.clear(fb, kClearAccum, glm::vec4(0.0f));
    const float weight = 1.0f / static_cast<float>(frames);
    for (int i = 0; i < frames; ++i) {
        frame(jitteredCamera(camera, jitterOffset(i), width, height));
        renderer.accumulate(fb, AccumOp::Accum, weight);
    }
    renderer.accumulate(fb, AccumOp::Return, 1.0f);
}

// Copies a width x height picture into columns [x0, x0 + width) of `to`.
void copyInto(const Framebuffer& from, Framebuffer& to, int x0) {
    for (int y = 0; y < from.height; ++y)
        std::memcpy(&to.colorAt(x0, y), &from.color[static_cast<std::size_t>(y) * from.width],
                    static_cast<std::size_t>(from.width) * sizeof(std::uint32_t));
}

} // namespace

float stereoFocalDistance(const Camera& camera, const StereoSettings& settings) {
    if (settings.focalDistance) return *settings.focalDistance;
    return glm::length(camera.focalPoint - camera.position);
}

float stereoEyeSeparation(const Camera& camera, const StereoSettings& settings) {
    if (settings.eyeSeparation) return *settings.eyeSeparation;
    return stereoFocalDistance(camera, settings) / 20.0f;
}

Camera eyeCamera(const Camera& camera, Eye eye, float separation, float focalDistance) {
    const glm::vec3 right =
        glm::normalize(glm::cross(camera.focalPoint - camera.position, camera.viewUp));
    const float side = eye == Eye::Left ? -1.0f : 1.0f;
    const glm::vec3 offset = (side * 0.5f * separation) * right;
    Camera out = camera;
    out.position = camera.position + offset;
    out.focalPoint = camera.focalPoint + offset;
    // k = -side (S/2) near / F: + for the left eye, - for the right.
    out.frustumShift.x += -side * (0.5f * separation) * camera.nearPlane / focalDistance;
    return out;
}

EyeMasks anaglyphMasks(AnaglyphGlasses glasses, StereoPop pop) {
    EyeMasks m;
    switch (glasses) {
    case AnaglyphGlasses::RedBlue:
        m = {kRed, kBlue};
        break;
    case AnaglyphGlasses::RedCyan:
        m = {kRed, kCyan};
        break;
    case AnaglyphGlasses::GreenMagenta:
        m = {kGreen, kMagenta};
        break;
    }
    if (pop == StereoPop::Out) std::swap(m.left, m.right);
    return m;
}

glm::vec2 jitterOffset(int index) {
    return {radicalInverse(index + 1, 2) - 0.5f, radicalInverse(index + 1, 3) - 0.5f};
}

Camera jitteredCamera(const Camera& camera, glm::vec2 pixels, int width, int height) {
    const float t = camera.nearPlane * std::tan(glm::radians(camera.viewAngle) * 0.5f);
    const float r = t * (static_cast<float>(width) / static_cast<float>(height));
    Camera out = camera;
    // Moving the window left moves the picture right (the Red Book's accFrustum).
    out.frustumShift.x -= pixels.x * (2.0f * r) / static_cast<float>(width);
    out.frustumShift.y -= pixels.y * (2.0f * t) / static_cast<float>(height);
    return out;
}

int stereoImageWidth(const StereoSettings& settings, int width) {
    return settings.mode == StereoMode::SideBySide ? 2 * width : width;
}

bool needsFramePasses(const StereoSettings& settings) {
    return settings.mode != StereoMode::Off || settings.antiAliasing > 1;
}

void renderStereoFrame(Renderer& renderer, const Scene& scene, const Camera& camera,
                       const DrawSettings& draw, const StereoSettings& stereo,
                       StereoResources& resources, DrawScratch& scratch, int width, int height,
                       Framebuffer& fb) {
    const int frames = std::clamp(stereo.antiAliasing, 1, kMaxAntiAliasingFrames);
    const float focal = stereoFocalDistance(camera, stereo);
    const float separation = stereoEyeSeparation(camera, stereo);
    switch (stereo.mode) {
    case StereoMode::Off:
        antiAliased(renderer, camera, frames, width, height, fb,
                    [&](const Camera& c) { renderScene(renderer, fb, scene, c, draw, scratch); });
        return;
    case StereoMode::Anaglyph: {
        DrawSettings grey = draw;
        if (!stereo.keepColors) {
            if (!resources.lumaPrepared) {
                static const SceneTextures kNoTextures;
                resources.luma =
                    prepareLumaColors(scene, draw.textures ? *draw.textures : kNoTextures);
                resources.lumaPrepared = true;
            }
            // Made again only when the --texture image changed since it was greyed.
            prepareLumaModelTexture(resources.luma.modelTexture, draw.modelTexture);
            grey.luma = &resources.luma;
        }
        const EyeMasks masks = anaglyphMasks(stereo.glasses, stereo.pop);
        const bool accumulation = stereo.method == StereoMethod::Accumulation && frames == 1;
        antiAliased(renderer, camera, frames, width, height, fb, [&](const Camera& c) {
            const EyePass eyes[2] = {{eyeCamera(c, Eye::Left, separation, focal), masks.left},
                                     {eyeCamera(c, Eye::Right, separation, focal), masks.right}};
            if (accumulation)
                drawAnaglyphWithAccumulation(renderer, scene, eyes, grey, scratch, fb);
            else
                drawAnaglyphWithMasks(renderer, scene, eyes, grey, scratch, fb);
        });
        return;
    }
    case StereoMode::SideBySide: {
        Framebuffer& eyeFb = resources.eye;
        if (eyeFb.width != width || eyeFb.height != height) eyeFb.resize(width, height);
        for (Eye eye : {Eye::Left, Eye::Right}) {
            const Camera eyeCam = eyeCamera(camera, eye, separation, focal);
            antiAliased(renderer, eyeCam, frames, width, height, eyeFb, [&](const Camera& c) {
                renderScene(renderer, eyeFb, scene, c, draw, scratch);
            });
            const bool onLeft = (eye == Eye::Left) != stereo.crossEyed;
            copyInto(eyeFb, fb, onLeft ? 0 : width);
        }
        return;
    }
    }
}

} // namespace facet
