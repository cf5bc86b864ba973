// The parts of the tracer that load a Scene's inputs by name (environment, model) and the
// one-shot render with its time limit and progress bar.
#include <algorithm>
#include <chrono>

#include "core/mesh.h"
#include "image/environment.h"
#include "trace/progress.h"
#include "trace/tracer.h"

namespace pbr::trace {

void ProgressiveTracer::reset(const Scene& scene) {
    std::shared_ptr<const EnvironmentMap> environment = environment_;
    if (!environment || environmentName_ != scene.environment) {
        environment = std::make_shared<EnvironmentMap>(loadEnvironment(scene.environment));
        environmentName_ = scene.environment;
    }
    std::shared_ptr<const TraceGeometry> geometry = geometry_;
    if (!geometry || modelName_ != scene.model) {
        // The built-in sphere is traced exactly, as the rasterizer ray-casts it.
        geometry = isAnalyticSphere(scene.model) ? TraceGeometry::makeSphere()
                                                 : TraceGeometry::makeMesh(loadModel(scene.model));
        modelName_ = scene.model;
    }
    reset(scene, std::move(environment), std::move(geometry));
}

Image renderTrace(const Scene& scene, const TraceOptions& options) {
    ProgressiveTracer tracer(options);
    tracer.reset(scene);
    const int total = options.spp > 0 ? options.spp : 1;
    ProgressBar progress(options.progress, total, options.timeLimitSeconds);
    auto start = std::chrono::steady_clock::now();
    auto elapsed = [&]() {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    // Passes grow geometrically (1, 2, 4, ... spp, at most 1/16 of the total) so the bar moves
    // and the time limit is checked often, at a cost of one thread start per pass.
    int pass = 1;
    const int maxPass = std::max(1, total / 16);
    progress.update(0);
    while (tracer.samplesPerPixel() < total) {
        int n = std::min({pass, maxPass, total - tracer.samplesPerPixel()});
        if (options.timeLimitSeconds > 0.0 && tracer.samplesPerPixel() > 0) {
            // With a limit, a pass only as long as the time left (at the rate so far), so the
            // render ends within about one sample per pixel of the limit.
            double perSample = elapsed() / double(tracer.samplesPerPixel());
            double left = options.timeLimitSeconds - elapsed();
            n = std::clamp(int(left / std::max(perSample, 1e-9)), 1, n);
        }
        tracer.addSamples(n);
        progress.update(tracer.samplesPerPixel());
        if (options.timeLimitSeconds > 0.0 && elapsed() >= options.timeLimitSeconds) break;
        pass *= 2;
    }
    progress.finish(tracer.samplesPerPixel());
    return tracer.image();
}

}  // namespace pbr::trace
