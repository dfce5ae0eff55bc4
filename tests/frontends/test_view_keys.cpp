// frontends/viewer/view_keys.h: which key is which, what each changes (exact values), and the
// refusals the menus make.
#include "frontends/viewer/cut_sections.h"
#include "frontends/viewer/fog_settings.h"
#include "frontends/viewer/materials.h"
#include "frontends/viewer/view_keys.h"
#include "frontends/viewer/view_menus.h"
#include "frontends/viewer/walk.h"
#include "frontends/viewer/walk_motion.h"
#include "tests/support/test_bounds.h"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>

namespace facet {
namespace {

using test::box;

const Bounds kBox = box({0, 0, 0}, {20, 10, 4}); // centre (10, 5, 2)

ViewController controllerWith(const ViewSettings& start = {}) {
    return makeViewController(start, kBox);
}

// A frame's camera: 40 units in front of the box centre, looking at it along -z.
Camera frameCamera() {
    Camera c;
    c.position = {10, 5, 42};
    c.focalPoint = {10, 5, 2};
    return c;
}

void press(ViewController& c, ViewKey key, const Camera* camera = nullptr,
           const ModelTexture* texture = nullptr) {
    applyViewKey(c, key, ViewKeyContext{camera, texture});
}

TEST(ViewKeys, KeyNames) {
    const ViewSettings plain;
    const std::vector<std::pair<std::string, ViewKey>> keys{{"Tab", ViewKey::DisplayModeNext},
                                                            {"N", ViewKey::MaterialNext},
                                                            {"T", ViewKey::Texture},
                                                            {"C", ViewKey::Cut},
                                                            {"X", ViewKey::CutPlaneNext},
                                                            {".", ViewKey::CutDeeper},
                                                            {",", ViewKey::CutBack},
                                                            {"]", ViewKey::CutTiltUp},
                                                            {"[", ViewKey::CutTiltDown},
                                                            {"V", ViewKey::CutCap},
                                                            {"F", ViewKey::Fog},
                                                            {"=", ViewKey::FogDenser},
                                                            {"+", ViewKey::FogDenser},
                                                            {"Keypad +", ViewKey::FogDenser},
                                                            {"-", ViewKey::FogThinner},
                                                            {"Keypad -", ViewKey::FogThinner},
                                                            {"G", ViewKey::Grid},
                                                            {"Space", ViewKey::Walk},
                                                            {"E", ViewKey::Anaglyph},
                                                            {"I", ViewKey::PopIn},
                                                            {"O", ViewKey::PopOut}};
    for (const auto& [name, key] : keys) {
        EXPECT_EQ(viewKey(name, false, plain), key) << name;
        EXPECT_FALSE(keyAction(name)) << name << " is also a camera or window key";
    }
    EXPECT_EQ(viewKey("Tab", true, plain), ViewKey::DisplayModePrevious);
    EXPECT_EQ(viewKey("N", true, plain), ViewKey::MaterialPrevious);
    // The camera and window keys are keyAction()'s; arrows and WASD do nothing here.
    for (const char* name : {"1",    "Keypad 3", "R",      "Home",   "S",        "F2", "F12", "P",
                             "F1",   "H",        "Escape", "Q",      "W",        "A",  "D",   "Up",
                             "Down", "Left",     "Right",  "PageUp", "PageDown", "M",  "Z",   ""})
        EXPECT_FALSE(viewKey(name, false, plain)) << name;
}

TEST(ViewKeys, WalkKeysWinInWalkthroughAndArrowsChangeTheEyesInStereo) {
    ViewSettings walking;
    walking.camera.walk = true;
    walking.stereo.mode = StereoMode::Anaglyph; // walkthrough wins over the eye keys
    const std::vector<std::pair<std::string, ViewKey>> walk{
        {"Up", ViewKey::WalkForward},      {"W", ViewKey::WalkForward},
        {"Down", ViewKey::WalkBack},       {"S", ViewKey::WalkBack},
        {"Left", ViewKey::WalkTurnLeft},   {"A", ViewKey::WalkTurnLeft},
        {"Right", ViewKey::WalkTurnRight}, {"D", ViewKey::WalkTurnRight},
        {"PageUp", ViewKey::WalkLookUp},   {"PageDown", ViewKey::WalkLookDown}};
    for (const auto& [name, key] : walk) EXPECT_EQ(viewKey(name, false, walking), key) << name;
    EXPECT_EQ(viewKey("Space", false, walking), ViewKey::Walk);
    EXPECT_EQ(viewKey("G", false, walking), ViewKey::Grid);
    EXPECT_FALSE(viewKey("F2", false, walking)); // the screenshot in walkthrough
    ViewSettings stereo;
    stereo.stereo.mode = StereoMode::Anaglyph;
    EXPECT_EQ(viewKey("Left", false, stereo), ViewKey::EyesNarrower);
    EXPECT_EQ(viewKey("Right", false, stereo), ViewKey::EyesWider);
    EXPECT_FALSE(viewKey("Up", false, stereo));
    EXPECT_FALSE(viewKey("S", false, stereo));
}

TEST(ViewKeys, OnlyStepsRepeatWhileHeld) {
    for (ViewKey key :
         {ViewKey::WalkForward, ViewKey::WalkBack, ViewKey::WalkTurnLeft, ViewKey::WalkTurnRight,
          ViewKey::WalkLookUp, ViewKey::WalkLookDown, ViewKey::CutDeeper, ViewKey::CutBack,
          ViewKey::CutTiltUp, ViewKey::CutTiltDown, ViewKey::FogDenser, ViewKey::FogThinner,
          ViewKey::EyesWider, ViewKey::EyesNarrower})
        EXPECT_TRUE(viewKeyRepeats(key)) << int(key);
    for (ViewKey key :
         {ViewKey::DisplayModeNext, ViewKey::DisplayModePrevious, ViewKey::MaterialNext,
          ViewKey::MaterialPrevious, ViewKey::Texture, ViewKey::Cut, ViewKey::CutPlaneNext,
          ViewKey::CutCap, ViewKey::Fog, ViewKey::Grid, ViewKey::Walk, ViewKey::Anaglyph,
          ViewKey::PopIn, ViewKey::PopOut})
        EXPECT_FALSE(viewKeyRepeats(key)) << int(key);
}

TEST(ViewKeys, DisplayModeCyclesBothWaysInModeOrder) {
    ViewController c = controllerWith();
    const DisplayStyle order[] = {DisplayStyle::Wireframe, DisplayStyle::Points,
                                  DisplayStyle::SolidEdges, DisplayStyle::SolidWireframe,
                                  DisplayStyle::Solid};
    for (DisplayStyle style : order) {
        press(c, ViewKey::DisplayModeNext);
        EXPECT_EQ(c.settings.display.style, style);
        EXPECT_EQ(c.start.display.style, style);
    }
    press(c, ViewKey::DisplayModePrevious);
    EXPECT_EQ(c.settings.display.style, DisplayStyle::SolidWireframe);
}

TEST(ViewKeys, MaterialCyclesDefaultAndEveryPreset) {
    const auto presets = materialPresets();
    ViewController c = controllerWith();
    EXPECT_FALSE(c.settings.overrideFileMaterials);
    for (std::size_t i = 0; i < presets.size(); ++i) {
        press(c, ViewKey::MaterialNext);
        EXPECT_TRUE(sameMaterial(c.settings.material, toMaterial(presets[i]))) << i;
        EXPECT_TRUE(c.settings.overrideFileMaterials);
        EXPECT_TRUE(sameMaterial(c.start.material, toMaterial(presets[i])));
    }
    press(c, ViewKey::MaterialNext); // round to "default", GL's material over the file's
    EXPECT_TRUE(sameMaterial(c.settings.material, Material{}));
    EXPECT_TRUE(c.settings.overrideFileMaterials);
    press(c, ViewKey::MaterialPrevious);
    EXPECT_TRUE(sameMaterial(c.settings.material, toMaterial(presets.back())));
    press(c, ViewKey::MaterialPrevious);
    EXPECT_TRUE(sameMaterial(c.settings.material, toMaterial(presets[presets.size() - 2])));
    // From the file's materials, previous is the last preset.
    ViewController file = controllerWith();
    press(file, ViewKey::MaterialPrevious);
    EXPECT_TRUE(sameMaterial(file.settings.material, toMaterial(presets.back())));
}

TEST(ViewKeys, TextureOffAndOnAgain) {
    ViewSettings start;
    start.texture.image = "wood.png";
    start.texture.mapping = TextureMapping::Cylinder;
    start.texture.repeat = 3;
    const ModelTexture commandLine = start.texture;
    ViewController c = controllerWith(start);
    press(c, ViewKey::Texture, nullptr, &commandLine);
    EXPECT_TRUE(c.settings.texture.image.empty());
    EXPECT_TRUE(c.start.texture.image.empty());
    press(c, ViewKey::Texture, nullptr, &commandLine);
    EXPECT_EQ(c.settings.texture.image, "wood.png");
    EXPECT_EQ(c.settings.texture.mapping, TextureMapping::Cylinder);
    EXPECT_EQ(c.settings.texture.repeat, 3.0f);
    EXPECT_EQ(c.start.texture.image, "wood.png");
    // Without --texture the key does nothing.
    ViewController none = controllerWith();
    const ModelTexture empty;
    press(none, ViewKey::Texture, nullptr, &empty);
    EXPECT_TRUE(none.settings.texture.image.empty());
    press(none, ViewKey::Texture);
    EXPECT_TRUE(none.settings.texture.image.empty());
}

TEST(ViewKeys, CutOnOffAndThePlaneCycle) {
    ViewController c = controllerWith();
    press(c, ViewKey::Cut);
    ASSERT_EQ(c.settings.cut.planes.size(), 1u);
    EXPECT_EQ(c.settings.cut.planes[0].kind, CutPlaneKind::XY);
    EXPECT_FALSE(c.settings.cut.planes[0].keepLarger);
    EXPECT_EQ(c.start.cut.planes.size(), 1u);
    for (CutPlaneKind kind : {CutPlaneKind::XZ, CutPlaneKind::YZ, CutPlaneKind::XY}) {
        press(c, ViewKey::CutPlaneNext);
        ASSERT_EQ(c.settings.cut.planes.size(), 1u);
        EXPECT_EQ(c.settings.cut.planes[0].kind, kind);
    }
    press(c, ViewKey::CutDeeper);
    EXPECT_NE(c.settings.cut.namedOffset, 0.0f);
    press(c, ViewKey::CutPlaneNext); // a new plane goes through the centre
    EXPECT_EQ(c.settings.cut.namedOffset, 0.0f);
    press(c, ViewKey::Cut);
    EXPECT_TRUE(c.settings.cut.planes.empty());
    EXPECT_TRUE(c.start.cut.planes.empty());
    press(c, ViewKey::CutPlaneNext); // without a cut: xy
    ASSERT_EQ(c.settings.cut.planes.size(), 1u);
    EXPECT_EQ(c.settings.cut.planes[0].kind, CutPlaneKind::XY);
    // From several planes, or a kept larger side: xy.
    ViewSettings two;
    two.cut.planes = {CutPlaneChoice{CutPlaneKind::YZ}, CutPlaneChoice{CutPlaneKind::XZ}};
    ViewController several = controllerWith(two);
    press(several, ViewKey::CutPlaneNext);
    ASSERT_EQ(several.settings.cut.planes.size(), 1u);
    EXPECT_EQ(several.settings.cut.planes[0].kind, CutPlaneKind::XY);
    press(c, ViewKey::CutCap);
    EXPECT_TRUE(c.settings.cut.cap);
    EXPECT_TRUE(c.start.cut.cap);
    press(c, ViewKey::CutCap);
    EXPECT_FALSE(c.settings.cut.cap);
}

TEST(ViewKeys, CutMovesByATwentiethOfTheExtentIntoTheKeptPart) {
    ViewSettings start;
    start.cut.planes = {CutPlaneChoice{CutPlaneKind::XY}}; // keeps z <= 2 + offset
    ViewController c = controllerWith(start);
    const float step = 4.0f * kCutStepFraction; // the box is 4 deep along z
    press(c, ViewKey::CutDeeper);
    EXPECT_EQ(c.settings.cut.namedOffset, -step);
    EXPECT_EQ(c.start.cut.namedOffset, -step);
    press(c, ViewKey::CutBack);
    press(c, ViewKey::CutBack);
    EXPECT_EQ(c.settings.cut.namedOffset, step);
    ViewSettings larger;
    larger.cut.planes = {CutPlaneChoice{CutPlaneKind::YZ, glm::vec4(0), true}}; // keeps x >= 10
    ViewController l = controllerWith(larger);
    press(l, ViewKey::CutDeeper);
    EXPECT_EQ(l.settings.cut.namedOffset, 20.0f * kCutStepFraction);
    // An explicit plane 2 y - 10 >= 0 (y >= 5): extent 10 along y, D -= step * |n|.
    ViewSettings explicitPlane;
    explicitPlane.cut.planes = {CutPlaneChoice{CutPlaneKind::Explicit, {0, 2, 0, -10}}};
    ViewController e = controllerWith(explicitPlane);
    press(e, ViewKey::CutDeeper);
    EXPECT_EQ(e.settings.cut.planes[0].coefficients,
              glm::vec4(0, 2, 0, -10 - 10.0f * kCutStepFraction * 2.0f));
    EXPECT_EQ(e.settings.cut.namedOffset, 0.0f);
}

TEST(ViewKeys, CutTiltTurnsTheNormalAboutAnAxisThroughThePlanesCentre) {
    ViewSettings start;
    start.cut.planes = {CutPlaneChoice{CutPlaneKind::XY}};
    start.cut.namedOffset = 1.0f; // the plane z = 3
    ViewController c = controllerWith(start);
    press(c, ViewKey::CutTiltUp);
    ASSERT_EQ(c.settings.cut.planes.size(), 1u);
    const CutPlaneChoice& tilted = c.settings.cut.planes[0];
    EXPECT_EQ(tilted.kind, CutPlaneKind::Explicit);
    // xy keeps z <= 3: normal (0, 0, -1), turned about x; the pivot (10, 5, 3).
    const glm::vec3 normal = rotateAboutAxis({0, 0, -1}, {1, 0, 0}, kCutTiltDegrees);
    EXPECT_EQ(glm::vec3(tilted.coefficients), normal);
    EXPECT_EQ(tilted.coefficients.w, -glm::dot(normal, glm::vec3(10, 5, 3)));
    EXPECT_EQ(normal.x, 0.0f);
    EXPECT_FLOAT_EQ(normal.y, std::sin(glm::radians(5.0f)));
    EXPECT_EQ(c.start.cut.planes[0].coefficients, tilted.coefficients);
    press(c, ViewKey::CutTiltDown); // back, about the same axis (x stays the smallest)
    const glm::vec4 back = c.settings.cut.planes[0].coefficients;
    EXPECT_NEAR(back.x, 0.0f, 1e-7f);
    EXPECT_NEAR(back.y, 0.0f, 1e-6f);
    EXPECT_NEAR(back.z, -1.0f, 1e-6f);
    EXPECT_NEAR(back.w, 3.0f, 1e-5f);
    // yz tilts about y, xz about x.
    ViewSettings yz;
    yz.cut.planes = {CutPlaneChoice{CutPlaneKind::YZ}};
    ViewController y = controllerWith(yz);
    press(y, ViewKey::CutTiltDown);
    EXPECT_EQ(glm::vec3(y.settings.cut.planes[0].coefficients),
              rotateAboutAxis({-1, 0, 0}, {0, 1, 0}, -kCutTiltDegrees));
    ViewSettings xz;
    xz.cut.planes = {CutPlaneChoice{CutPlaneKind::XZ}};
    ViewController x = controllerWith(xz);
    press(x, ViewKey::CutTiltUp);
    EXPECT_EQ(glm::vec3(x.settings.cut.planes[0].coefficients),
              rotateAboutAxis({0, -1, 0}, {1, 0, 0}, kCutTiltDegrees));
}

TEST(ViewKeys, FogOnOffAndDensity) {
    ViewController c = controllerWith();
    const Camera camera = frameCamera();
    press(c, ViewKey::FogDenser, &camera); // no fog: nothing
    EXPECT_FALSE(c.settings.fog.mode);
    EXPECT_FALSE(c.settings.fog.end);
    press(c, ViewKey::Fog);
    EXPECT_EQ(c.settings.fog.mode, FogMode::Linear);
    EXPECT_EQ(c.start.fog.mode, FogMode::Linear);
    press(c, ViewKey::FogDenser); // no frame yet: nothing
    EXPECT_FALSE(c.settings.fog.end);
    const FogDistances d = defaultFogDistances(camera, kBox);
    press(c, ViewKey::FogDenser, &camera);
    EXPECT_EQ(c.settings.fog.start, d.start);
    EXPECT_EQ(c.settings.fog.end, d.start + (d.end - d.start) / kFogDensityStep);
    EXPECT_EQ(c.start.fog.end, c.settings.fog.end);
    ViewSettings linear;
    linear.fog.mode = FogMode::Linear;
    linear.fog.start = 10.0f;
    linear.fog.end = 30.0f;
    ViewController l = controllerWith(linear);
    press(l, ViewKey::FogDenser, &camera);
    EXPECT_EQ(l.settings.fog.end, 26.0f);
    press(l, ViewKey::FogThinner, &camera);
    EXPECT_EQ(l.settings.fog.end, 30.0f);
    EXPECT_EQ(l.settings.fog.start, 10.0f);
    ViewSettings exp;
    exp.fog.mode = FogMode::Exp2;
    ViewController e = controllerWith(exp);
    press(e, ViewKey::FogThinner, &camera);
    EXPECT_EQ(e.settings.fog.density, d.density / kFogDensityStep);
    e.settings.fog.density = 0.5f;
    press(e, ViewKey::FogDenser, &camera);
    EXPECT_EQ(e.settings.fog.density, 0.625f);
    // A density that would overflow is refused.
    e.settings.fog.density = std::numeric_limits<float>::max();
    press(e, ViewKey::FogDenser, &camera);
    EXPECT_EQ(e.settings.fog.density, std::numeric_limits<float>::max());
    press(c, ViewKey::Fog);
    EXPECT_FALSE(c.settings.fog.mode);
}

TEST(ViewKeys, GridAndPop) {
    ViewController c = controllerWith();
    press(c, ViewKey::Grid);
    EXPECT_TRUE(c.settings.grid.enabled);
    EXPECT_TRUE(c.start.grid.enabled);
    press(c, ViewKey::Grid);
    EXPECT_FALSE(c.settings.grid.enabled);
    press(c, ViewKey::PopOut);
    EXPECT_EQ(c.settings.stereo.pop, StereoPop::Out);
    EXPECT_EQ(c.start.stereo.pop, StereoPop::Out);
    press(c, ViewKey::PopIn);
    EXPECT_EQ(c.settings.stereo.pop, StereoPop::In);
}

TEST(ViewKeys, AnaglyphIsRefusedWhereTheMenusRefuseIt) {
    ViewSettings plain;
    EXPECT_TRUE(viewKeyAllowed(plain, ViewKey::Anaglyph, false));
    EXPECT_FALSE(viewKeyAllowed(plain, ViewKey::Anaglyph, true)); // a sheet
    ViewSettings ortho;
    ortho.camera.orthographic = true;
    EXPECT_FALSE(viewKeyAllowed(ortho, ViewKey::Anaglyph, false));
    for (ViewKey key : {ViewKey::Grid, ViewKey::Fog, ViewKey::Cut, ViewKey::Walk, ViewKey::PopOut,
                        ViewKey::DisplayModeNext, ViewKey::MaterialNext})
        EXPECT_TRUE(viewKeyAllowed(ortho, key, true));
    // Exactly menuActionAllowed() on the same change.
    for (bool sheet : {false, true})
        for (const ViewSettings& s : {plain, ortho})
            EXPECT_EQ(
                viewKeyAllowed(s, ViewKey::Anaglyph, sheet),
                menuActionAllowed(s, {MenuCommand::Stereo, int(StereoMode::Anaglyph)}, sheet));
    ViewController c = controllerWith();
    press(c, ViewKey::Anaglyph);
    EXPECT_EQ(c.settings.stereo.mode, StereoMode::Anaglyph);
    EXPECT_EQ(c.start.stereo.mode, StereoMode::Anaglyph);
    EXPECT_TRUE(viewKeyAllowed(c.settings, ViewKey::Anaglyph, true)); // off is always allowed
    press(c, ViewKey::Anaglyph);
    EXPECT_EQ(c.settings.stereo.mode, StereoMode::Off);
    ViewSettings sideBySide;
    sideBySide.stereo.mode = StereoMode::SideBySide;
    ViewController s = controllerWith(sideBySide);
    press(s, ViewKey::Anaglyph);
    EXPECT_EQ(s.settings.stereo.mode, StereoMode::Anaglyph);
}

TEST(ViewKeys, EyeSeparationFromTheDefaultOrTheGivenOne) {
    ViewSettings stereo;
    stereo.stereo.mode = StereoMode::Anaglyph;
    ViewController c = controllerWith(stereo);
    const Camera camera = frameCamera(); // F = 40, S = F / 20 = 2
    press(c, ViewKey::EyesWider, &camera);
    EXPECT_EQ(c.settings.stereo.eyeSeparation, 2.5f);
    EXPECT_EQ(c.start.stereo.eyeSeparation, 2.5f);
    press(c, ViewKey::EyesNarrower, &camera);
    press(c, ViewKey::EyesNarrower, &camera);
    EXPECT_EQ(c.settings.stereo.eyeSeparation, 1.6f);
    ViewController off = controllerWith();
    press(off, ViewKey::EyesWider, &camera);
    EXPECT_FALSE(off.settings.stereo.eyeSeparation);
}

TEST(ViewKeys, WalkthroughOnOffAndItsMoves) {
    ViewSettings start;
    start.standardView = ViewName::Iso;
    start.camera.position = glm::vec3(1, 2, 3);
    start.camera.azimuthDegrees = 30.0f;
    start.camera.viewAngle = 40.0f;
    ViewController c = controllerWith(start);
    c.camera = frameCamera();
    c.pivot = {1, 1, 1};
    press(c, ViewKey::Walk);
    for (const ViewSettings* s : {&c.settings, &c.start}) {
        EXPECT_TRUE(s->camera.walk);
        EXPECT_FALSE(s->standardView);
        EXPECT_FALSE(s->camera.position);
        EXPECT_FALSE(s->camera.azimuthDegrees);
        EXPECT_EQ(s->camera.viewAngle, 40.0f); // kept, as --walk --camera-view-angle
    }
    EXPECT_FALSE(c.camera);
    EXPECT_EQ(c.pivot, kBox.center());
    // A move from the last frame's camera, then from the moved one.
    const Camera walkStart = walkCamera(kBox, UpAxis::PosY, std::nullopt, 40.0f);
    press(c, ViewKey::WalkForward); // no frame yet: nothing
    EXPECT_FALSE(c.camera);
    press(c, ViewKey::WalkForward, &walkStart);
    ASSERT_TRUE(c.camera);
    const float step = walkStepLength(kBox, UpAxis::PosY);
    EXPECT_EQ(step, 1.0f);
    EXPECT_EQ(c.camera->position, walkStart.position + glm::vec3(0, 0, -1));
    press(c, ViewKey::WalkTurnLeft, &walkStart);
    const Camera expected = walkMotion(walkMotion(walkStart, {0, 1, 0}, WalkMove::Forward, step),
                                       {0, 1, 0}, WalkMove::TurnLeft, step);
    EXPECT_EQ(c.camera->focalPoint, expected.focalPoint);
    EXPECT_EQ(c.settings.camera.walk, true); // moves change only the camera
    press(c, ViewKey::Walk);
    EXPECT_FALSE(c.settings.camera.walk);
    EXPECT_FALSE(c.start.camera.walk);
    EXPECT_FALSE(c.camera);
}

TEST(ViewKeys, FilesOpenedLaterGetEveryChangeButTheTexture) {
    ViewSettings start;
    start.texture.image = "wood.png";
    const ModelTexture commandLine = start.texture;
    ViewController c = controllerWith(start);
    ViewSettings later = start;
    for (ViewKey key :
         {ViewKey::Texture, ViewKey::Grid, ViewKey::Cut, ViewKey::CutCap, ViewKey::MaterialNext,
          ViewKey::DisplayModeNext, ViewKey::Anaglyph, ViewKey::Walk}) {
        press(c, key, nullptr, &commandLine);
        applyViewKeyToStart(later, key, c.settings);
    }
    EXPECT_EQ(later.texture.image, "wood.png");
    EXPECT_TRUE(later.grid.enabled);
    EXPECT_EQ(later.cut.planes.size(), 1u);
    EXPECT_TRUE(later.cut.cap);
    EXPECT_TRUE(later.overrideFileMaterials);
    EXPECT_EQ(later.display.style, DisplayStyle::Wireframe);
    EXPECT_EQ(later.stereo.mode, StereoMode::Anaglyph);
    EXPECT_TRUE(later.camera.walk);
}

} // namespace
} // namespace facet
