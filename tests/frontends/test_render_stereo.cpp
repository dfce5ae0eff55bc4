// Tests of frontends/viewer/stereo.h, luma_colors.h and frontends/cli/stereo_options.h: the eye
// cameras and frustums exactly, the anaglyph's channels (each one eye's view), the masks and
// accumulation methods giving the same bytes, side by side, anti-aliasing, thread-count
// invariance, and every option's bad values (exit 2 naming the option).
#include "formats/io/image_io.h"
#include "frontends/cli/cli.h"
#include "frontends/cli/render_command.h"
#include "frontends/cli/stereo_options.h"
#include "frontends/viewer/cut_sections.h"
#include "frontends/viewer/frame.h"
#include "frontends/viewer/load_model.h"
#include "frontends/viewer/luma_colors.h"
#include "frontends/viewer/stereo.h"
#include "tests/support/golden_scenes.h"
#include "tests/support/image_compare.h"
#include "tests/support/parse_args.h"
#include "tests/support/test_files.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

namespace facet {
namespace {

const std::string kSample = std::string(FACET_SOURCE_DIR) + "/samples/bracket.stl";
const std::string kTextured = std::string(FACET_TEST_DATA_DIR) + "/vrml/image_texture_v2.wrl";
constexpr int kWidth = 120, kHeight = 90;

Camera testCamera() {
    Camera c;
    c.position = {0, 0, 10};
    c.focalPoint = {0, 0, 0};
    c.viewUp = {0, 1, 0};
    c.viewAngle = 90.0f;
    c.nearPlane = 1.0f;
    c.farPlane = 100.0f;
    return c;
}

TEST(Stereo, EyeCamerasExactly) {
    const Camera c = testCamera();
    const Camera left = eyeCamera(c, Eye::Left, 2.0f, 10.0f);
    const Camera right = eyeCamera(c, Eye::Right, 2.0f, 10.0f);
    EXPECT_EQ(left.position, glm::vec3(-1, 0, 10));
    EXPECT_EQ(left.focalPoint, glm::vec3(-1, 0, 0));
    EXPECT_EQ(right.position, glm::vec3(1, 0, 10));
    EXPECT_EQ(right.focalPoint, glm::vec3(1, 0, 0));
    EXPECT_EQ(left.viewUp, c.viewUp);
    EXPECT_EQ(right.viewUp, c.viewUp);
    EXPECT_EQ(left.frustumShift, glm::vec2(0.1f, 0.0f)); // +(S/2) near / F
    EXPECT_EQ(right.frustumShift, glm::vec2(-0.1f, 0.0f));
    EXPECT_EQ(left.nearPlane, c.nearPlane);
    EXPECT_EQ(left.viewAngle, c.viewAngle);
}

TEST(Stereo, RightIsTheScreensRightForAnyView) {
    Camera c = testCamera();
    c.position = {3, 4, 5};
    c.focalPoint = {3, -6, 5}; // looking down -y, +z up on the screen
    c.viewUp = {0, 0, 1};
    const Camera left = eyeCamera(c, Eye::Left, 0.5f, 10.0f);
    // cross(-y, +z) = -x: the screen's right is -x, so the left eye sits at +x.
    EXPECT_EQ(left.position, glm::vec3(3.25f, 4, 5));
    EXPECT_EQ(left.focalPoint, glm::vec3(3.25f, -6, 5));
}

TEST(Stereo, OffAxisFrustumIsGlFrustum) {
    Camera c = testCamera();
    c.viewAngle = 40.0f;
    c.frustumShift = {0.07f, -0.02f};
    const float aspect = 1.5f;
    const float t = c.nearPlane * std::tan(glm::radians(40.0f) * 0.5f), r = t * aspect;
    const float l = -r + 0.07f, rr = r + 0.07f, b = -t - 0.02f, tt = t - 0.02f;
    const float n = c.nearPlane, f = c.farPlane;
    // glFrustum (2.11.2), column-major as glm stores it.
    const glm::mat4 expected(2 * n / (rr - l), 0, 0, 0, 0, 2 * n / (tt - b), 0, 0,
                             (rr + l) / (rr - l), (tt + b) / (tt - b), -(f + n) / (f - n), -1, 0, 0,
                             -2 * f * n / (f - n), 0);
    const glm::mat4 m = projectionMatrix(c, aspect);
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) EXPECT_FLOAT_EQ(m[i][j], expected[i][j]) << i << "," << j;
    c.frustumShift = {0, 0}; // unshifted: gluPerspective, bit for bit
    EXPECT_EQ(projectionMatrix(c, aspect),
              glm::perspective(glm::radians(40.0f), aspect, c.nearPlane, c.farPlane));
}

// A point on the focal plane lands on the same pixel for both eyes; no point has vertical
// parallax.
TEST(Stereo, EyesAgreeOnTheFocalPlaneWithoutVerticalParallax) {
    const Camera c = testCamera();
    const float aspect = 4.0f / 3.0f;
    auto ndc = [&](const Camera& eye, glm::vec3 p) {
        const glm::vec4 clip = projectionMatrix(eye, aspect) * viewMatrix(eye) * glm::vec4(p, 1);
        return glm::vec2(clip) / clip.w;
    };
    const Camera left = eyeCamera(c, Eye::Left, 1.0f, 10.0f);
    const Camera right = eyeCamera(c, Eye::Right, 1.0f, 10.0f);
    for (glm::vec3 p : {glm::vec3(0.3f, 0.7f, 0.0f), glm::vec3(-2.0f, 1.5f, 0.0f)}) {
        EXPECT_NEAR(ndc(left, p).x, ndc(right, p).x, 1e-6f);
        EXPECT_NEAR(ndc(left, p).y, ndc(right, p).y, 1e-6f);
    }
    const glm::vec3 near(0.5f, 1.0f, 4.0f), far(0.5f, 1.0f, -20.0f);
    EXPECT_NEAR(ndc(left, near).y, ndc(right, near).y, 1e-6f);
    EXPECT_NEAR(ndc(left, far).y, ndc(right, far).y, 1e-6f);
    EXPECT_GT(ndc(left, near).x, ndc(right, near).x + 0.01f); // in front: crossed parallax
    EXPECT_LT(ndc(left, far).x, ndc(right, far).x - 0.01f);   // behind: uncrossed
}

TEST(Stereo, DefaultFocalDistanceAndSeparation) {
    Camera c = testCamera();
    c.position = {0, 3, 4};
    StereoSettings s;
    EXPECT_EQ(stereoFocalDistance(c, s), 5.0f);
    EXPECT_EQ(stereoEyeSeparation(c, s), 0.25f);
    s.focalDistance = 8.0f;
    EXPECT_EQ(stereoEyeSeparation(c, s), 0.4f);
    s.eyeSeparation = 0.1f;
    EXPECT_EQ(stereoEyeSeparation(c, s), 0.1f);
}

TEST(Stereo, AnaglyphMasks) {
    const ColorMask red{true, false, false, false}, green{false, true, false, false},
        blue{false, false, true, false}, cyan{false, true, true, false},
        magenta{true, false, true, false};
    auto expect = [](EyeMasks m, ColorMask left, ColorMask right) {
        EXPECT_EQ(m.left, left);
        EXPECT_EQ(m.right, right);
    };
    expect(anaglyphMasks(AnaglyphGlasses::RedBlue, StereoPop::In), red, blue);
    expect(anaglyphMasks(AnaglyphGlasses::RedBlue, StereoPop::Out), blue, red);
    expect(anaglyphMasks(AnaglyphGlasses::RedCyan, StereoPop::In), red, cyan);
    expect(anaglyphMasks(AnaglyphGlasses::RedCyan, StereoPop::Out), cyan, red);
    expect(anaglyphMasks(AnaglyphGlasses::GreenMagenta, StereoPop::In), green, magenta);
    expect(anaglyphMasks(AnaglyphGlasses::GreenMagenta, StereoPop::Out), magenta, green);
}

TEST(Stereo, JitterOffsetsAreHalton23) {
    EXPECT_EQ(jitterOffset(0), glm::vec2(0.0f, 1.0f / 3.0f - 0.5f));
    EXPECT_EQ(jitterOffset(1), glm::vec2(-0.25f, 2.0f / 3.0f - 0.5f));
    EXPECT_FLOAT_EQ(jitterOffset(2).x, 0.25f);
    EXPECT_FLOAT_EQ(jitterOffset(2).y, 1.0f / 9.0f - 0.5f);
    EXPECT_FLOAT_EQ(jitterOffset(3).x, -0.375f);
    EXPECT_NEAR(jitterOffset(3).y, 4.0f / 9.0f - 0.5f, 1e-6f);
    for (int i = 0; i < kMaxAntiAliasingFrames; ++i) {
        EXPECT_GT(jitterOffset(i).x, -0.5f);
        EXPECT_LT(jitterOffset(i).x, 0.5f);
        EXPECT_GT(jitterOffset(i).y, -0.5f);
        EXPECT_LT(jitterOffset(i).y, 0.5f);
        for (int j = 0; j < i; ++j) EXPECT_NE(jitterOffset(i), jitterOffset(j));
    }
    // One pixel right: the frustum moves left by one pixel's width on the near plane.
    const Camera c = testCamera();
    const Camera j = jitteredCamera(c, {1.0f, -0.5f}, 200, 100);
    EXPECT_FLOAT_EQ(j.frustumShift.x, -2.0f * 2.0f / 200.0f); // r = t * 2 = 2
    EXPECT_FLOAT_EQ(j.frustumShift.y, 0.5f * 2.0f / 100.0f);  // t = tan(45) = 1
}

TEST(Stereo, Rec601Luma) {
    EXPECT_EQ(lumaColor(glm::u8vec4(255, 0, 0, 7)), glm::u8vec4(76, 76, 76, 7));    // 76.245
    EXPECT_EQ(lumaColor(glm::u8vec4(0, 255, 0, 8)), glm::u8vec4(150, 150, 150, 8)); // 149.685
    EXPECT_EQ(lumaColor(glm::u8vec4(0, 0, 255, 9)), glm::u8vec4(29, 29, 29, 9));    // 29.07
    EXPECT_EQ(lumaColor(glm::u8vec4(255, 255, 255, 255)), glm::u8vec4(255, 255, 255, 255));
    EXPECT_EQ(lumaColor(glm::u8vec4(0, 0, 0, 0)), glm::u8vec4(0, 0, 0, 0));
    const glm::vec4 y = lumaColor(glm::vec4(1.0f, 0.5f, 0.25f, 0.3f));
    EXPECT_FLOAT_EQ(y.r, 0.299f + 0.2935f + 0.0285f);
    EXPECT_EQ(y.r, y.g);
    EXPECT_EQ(y.r, y.b);
    EXPECT_EQ(y.a, 0.3f);
    Material m;
    m.specular = {0, 1, 0, 1};
    m.emission = {0, 0, 1, 1};
    const Material g = lumaMaterial(m);
    EXPECT_FLOAT_EQ(g.specular.r, 0.587f);
    EXPECT_FLOAT_EQ(g.emission.b, 0.114f);
    EXPECT_FLOAT_EQ(g.diffuse.g, 0.8f * (0.299f + 0.587f + 0.114f));
}

struct Rendered {
    ColorBuffer color;
    int width = 0;
    bool accumulated = false; // the accumulation buffer was used
};

Rendered render(const Scene& scene, const ViewSettings& view, int threads = 2) {
    FrameResources resources = prepareFrameResources(scene);
    Renderer renderer(threads);
    Framebuffer fb;
    renderFrame(renderer, scene, view, kWidth, kHeight, resources, fb);
    return {fb.color, fb.width, !fb.accumulation.values.empty()};
}

ViewSettings sampleView() {
    ViewSettings v;
    v.up = UpAxis::PosZ;
    v.standardView = ViewName::Iso;
    v.material.diffuse = {0.9f, 0.5f, 0.2f, 1.0f}; // a colour whose grey is not its red or blue
    v.overrideFileMaterials = true;
    return v;
}

ViewSettings anaglyphView(AnaglyphGlasses glasses, StereoPop pop) {
    ViewSettings v = sampleView();
    v.stereo.mode = StereoMode::Anaglyph;
    v.stereo.glasses = glasses;
    v.stereo.pop = pop;
    return v;
}

// One eye alone, as renderStereoFrame() draws it: full colour mask, grey unless keepColors.
ColorBuffer eyeAlone(const Scene& scene, const ViewSettings& view, Eye eye, bool grey) {
    FrameResources resources = prepareFrameResources(scene);
    const Camera mono = frameCamera(scene, resources, view, kWidth, kHeight);
    const Camera c = eyeCamera(mono, eye, stereoEyeSeparation(mono, view.stereo),
                               stereoFocalDistance(mono, view.stereo));
    DrawSettings draw = drawSettings(scene, view, &resources.textures);
    const LumaSceneColors luma = prepareLumaColors(scene, resources.textures);
    if (grey) draw.luma = &luma;
    Renderer renderer(2);
    Framebuffer fb;
    fb.resize(kWidth, kHeight);
    renderScene(renderer, fb, scene, c, draw, resources.scratch);
    return fb.color;
}

std::uint32_t channelBits(ColorMask m) {
    return colorWriteBits(m);
}

// Each channel of the anaglyph is its eye's view alone (grey surfaces), the channels of neither
// eye the background: checked for every pair of glasses and both pops.
TEST(StereoFrame, EachChannelIsOneEyesView) {
    const Scene scene = loadModel(kSample, StlOptions{});
    const std::uint32_t background = packRgba8(glm::vec4(kDefaultBackground, 1.0f));
    for (AnaglyphGlasses glasses :
         {AnaglyphGlasses::RedBlue, AnaglyphGlasses::RedCyan, AnaglyphGlasses::GreenMagenta}) {
        for (StereoPop pop : {StereoPop::In, StereoPop::Out}) {
            const ViewSettings view = anaglyphView(glasses, pop);
            const Rendered anaglyph = render(scene, view);
            ASSERT_EQ(anaglyph.width, kWidth);
            const EyeMasks masks = anaglyphMasks(glasses, pop);
            const ColorBuffer left = eyeAlone(scene, view, Eye::Left, true);
            const ColorBuffer right = eyeAlone(scene, view, Eye::Right, true);
            const std::uint32_t l = channelBits(masks.left), r = channelBits(masks.right);
            std::size_t differ = 0, drawnLeft = 0;
            for (std::size_t i = 0; i < anaglyph.color.size(); ++i) {
                const std::uint32_t want = (left[i] & l) | (right[i] & r) | (background & ~(l | r));
                differ += anaglyph.color[i] != want;
                drawnLeft += (left[i] & l) != (background & l);
            }
            EXPECT_EQ(differ, 0u) << int(glasses) << " " << int(pop);
            EXPECT_GT(drawnLeft, anaglyph.color.size() / 10); // the model is in the picture
            EXPECT_NE(left, right);                           // the eyes see differently
        }
    }
}

TEST(StereoFrame, SurfacesAreGreyUnlessAnaglyphColors) {
    const Scene scene = loadModel(kSample, StlOptions{});
    ViewSettings view = anaglyphView(AnaglyphGlasses::RedCyan, StereoPop::In);
    const ColorBuffer greyLeft = eyeAlone(scene, view, Eye::Left, true);
    for (std::uint32_t p : greyLeft) { // every pixel grey: the background and the grey model
        const glm::u8vec4 c = unpackRgba8(p);
        ASSERT_EQ(c.r, c.g);
        ASSERT_EQ(c.g, c.b);
    }
    const Rendered grey = render(scene, view);
    view.stereo.keepColors = true;
    const Rendered coloured = render(scene, view);
    const ColorBuffer colouredLeft = eyeAlone(scene, view, Eye::Left, false);
    EXPECT_NE(grey.color, coloured.color);
    for (std::size_t i = 0; i < coloured.color.size(); ++i)
        ASSERT_EQ(coloured.color[i] & 0xffu, colouredLeft[i] & 0xffu) << i; // red: left eye
}

// The colours the frame adds to the scene's are grey in an anaglyph too: the fog colour, the
// edge colour of a display mode, the cut caps' colour. Red-cyan's right eye is green and blue:
// grey everywhere means green == blue in every pixel.
TEST(StereoFrame, FogEdgeAndCapColoursAreGreyed) {
    const Scene scene = loadModel(kSample, StlOptions{});
    ViewSettings view = anaglyphView(AnaglyphGlasses::RedCyan, StereoPop::In);
    view.fog.mode = FogMode::Linear;
    view.fog.color = glm::vec3(0.1f, 0.8f, 0.2f);
    view.display.style = DisplayStyle::SolidEdges;
    view.display.edgeColor = glm::vec3(0.1f, 0.3f, 0.9f);
    view.cut.planes.push_back(*parseCutPlane("-xz"));
    view.cut.cap = true;
    view.cut.capColor = glm::vec3(0.2f, 0.9f, 0.3f);
    const Rendered anaglyph = render(scene, view);
    std::size_t differ = 0;
    for (std::uint32_t p : anaglyph.color) {
        const glm::u8vec4 c = unpackRgba8(p);
        differ += c.g != c.b;
    }
    EXPECT_EQ(differ, 0u);
    view.stereo.keepColors = true; // the colours do reach the picture: the test can fail
    differ = 0;
    for (std::uint32_t p : render(scene, view).color) {
        const glm::u8vec4 c = unpackRgba8(p);
        differ += c.g != c.b;
    }
    EXPECT_GT(differ, anaglyph.color.size() / 20);
}

// The grey copies of vertex colours and textures: a textured VRML scene's anaglyph has no
// colour in either eye.
TEST(StereoFrame, TexturesAndVertexColoursAreGreyed) {
    const Scene scene = loadModel(kTextured, ModelOptions{});
    FrameResources resources = prepareFrameResources(scene);
    ASSERT_FALSE(resources.textures.images.empty());
    const LumaSceneColors luma = prepareLumaColors(scene, resources.textures);
    ASSERT_EQ(luma.textures.images.size(), resources.textures.images.size());
    ASSERT_EQ(luma.meshColors.size(), scene.meshes.size());
    const Texture& grey = luma.textures.images[0];
    EXPECT_EQ(grey.levels.size(), resources.textures.images[0].levels.size());
    for (const TextureLevel& level : grey.levels)
        for (glm::u8vec4 t : level.texels) ASSERT_TRUE(t.r == t.g && t.g == t.b);
    EXPECT_EQ(grey.levels[0].texels[0],
              lumaColor(resources.textures.images[0].levels[0].texels[0]));

    ViewSettings view;
    view.background = glm::vec3(0.5f);
    DrawSettings draw = drawSettings(scene, view, &resources.textures);
    draw.luma = &luma; // all channels on: any colour left would show
    Renderer renderer(2);
    Framebuffer fb;
    fb.resize(kWidth, kHeight);
    renderScene(renderer, fb, scene, frameCamera(scene, resources, view, kWidth, kHeight), draw,
                resources.scratch);
    for (std::uint32_t p : fb.color) {
        const glm::u8vec4 c = unpackRgba8(p);
        ASSERT_TRUE(c.r == c.g && c.g == c.b) << int(c.r) << "," << int(c.g) << "," << int(c.b);
    }
}

// The thesis' accumulation merge gives the masks' bytes, for every pair of glasses and pop.
TEST(StereoFrame, AccumulationMethodGivesTheSameBytes) {
    const Scene scene = loadModel(kSample, StlOptions{});
    for (AnaglyphGlasses glasses :
         {AnaglyphGlasses::RedBlue, AnaglyphGlasses::RedCyan, AnaglyphGlasses::GreenMagenta}) {
        for (StereoPop pop : {StereoPop::In, StereoPop::Out}) {
            ViewSettings view = anaglyphView(glasses, pop);
            view.background = glm::vec3(0.3f, 0.55f, 0.8f); // every channel matters
            const Rendered masks = render(scene, view);
            view.stereo.method = StereoMethod::Accumulation;
            const Rendered accumulation = render(scene, view);
            EXPECT_FALSE(masks.accumulated);
            EXPECT_TRUE(accumulation.accumulated);
            EXPECT_EQ(masks.color, accumulation.color) << int(glasses) << " " << int(pop);
        }
    }
}

TEST(StereoFrame, SideBySideIsTheTwoEyesAtTwiceTheWidth) {
    const Scene scene = loadModel(kSample, StlOptions{});
    ViewSettings view = sampleView();
    view.stereo.mode = StereoMode::SideBySide;
    const Rendered pair = render(scene, view);
    ASSERT_EQ(pair.width, 2 * kWidth);
    ASSERT_EQ(pair.color.size(), std::size_t(2 * kWidth * kHeight));
    const ColorBuffer left = eyeAlone(scene, view, Eye::Left, false);
    const ColorBuffer right = eyeAlone(scene, view, Eye::Right, false);
    view.stereo.crossEyed = true;
    const Rendered crossed = render(scene, view);
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
            const std::size_t eye = std::size_t(y) * kWidth + x;
            const std::size_t l = std::size_t(y) * 2 * kWidth + x, r = l + kWidth;
            ASSERT_EQ(pair.color[l], left[eye]);
            ASSERT_EQ(pair.color[r], right[eye]);
            ASSERT_EQ(crossed.color[l], right[eye]);
            ASSERT_EQ(crossed.color[r], left[eye]);
        }
}

