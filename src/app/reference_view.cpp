#include "app/reference_view.h"

#include <chrono>

#include "core/error.h"
#include "trace/tracer.h"

namespace pbr::app {

bool sameRender(const Scene& a, const Scene& b) {
    auto sameMaterial = [](const Material& x, const Material& y) {
        if (x.baseColor != y.baseColor || x.model != y.model) return false;
        for (const MaterialParameter& p : materialParameters())
            if (x.*p.field != y.*p.field) return false;
        return true;
    };
    return a.model == b.model && a.environment == b.environment &&
           a.environmentRotationDeg == b.environmentRotationDeg &&
           a.camera.azimuthDeg == b.camera.azimuthDeg &&
           a.camera.elevationDeg == b.camera.elevationDeg &&
           a.camera.distance == b.camera.distance && a.camera.target == b.camera.target &&
           a.camera.fovYDeg == b.camera.fovYDeg && a.view.width == b.view.width &&
           a.view.height == b.view.height && a.view.background.kind == b.view.background.kind &&
           a.view.background.color == b.view.background.color &&
           a.energyCompensation == b.energyCompensation && sameMaterial(a.material, b.material);
}

ReferenceView::ReferenceView() : worker_([this]() { run(); }) {}

ReferenceView::~ReferenceView() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    worker_.join();
}

uint64_t ReferenceView::request(const Scene& scene,
                                std::shared_ptr<const trace::EnvironmentMap> environment,
                                std::shared_ptr<const trace::TraceGeometry> geometry) {
    uint64_t generation = 0;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        bool changed = generation_ == 0 || !sameRender(scene, scene_) ||
                       environment != environment_ || geometry != geometry_;
        if (changed) {
            scene_ = scene;
            environment_ = std::move(environment);
            geometry_ = std::move(geometry);
            ++generation_;
            frame_.reset();
            samples_ = 0;
        }
        generation = generation_;
        if (!changed && !paused_) return generation;
        paused_ = false;
    }
    wake_.notify_all();
    return generation;
}

void ReferenceView::pause() {
    std::lock_guard<std::mutex> lock(mutex_);
    paused_ = true;
}

std::optional<ReferenceFrame> ReferenceView::takeFrame() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::optional<ReferenceFrame> frame = std::move(frame_);
    frame_.reset();
    return frame;
}

std::optional<std::string> ReferenceView::takeError() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::optional<std::string> error = std::move(error_);
    error_.reset();
    return error;
}

void ReferenceView::run() {
    // One thread fewer than the machine has: the GL thread (and llvmpipe) keeps the UI moving.
    trace::TraceOptions options;
    unsigned hardware = std::thread::hardware_concurrency();
    options.threads = hardware > 2 ? static_cast<int>(hardware) - 1 : 1;
    trace::ProgressiveTracer tracer(options);
    uint64_t tracedGeneration = 0;
    auto start = std::chrono::steady_clock::now();
    for (;;) {
        Scene scene;
        uint64_t generation = 0;
        std::shared_ptr<const trace::EnvironmentMap> environment;
        std::shared_ptr<const trace::TraceGeometry> geometry;
        {
            std::unique_lock<std::mutex> lock(mutex_);
            wake_.wait(lock, [this]() { return stop_ || (!paused_ && generation_ > 0); });
            if (stop_) return;
            generation = generation_;
            if (generation != tracedGeneration) {
                scene = scene_;
                environment = environment_;
                geometry = geometry_;
            }
        }
        try {
            if (generation != tracedGeneration) {
                tracer.reset(scene, std::move(environment), std::move(geometry));
                tracedGeneration = generation;
                start = std::chrono::steady_clock::now();
            }
            tracer.addSamples(1);
            ReferenceFrame frame;
            frame.image = tracer.image();
            frame.samplesPerPixel = tracer.samplesPerPixel();
            frame.elapsedSeconds =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            frame.generation = generation;
            std::lock_guard<std::mutex> lock(mutex_);
            // A restart during the pass makes this film stale: drop it.
            if (generation_ == generation) {
                frame_ = std::move(frame);
                samples_ = frame_->samplesPerPixel;
            }
        } catch (const std::exception& e) {
            std::lock_guard<std::mutex> lock(mutex_);
            error_ = e.what();
            paused_ = true;
        }
    }
}

}  // namespace pbr::app
