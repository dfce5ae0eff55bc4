// frontends/window/frame_worker.h and model_loader.h without a display: a frame job drawn on the
// render thread is byte for byte drawSession()'s, jobs submitted during a frame are folded into
// the latest, and files load (with their coarse meshes) on the loader thread.
#include "frontends/window/frame_stats.h"
#include "frontends/window/frame_worker.h"
#include "frontends/window/model_loader.h"
#include "tests/support/parse_args.h"

#include <atomic>
#include <gtest/gtest.h>
#include <sstream>

namespace facet {
namespace {

const std::string kSample = std::string(FACET_SOURCE_DIR) + "/samples/bracket.stl";

ViewRequest sampleRequest(std::vector<std::string> options = {}) {
    options.insert(options.begin(), {kSample, "-o", "x.png"});
    ViewRequest request;
    request.start = test::parseRenderArgs(options);
    return request;
}

ViewSession openSession(std::vector<std::string> paths, std::vector<std::string> options = {}) {
    ViewSession session = makeViewSession(sampleRequest(options));
    std::ostringstream err;
    openModels(session, paths, true, err);
    return session;
}

FrameJob jobOf(const ViewSession& session, std::uint64_t serial, int width = 160,
               int height = 133) {
    return FrameJob{frameSnapshot(session, false), width, height, serial, false};
}

void expectSameFrame(const ViewSession& a, const ViewSession& b) {
    EXPECT_EQ(a.picture.width, b.picture.width);
    EXPECT_EQ(a.picture.height, b.picture.height);
    EXPECT_EQ(a.picture.color, b.picture.color);
    EXPECT_EQ(a.picture.depth, b.picture.depth);
    EXPECT_EQ(a.status.color, b.status.color);
}

TEST(FrameWorker, AJobGivesDrawSessionsBytesAndTheCamerasItUsed) {
    for (const char* mode : {"solid", "solid+edges"}) {
        ViewSession direct = openSession({kSample}, {"--mode", mode, "--grid"});
        ViewSession live = openSession({kSample}, {"--mode", mode, "--grid"});
        Renderer renderer(2);
        drawSession(direct, renderer, 160, 133);
        FrameWorker worker(2);
        worker.submit(jobOf(live, 7));
        worker.waitIdle();
        EXPECT_FALSE(worker.busy());
        std::optional<FinishedFrame> frame = worker.takeFinished();
        ASSERT_TRUE(frame.has_value());
        EXPECT_EQ(frame->serial, 7u);
        EXPECT_TRUE(frame->error.empty());
        EXPECT_GT(frame->milliseconds, 0.0);
        frame->session.frameMilliseconds = direct.frameMilliseconds; // the status line's time
        EXPECT_FALSE(worker.takeFinished().has_value());             // taken once
        ASSERT_TRUE(adoptFrame(live, frame->session));
        EXPECT_EQ(live.picture.color, direct.picture.color) << mode;
        EXPECT_EQ(live.picture.depth, direct.picture.depth) << mode; // picking reads it
        ASSERT_TRUE(live.models.front()->lastCamera.has_value());
        EXPECT_EQ(live.models.front()->lastCamera->position,
                  direct.models.front()->lastCamera->position);
        EXPECT_EQ(live.models.front()->picture.width, direct.models.front()->picture.width);
        EXPECT_EQ(live.layout.pictureHeight, direct.layout.pictureHeight);
    }
}

TEST(FrameWorker, TheSnapshotIsTheStateWhenSubmittedWhateverTheSessionDoesMeanwhile) {
    ViewSession live = openSession({kSample, kSample});
    ViewSession direct = openSession({kSample, kSample});
    Renderer renderer(2);
    drawSession(direct, renderer, 200, 133);
    drawSession(live, renderer, 200, 133); // cameras to drag from
    FrameWorker worker(2);
    worker.submit(jobOf(direct, 1, 200, 133));
    worker.waitIdle();
    std::optional<FinishedFrame> first = worker.takeFinished();
    ASSERT_TRUE(first.has_value());
    first->session.frameMilliseconds = direct.frameMilliseconds;
    expectSameFrame(first->session, direct);

    FrameJob job = jobOf(live, 2, 200, 133);
    dragSession(live, CameraMotion::Rotate, glm::vec2(40, 10)); // after the snapshot
    worker.submit(std::move(job));
    worker.waitIdle();
    std::optional<FinishedFrame> second = worker.takeFinished();
    ASSERT_TRUE(second.has_value());
    EXPECT_EQ(second->session.picture.color, direct.picture.color); // the unmoved state
}

TEST(FrameWorker, JobsSubmittedDuringAFrameAreFoldedIntoTheLatest) {
    ViewSession session = openSession({kSample});
    Renderer renderer(2);
    drawSession(session, renderer, 320, 253);
    std::atomic<int> drawn{0};
    FrameWorker worker(2, [&] { ++drawn; });
    ViewSession last;
    for (std::uint64_t serial = 1; serial <= 6; ++serial) {
        dragSession(session, CameraMotion::Rotate, glm::vec2(10, 0));
        worker.submit(jobOf(session, serial, 320, 253));
    }
    drawSession(session, renderer, 320, 253); // the latest state, directly
    worker.waitIdle();
    // The first job may have started before the others came; the ones in between never draw.
    EXPECT_GE(drawn.load(), 1);
    EXPECT_LE(drawn.load(), 2);
    std::optional<FinishedFrame> frame = worker.takeFinished();
    ASSERT_TRUE(frame.has_value());
    EXPECT_EQ(frame->serial, 6u);
    EXPECT_EQ(frame->session.picture.color, session.picture.color);
    EXPECT_FALSE(worker.takeFinished().has_value());
    // A recycled frame's framebuffers are drawn into again: the same bytes.
    worker.recycle(std::move(*frame));
    worker.submit(jobOf(session, 7, 320, 253));
    worker.waitIdle();
    frame = worker.takeFinished();
    ASSERT_TRUE(frame.has_value());
    EXPECT_EQ(frame->session.picture.color, session.picture.color);
}

TEST(FrameWorker, AFrameOfReplacedModelsIsNotAdoptedAndADrawErrorIsReported) {
    ViewSession session = openSession({kSample});
    FrameWorker worker(1);
    worker.submit(jobOf(session, 1));
    worker.waitIdle();
    std::optional<FinishedFrame> frame = worker.takeFinished();
    ASSERT_TRUE(frame.has_value());
    std::ostringstream err;
    openModels(session, {kSample}, true, err); // other models (dropped meanwhile)
    EXPECT_FALSE(adoptFrame(session, frame->session));
    EXPECT_FALSE(session.models.front()->lastCamera.has_value());

    // A corrupt scene (an index past its vertices): renderScene throws on the render thread.
    auto bad = std::make_shared<Scene>(*session.models.front()->scene);
    bad->meshes.front().indices.front() = 1u << 30;
    session.models.front()->scene = bad;
    worker.submit(jobOf(session, 2));
    worker.waitIdle();
    frame = worker.takeFinished();
    ASSERT_TRUE(frame.has_value());
    EXPECT_FALSE(frame->error.empty());
}

TEST(FrameWorker, ACoarseSnapshotDrawsTheCoarseMeshesWithTheModelsCameras) {
    ViewSession session = openSession({kSample});
    ViewModel& m = *session.models.front();
    ModelLoader loader({}, 2000);
    std::vector<CoarseModel> coarse;
    coarse.push_back(CoarseModel{m.resources,
                                 std::make_shared<const Scene>(*coarseScene(*m.scene, 2000)),
                                 std::make_shared<FrameResources>()});
    EXPECT_EQ(attachCoarse(session, std::move(coarse)), 1);
    ASSERT_TRUE(m.coarseScene);
    const ViewSession exact = frameSnapshot(session, false);
    const ViewSession rough = frameSnapshot(session, true);
    EXPECT_EQ(exact.models.front()->scene, m.scene);
    EXPECT_EQ(rough.models.front()->scene, m.coarseScene);
    EXPECT_EQ(rough.models.front()->resources, m.coarseResources);
    EXPECT_LE(rough.models.front()->scene->triangleCount(), 2000u);
    // Its frame is adopted by the session it came from.
    Renderer renderer(2);
    ViewSession drawn = frameSnapshot(session, true);
    m.coarseResources->bounds = m.resources->bounds;
    drawSession(drawn, renderer, 160, 133);
    // The status line counts the file's triangles, not the coarse mesh's.
    EXPECT_NE(statusText(drawn).find("   25024 triangles   "), std::string::npos)
        << statusText(drawn);
    EXPECT_TRUE(adoptFrame(session, drawn));
}

TEST(FrameStats, BurstsCountIdleGapsDoNot) {
    FrameStats stats;
    EXPECT_EQ(stats.summary(), "0 frames shown");
    stats.shown(1000.0);
    EXPECT_EQ(stats.summary(), "1 frames shown");
    stats.shown(1016.0);
    stats.shown(1036.0); // a burst: 16 and 20 ms
    stats.shown(5000.0); // idle before it: no interval
    stats.shown(5012.0);
    EXPECT_EQ(stats.frames, 5u);
    EXPECT_EQ(stats.intervals, 3u);
    EXPECT_EQ(stats.worstMilliseconds, 20.0);
    EXPECT_EQ(stats.summary(),
              "5 frames shown; while moving 3 intervals, mean 16.0 ms (62.5 fps), worst 20.0 ms");
    stats.shown(5012.0 + kFrameStatsIdleMilliseconds); // exactly the idle gap: idle
    EXPECT_EQ(stats.intervals, 3u);
}

TEST(FrameWorker, TheStatusLineSaysLoadingBeforeTheFirstFiles) {
    ViewSession session = makeViewSession(ViewRequest{});
    EXPECT_EQ(statusText(session), "no model: drop a file on the window");
    session.loading = true;
    EXPECT_EQ(statusText(frameSnapshot(session, false)), "loading ...");
}

TEST(ModelLoader, LoadsABatchInTheBackgroundWithItsMessagesAndCoarseMeshes) {
    std::atomic<int> changes{0};
    ModelLoader loader([&] { ++changes; }, 4000);
    EXPECT_FALSE(loader.loading());
    const std::string missing = std::string(FACET_SOURCE_DIR) + "/no-such-model.stl";
    loader.open({kSample, missing}, true, sampleRequest().start);
    EXPECT_TRUE(loader.loading()); // queued, being read, or not taken yet
    loader.waitIdle();
    EXPECT_TRUE(loader.loading()); // not taken yet
    EXPECT_EQ(loader.progress().files, 0);
    std::optional<LoadedBatch> batch = loader.takeLoaded();
    ASSERT_TRUE(batch.has_value());
    EXPECT_FALSE(loader.loading());
    EXPECT_FALSE(loader.takeLoaded().has_value());
    ASSERT_EQ(batch->models.size(), 2u);
    EXPECT_TRUE(batch->models[0]->scene);
    EXPECT_FALSE(batch->models[1]->scene);
    EXPECT_NE(batch->messages.find(missing + ": error: cannot open"), std::string::npos)
        << batch->messages;
    EXPECT_GE(changes.load(), 3); // each file, the batch, the coarse mesh

    ViewSession session = makeViewSession(sampleRequest());
    addModels(session, std::move(batch->models), true);
    EXPECT_TRUE(session.tiled);
    std::vector<CoarseModel> coarse = loader.takeCoarse();
    ASSERT_EQ(coarse.size(), 1u); // the file that failed has none
    EXPECT_LE(coarse.front().scene->triangleCount(), 4000u);
    EXPECT_EQ(coarse.front().resources->bounds.min, session.models[0]->resources->bounds.min);
    EXPECT_EQ(coarse.front().resources->bounds.max, session.models[0]->resources->bounds.max);
    EXPECT_EQ(attachCoarse(session, std::move(coarse)), 1);
    EXPECT_TRUE(session.models[0]->coarseScene);
    EXPECT_FALSE(session.models[1]->coarseScene);
}

TEST(ModelLoader, ASmallModelGetsNoCoarseMesh) {
    ModelLoader loader; // the default budget: far above the sample's 25,024 triangles
    loader.open({kSample}, false, sampleRequest().start);
    loader.waitIdle();
    ASSERT_TRUE(loader.takeLoaded().has_value());
    EXPECT_TRUE(loader.takeCoarse().empty());
}

} // namespace
} // namespace facet
