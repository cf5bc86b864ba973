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
        loaded.mesh = loadModel(nameOrPath);
        // The canonical sphere is traced exactly (as ProgressiveTracer::reset(Scene) does); the
        // rasterizer draws the UV-sphere mesh of the same radius.
        loaded.traceGeometry = nameOrPath == "sphere" ? trace::TraceGeometry::makeSphere()
                                                      : trace::TraceGeometry::makeMesh(loaded.mesh);
        return loaded;
    });
}

}  // namespace pbr::app
