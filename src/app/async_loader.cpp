#include "app/async_loader.h"

#include "image/environment.h"

namespace pbr::app {

std::future<LoadedEnvironment> loadEnvironmentAsync(const std::string& nameOrPath) {
    return std::async(std::launch::async, [nameOrPath]() {
        LoadedEnvironment loaded;
        loaded.name = nameOrPath;
        loaded.equirect = loadEnvironment(nameOrPath);
        loaded.traceMap = std::make_shared<trace::EnvironmentMap>(loaded.equirect);
        return loaded;
    });
}

std::future<LoadedModel> loadModelAsync(const std::string& nameOrPath) {
    return std::async(std::launch::async, [nameOrPath]() {
        LoadedModel loaded;
        loaded.name = nameOrPath;
        // The built-in sphere is traced exactly (as ProgressiveTracer::reset(Scene) does) and
        // ray-cast by the rasterizer (Renderer::setSphere): it loads no mesh.
        if (isAnalyticSphere(nameOrPath)) {
            loaded.traceGeometry = trace::TraceGeometry::makeSphere();
        } else {
            loaded.mesh = loadModel(nameOrPath);
            loaded.traceGeometry = trace::TraceGeometry::makeMesh(loaded.mesh);
        }
        return loaded;
    });
}

}  // namespace pbr::app