TEST(StereoFrame, AntiAliasingOneIsThePlainFrameAndNIsSmoother) {
    const Scene scene = loadModel(kSample, StlOptions{});
    ViewSettings view = sampleView();
    const Rendered plain = render(scene, view);
    view.stereo.antiAliasing = 1;
    EXPECT_EQ(render(scene, view).color, plain.color);
    view.stereo.antiAliasing = 8;
    const Rendered smooth = render(scene, view);
    EXPECT_NE(smooth.color, plain.color);
    // Mostly the same picture: only edge pixels change much.
    std::size_t far = 0;
    for (std::size_t i = 0; i < plain.color.size(); ++i) {
        const glm::ivec4 d = glm::abs(glm::ivec4(unpackRgba8(plain.color[i])) -
                                      glm::ivec4(unpackRgba8(smooth.color[i])));
        far += std::max({d.r, d.g, d.b}) > 24;
    }
    EXPECT_LT(far, plain.color.size() / 10);
    EXPECT_GT(far, 0u);
}

TEST(StereoFrame, ThreadCountInvariant) {
    const Scene scene = loadModel(kSample, StlOptions{});
    ViewSettings anaglyph = anaglyphView(AnaglyphGlasses::RedBlue, StereoPop::In);
    anaglyph.stereo.antiAliasing = 4;
    ViewSettings accumulation = anaglyphView(AnaglyphGlasses::GreenMagenta, StereoPop::Out);
    accumulation.stereo.method = StereoMethod::Accumulation;
    ViewSettings sideBySide = sampleView();
    sideBySide.stereo.mode = StereoMode::SideBySide;
    sideBySide.stereo.antiAliasing = 3;
    for (const ViewSettings& view : {anaglyph, accumulation, sideBySide}) {
        const Rendered one = render(scene, view, 1);
        EXPECT_EQ(render(scene, view, 2).color, one.color);
        EXPECT_EQ(render(scene, view, 8).color, one.color);
    }
}

