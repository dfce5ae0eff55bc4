// frontends/window/model_loader.h: `facet view`'s files read on a loader thread, so that the
// window stays responsive (and shows a progress bar, frontends/viewer/load_progress.h) while a
// big model loads, and the coarse meshes (frontends/viewer/coarse_mesh.h) built there after.
//
// Contract
// - open(): queues a batch (the files of a command line, of a drop, or to be read again:
//   `reload`, handed back as such) with the start request to read them with; batches are loaded in
//   order, each file by view_session.h loadViewModel(), its messages (warnings, errors) collected
//   in LoadedBatch::messages for the loop to print.
// - takeLoaded(): the oldest batch fully loaded and not taken yet, or nullopt; never waits. The
//   loop puts its models in the session (view_session.h addModels).
// - After a batch is handed over, a coarse scene is built for each of its models with more than
//   `coarseBudget` triangles (coarseScene(), its FrameResources prepared, with the model's
//   bounds); takeCoarse() returns those finished since the last call and attachCoarse() gives
//   each to the session's model that owns the same FrameResources (none when it was replaced).
// - progress(): the batch being read (LoadProgress::files 0: none); loading(): a batch is
//   queued, being read, or loaded and not taken yet (coarse builds not counted); waitIdle(): blocks
//   until everything queued is loaded and every coarse scene built (for tests).
// - onChange (optional): called on the loader thread after each file and each coarse scene,
//   to wake the event loop (SDL_PushEvent is thread-safe).
// - Thread-safety: every member may be called from one thread (the loop's) while the loader
//   works; the loader reads only what open() gave it and the Scenes it made (read-only once
//   handed over). The destructor lets the file being read finish, builds no more coarse
//   scenes, and joins the thread.
#pragma once

#include "frontends/viewer/coarse_mesh.h"
#include "frontends/viewer/load_progress.h"
#include "frontends/window/view_session.h"

#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace facet {

struct LoadedBatch {
    std::vector<std::unique_ptr<ViewModel>> models;
    bool replace = true;
    bool reload = false;  // files read again: for view_session.h reloadedModels()
    std::string messages; // what loading printed, in order
};

struct CoarseModel {
    std::shared_ptr<FrameResources> of; // the model's (exact) resources: its identity
    std::shared_ptr<const Scene> scene;
    std::shared_ptr<FrameResources> resources;
};

class ModelLoader {
public:
    explicit ModelLoader(std::function<void()> onChange = {},
                         std::size_t coarseBudget = kCoarseTriangleBudget);
    ~ModelLoader();
    ModelLoader(const ModelLoader&) = delete;
    ModelLoader& operator=(const ModelLoader&) = delete;

    void open(std::vector<std::string> paths, bool replace, const RenderRequest& start,
              bool reload = false);
    std::optional<LoadedBatch> takeLoaded();
    std::vector<CoarseModel> takeCoarse();
    LoadProgress progress() const;
    bool loading() const;
    void waitIdle();

private:
    struct Batch {
        std::vector<std::string> paths;
        bool replace = true;
        bool reload = false;
        RenderRequest start;
    };
    void run();

    std::function<void()> onChange_;
    std::size_t coarseBudget_;
    mutable std::mutex mutex_;
    std::condition_variable wake_;
    std::deque<Batch> queued_;
    std::deque<LoadedBatch> loaded_;
    std::vector<CoarseModel> coarse_;
    LoadProgress progress_;
    bool working_ = false;
    bool stop_ = false;
    std::thread thread_;
};

// Each coarse scene to the session's model with the same FrameResources; returns how many.
int attachCoarse(ViewSession& session, std::vector<CoarseModel> coarse);

} // namespace facet
