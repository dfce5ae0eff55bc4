// frontends/window/view_measure.h: the measure mode on a session without a display: clicks on
// the bracket sample snap to its corners and print the exact distance; the overlay is drawn over
// the window, never into the model picture.
#include "frontends/viewer/measure.h"
#include "frontends/viewer/measure_overlay.h"
#include "frontends/window/view_measure.h"
#include "tests/support/parse_args.h"

#include <cmath>
#include <gtest/gtest.h>
#include <sstream>

namespace facet {
namespace {

const std::string kSample = std::string(FACET_SOURCE_DIR) + "/samples/bracket.stl";

ViewSession openSession(std::vector<std::string> models) {
    std::vector<std::string> options = models;
    options.insert(options.end(), {"-o", "x.png"});
    ViewRequest request;
    request.start = test::parseRenderArgs(options);
    ViewSession session = makeViewSession(request);
    std::ostringstream err;
    openModels(session, models, true, err);
    return session;
}

// The window pixel (y down) where a world point of the first model is drawn.
glm::ivec2 windowPixelOf(const ViewSession& session, glm::vec3 world) {
    const ViewModel& m = *session.models.front();
    const std::optional<CellPoint> p =
        projectToCell(*m.lastCamera, m.picture.width, m.picture.height, world);
    EXPECT_TRUE(p);
    const int x = m.picture.x + int(std::floor(p->window.x));
    const int glRow = m.picture.y + int(std::floor(p->window.y));
    return {x, session.layout.pictureHeight - 1 - glRow};
}

// The bracket's plate: 120 x 50, its top face at z = 10, seen from above in the default view.
constexpr glm::vec3 kCornerA{-60, -25, 10};
constexpr glm::vec3 kCornerB{60, 25, 10};

ViewSession drawnSession(Renderer& renderer, std::vector<std::string> models = {kSample}) {
    ViewSession session = openSession(models);
    drawSession(session, renderer, 320, 253);
    return session;
}

TEST(ViewMeasure, TwoClicksNearCornersPrintTheExactDistance) {
    Renderer renderer(2);
    ViewSession session = drawnSession(renderer);
    std::ostringstream out;
    // The pixels the corners fall in (the plate's edges have a vertex every 0.625 units, 1.3
    // pixels here, so only there is the corner the nearest vertex; their centres are not it).
    const glm::ivec2 a = windowPixelOf(session, kCornerA);
    const glm::ivec2 b = windowPixelOf(session, kCornerB);
    EXPECT_FALSE(measureClick(session, a, true, out)); // not in measure mode
    toggleMeasureMode(session);
    EXPECT_TRUE(session.measuring);
    EXPECT_TRUE(measureClick(session, a, true, out));
    EXPECT_EQ(out.str(), ""); // one point: nothing to print yet
    EXPECT_TRUE(measureClick(session, b, true, out));
    EXPECT_EQ(out.str(), "distance 130 (120, 50, 0) from (-60, -25, 10) to (60, 25, 10)\n");
    const std::vector<glm::vec3> both{kCornerA, kCornerB};
    EXPECT_EQ(session.models.front()->measured, both);
    // A third click starts again.
    EXPECT_TRUE(measureClick(session, b, true, out));
    EXPECT_EQ(session.models.front()->measured, std::vector<glm::vec3>{kCornerB});
    // Leaving the mode drops the points.
    toggleMeasureMode(session);
    EXPECT_FALSE(session.measuring);
    EXPECT_TRUE(session.models.front()->measured.empty());
}

TEST(ViewMeasure, ShiftPicksTheSurfaceTheBackgroundNothing) {
    Renderer renderer(2);
    ViewSession session = drawnSession(renderer);
    setMeasureMode(session, true);
    std::ostringstream out;
    const glm::ivec2 nearA = windowPixelOf(session, kCornerA) + glm::ivec2(3, -2);
    EXPECT_TRUE(measureClick(session, nearA, false, out));
    const glm::vec3 p = session.models.front()->measured.at(0);
    EXPECT_NE(p, kCornerA);                                     // not snapped
    EXPECT_NEAR(p.z, 10.0f, 0.01f);                             // on the plate's top face
    EXPECT_NEAR(p.x, kCornerA.x, 2.0f);                         // a few pixels from the corner
    EXPECT_FALSE(measureClick(session, {2, 2}, true, out));     // the background
    EXPECT_FALSE(measureClick(session, {160, 245}, true, out)); // the status line
    EXPECT_EQ(session.models.front()->measured.size(), 1u);
    EXPECT_EQ(out.str(), "");
}

TEST(ViewMeasure, OnASheetTheModelUnderTheClick) {
    Renderer renderer(2);
    ViewSession session = drawnSession(renderer, {kSample, kSample});
    ASSERT_TRUE(session.tiled);
    setMeasureMode(session, true);
    std::ostringstream out;
    ViewModel& left = *session.models[0];
    ViewModel& right = *session.models[1];
    const auto centre = [&](const ViewModel& m) {
        return glm::ivec2(m.picture.x + m.picture.width / 2,
                          session.layout.pictureHeight - 1 - (m.picture.y + m.picture.height / 2));
    };
    EXPECT_TRUE(measureClick(session, centre(right), true, out));
    EXPECT_EQ(right.measured.size(), 1u);
    EXPECT_TRUE(measureClick(session, centre(left), true, out)); // another model: starts there
    EXPECT_EQ(left.measured.size(), 1u);
    EXPECT_TRUE(right.measured.empty());
    EXPECT_EQ(out.str(), "");
}

TEST(ViewMeasure, APressIsAClickUnlessItMovedMoreThanTheSlop) {
    MeasureClick click;
    EXPECT_FALSE(measureRelease(click, {10, 10})); // no press
    measurePress(click, {10, 10});
    measureMotion(click, {13, 7});
    EXPECT_EQ(measureRelease(click, {12, 12}), glm::ivec2(10, 10));
    measurePress(click, {10, 10});
    measureMotion(click, {14, 10}); // a drag
    measureMotion(click, {10, 10}); // and back: still a drag
    EXPECT_FALSE(measureRelease(click, {10, 10}));
    measurePress(click, {10, 10});
    EXPECT_FALSE(measureRelease(click, {10, 14}));
}

TEST(ViewMeasure, TheOverlayIsOnTheWindowNotOnThePicture) {
    Renderer renderer(2);
    ViewSession session = drawnSession(renderer);
    composeWindow(session);
    const ColorBuffer plain = session.window.color;
    const ColorBuffer picture = session.picture.color;
    drawMeasure(session, renderer); // off: nothing
    EXPECT_EQ(session.window.color, plain);
    setMeasureMode(session, true);
    std::ostringstream out;
    measureClick(session, windowPixelOf(session, kCornerA), true, out);
    measureClick(session, windowPixelOf(session, kCornerB), true, out);
    composeWindow(session);
    drawMeasure(session, renderer);
    EXPECT_EQ(session.picture.color, picture);
    // The line's middle: the plate's centre, drawn in the measure colour.
    const glm::ivec2 middle = windowPixelOf(session, (kCornerA + kCornerB) * 0.5f);
    const int glRow = session.layout.height - 1 - middle.y;
    EXPECT_EQ(session.window.colorAt(middle.x, glRow), packRgba8(glm::vec4(kMeasureColor, 1)));
    EXPECT_NE(session.window.color, plain);
    // The status line is left alone.
    for (int y = 0; y < session.layout.statusHeight; ++y)
        for (int x = 0; x < session.layout.width; ++x)
            ASSERT_EQ(session.window.colorAt(x, y), plain[std::size_t(y) * 320 + x]);
}

} // namespace
} // namespace facet