// --- options ---

// `render ARGS...` as the CLI parses it (tests/support/parse_args.h).
constexpr auto parse = test::parseRenderArgs;

TEST(StereoOptions, DefaultsDrawAsWithoutStereo) {
    const StereoSettings s = parse({"m.stl", "-o", "x.png"}).view.stereo;
    EXPECT_EQ(s.mode, StereoMode::Off);
    EXPECT_EQ(s.antiAliasing, 1);
    EXPECT_FALSE(needsFramePasses(s));
}

TEST(StereoOptions, EveryOptionReachesTheSettings) {
    StereoSettings s =
        parse({"m.stl", "-o", "x.png", "--stereo", "anaglyph", "--anaglyph", "green-magenta",
               "--pop", "out", "--eye-separation", "0.5", "--focal-distance", "12",
               "--anaglyph-colors", "--stereo-method", "accumulation", "--anti-aliasing", "8"})
            .view.stereo;
    EXPECT_EQ(s.mode, StereoMode::Anaglyph);
    EXPECT_EQ(s.glasses, AnaglyphGlasses::GreenMagenta);
    EXPECT_EQ(s.pop, StereoPop::Out);
    EXPECT_EQ(s.eyeSeparation, 0.5f);
    EXPECT_EQ(s.focalDistance, 12.0f);
    EXPECT_TRUE(s.keepColors);
    EXPECT_EQ(s.method, StereoMethod::Accumulation);
    EXPECT_EQ(s.antiAliasing, 8);
    s = parse({"m.stl", "-o", "x.png", "--stereo", "anaglyph"}).view.stereo;
    EXPECT_EQ(s.glasses, AnaglyphGlasses::RedBlue);
    EXPECT_EQ(s.pop, StereoPop::In);
    EXPECT_FALSE(s.eyeSeparation || s.focalDistance || s.keepColors);
    EXPECT_EQ(s.method, StereoMethod::Masks);
    s = parse({"m.stl", "-o", "x.png", "--stereo", "side-by-side", "--cross-eyed"}).view.stereo;
    EXPECT_EQ(s.mode, StereoMode::SideBySide);
    EXPECT_TRUE(s.crossEyed);
}

