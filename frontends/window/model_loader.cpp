#include "frontends/window/model_loader.h"

#include <sstream>
#include <utility>

namespace facet {

ModelLoader::ModelLoader(std::function<void()> onChange, std::size_t coarseBudget)
    : onChange_(std::move(onChange)), coarseBudget_(coarseBudget), thread_([this] { run(); }) {}

ModelLoader::~ModelLoader() {
    {
        std::lock_guard lock(mutex_);
        stop_ = true;
        queued_.clear();
    }
    wake_.notify_all();
    thread_.join();
}

void ModelLoader::open(std::vector<std::string> paths, bool replace, const RenderRequest& start,
                       bool reload) {
    {
        std::lock_guard lock(mutex_);
        queued_.push_back(Batch{std::move(paths), replace, reload, start});
    }
    wake_.notify_all();
}

std::optional<LoadedBatch> ModelLoader::takeLoaded() {
    std::lock_guard lock(mutex_);
    if (loaded_.empty()) return std::nullopt;
    LoadedBatch batch = std::move(loaded_.front());
    loaded_.pop_front();
    return batch;
}

std::vector<CoarseModel> ModelLoader::takeCoarse() {
    std::lock_guard lock(mutex_);
    return std::exchange(coarse_, {});
}

LoadProgress ModelLoader::progress() const {
    std::lock_guard lock(mutex_);
    return progress_;
}

bool ModelLoader::loading() const {
    std::lock_guard lock(mutex_);
    return !queued_.empty() || progress_.files > 0 || !loaded_.empty();
}

void ModelLoader::waitIdle() {
    std::unique_lock lock(mutex_);
    wake_.wait(lock, [this] { return queued_.empty() && !working_; });
}

void ModelLoader::run() {
    std::unique_lock lock(mutex_);
    for (;;) {
        wake_.wait(lock, [this] { return stop_ || !queued_.empty(); });
        if (stop_) return;
        Batch batch = std::move(queued_.front());
        queued_.pop_front();
        working_ = true;
        progress_ = LoadProgress{batch.paths.empty() ? std::string() : batch.paths.front(), 0,
                                 int(batch.paths.size())};
        lock.unlock();

        LoadedBatch loaded;
        loaded.replace = batch.replace;
        loaded.reload = batch.reload;
        std::ostringstream messages;
        for (std::size_t i = 0; i < batch.paths.size(); ++i) {
            loaded.models.push_back(loadViewModel(batch.paths[i], batch.start, messages));
            {
                std::lock_guard step(mutex_);
                progress_.done = int(i + 1);
                if (i + 1 < batch.paths.size()) progress_.path = batch.paths[i + 1];
            }
            if (onChange_) onChange_();
        }
        loaded.messages = messages.str();
        std::vector<std::pair<std::shared_ptr<FrameResources>, std::shared_ptr<const Scene>>> todo;
        for (const auto& m : loaded.models)
            if (m->scene) todo.emplace_back(m->resources, m->scene);

        lock.lock();
        loaded_.push_back(std::move(loaded));
        progress_ = LoadProgress{};
        lock.unlock();
        wake_.notify_all();
        if (onChange_) onChange_();

        for (const auto& [resources, scene] : todo) {
            if (lock.owns_lock()) lock.unlock();
            {
                std::lock_guard check(mutex_);
                if (stop_) break;
            }
            std::optional<Scene> coarse = coarseScene(*scene, coarseBudget_);
            if (!coarse) continue;
            CoarseModel model;
            model.of = resources;
            auto coarseResources = std::make_shared<FrameResources>(prepareFrameResources(*coarse));
            coarseResources->bounds = resources->bounds; // the same camera fit, grid and fog
            model.resources = std::move(coarseResources);
            model.scene = std::make_shared<const Scene>(std::move(*coarse));
            {
                std::lock_guard step(mutex_);
                coarse_.push_back(std::move(model));
            }
            if (onChange_) onChange_();
        }
        if (!lock.owns_lock()) lock.lock();
        working_ = false;
        wake_.notify_all();
    }
}

int attachCoarse(ViewSession& session, std::vector<CoarseModel> coarse) {
    int attached = 0;
    for (CoarseModel& c : coarse)
        for (auto& m : session.models)
            if (m->resources == c.of) {
                m->coarseScene = std::move(c.scene);
                m->coarseResources = std::move(c.resources);
                ++attached;
                break;
            }
    return attached;
}

} // namespace facet