TEST(StereoOptions, BadValuesExitWith2NamingTheOption) {
    const std::string out = test::scratchPath("frontends_scratch", "stereo_bad.png");
    const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
        {{"--stereo", "quad-buffer"}, "--stereo"},
        {{"--stereo", "anaglyph", "--anaglyph", "red-green"}, "--anaglyph"},
        {{"--stereo", "anaglyph", "--pop", "sideways"}, "--pop"},
        {{"--stereo", "anaglyph", "--eye-separation", "-1"}, "--eye-separation"},
        {{"--stereo", "anaglyph", "--eye-separation", "nan"}, "--eye-separation"},
        {{"--stereo", "anaglyph", "--eye-separation", "wide"}, "--eye-separation"},
        {{"--stereo", "anaglyph", "--focal-distance", "0"}, "--focal-distance"},
        {{"--stereo", "anaglyph", "--focal-distance", "inf"}, "--focal-distance"},
        {{"--stereo", "anaglyph", "--stereo-method", "blend"}, "--stereo-method"},
        {{"--anti-aliasing", "0"}, "--anti-aliasing"},
        {{"--anti-aliasing", "17"}, "--anti-aliasing"},
        {{"--anti-aliasing", "many"}, "--anti-aliasing"},
        {{"--anaglyph", "red-cyan"}, "--anaglyph"},
        {{"--pop", "out"}, "--pop"},
        {{"--anaglyph-colors"}, "--anaglyph-colors"},
        {{"--stereo-method", "masks"}, "--stereo-method"},
        {{"--stereo", "side-by-side", "--anaglyph", "red-cyan"}, "--anaglyph"},
        {{"--eye-separation", "1"}, "--eye-separation"},
        {{"--focal-distance", "1"}, "--focal-distance"},
        {{"--cross-eyed"}, "--cross-eyed"},
        {{"--stereo", "anaglyph", "--cross-eyed"}, "--cross-eyed"},
    };
    for (const auto& [extra, option] : cases) {
        std::vector<std::string> args = {"render", kSample, "-o", out};
        args.insert(args.end(), extra.begin(), extra.end());
        const test::RunResult r = test::runCapturing(runFacetCommandLine, args);
        EXPECT_EQ(r.code, 2) << option << ": " << r.err;
        EXPECT_NE(r.err.find(option), std::string::npos) << r.err;
    }
}

// The eyes' frustums are perspective: --stereo with --camera-orthographic is an error naming
// both, and either alone is fine.
TEST(StereoOptions, StereoWithCameraOrthographicIsAnError) {
    try {
        parse({kSample, "-o", "x.png", "--stereo", "anaglyph", "--camera-orthographic"});
        ADD_FAILURE() << "no error";
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find("--camera-orthographic"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("--stereo"), std::string::npos);
    }
    EXPECT_TRUE(parse({kSample, "-o", "x.png", "--camera-orthographic"}).view.camera.orthographic);
    EXPECT_EQ(parse({kSample, "-o", "x.png", "--stereo", "side-by-side"}).view.stereo.mode,
              StereoMode::SideBySide);
}

TEST(StereoOptions, SideBySideWritesTwiceTheWidth) {
    const std::string out = test::scratchPath("frontends_scratch", "stereo_pair.png");
    const test::RunResult r =
        test::runCapturing(runFacetCommandLine, {"render", kSample, "-o", out, "--resolution",
                                                 "40,30", "--stereo", "side-by-side"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("(80x30)"), std::string::npos) << r.out;
}

// Goldens (their command lines: tests/support/golden_scenes.cpp). Regenerate with
// FACET_UPDATE_GOLDEN=1, and look at them.
void expectGolden(const std::string& name) {
    const std::string out = test::scratchPath("frontends_scratch", name + ".png");
    const test::RunResult r = test::runCapturing(
        runFacetCommandLine, test::renderArguments(test::goldenScene(name), out));
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(test::matchesGolden(readImage(out), name));
}

TEST(StereoGolden, AnaglyphRedBluePopIn) {
    expectGolden("frontends_stereo_bracket_red_blue_pop_in");
}
TEST(StereoGolden, AnaglyphRedCyanPopOut) {
    expectGolden("frontends_stereo_bracket_red_cyan_pop_out");
}
TEST(StereoGolden, SideBySide) {
    expectGolden("frontends_stereo_bracket_side_by_side");
}
TEST(StereoGolden, AnaglyphColors) {
    expectGolden("frontends_stereo_bracket_anaglyph_colors");
}
TEST(StereoGolden, AntiAliasing8) {
    expectGolden("frontends_bracket_anti_aliasing_8");
}

} // namespace
} // namespace facet
