// async_loader.h — loads environments and models on a worker thread so that the window keeps
// drawing while a file is read and the tracer's sampling tables are built. Only the GPU half
// (the IBL bake, the mesh upload) is left for the GL thread: one frame.
#pragma once

#include <future>
#include <memory>
#include <optional>
#include <string>

#include "core/mesh.h"
#include "image/image.h"
#include "trace/environment_map.h"
#include "trace/geometry.h"

namespace pbr::app {

struct LoadedEnvironment {
    std::string name;
    Image equirect;
    std::shared_ptr<const trace::EnvironmentMap> traceMap;
};

struct LoadedModel {
    std::string name;
    Mesh mesh;  // empty for the built-in sphere (isAnalyticSphere)
    std::shared_ptr<const trace::TraceGeometry> traceGeometry;
};

// One job of each kind at a time; a newer request replaces the result of an older one.
template <typename T>
class AsyncJob {
  public:
    bool busy() const { return future_.valid(); }
    const std::string& pendingName() const { return pendingName_; }
    // Returns the finished result once (rethrows the job's pbr::Error), else nothing.
    std::optional<T> poll() {
        if (!future_.valid() ||
            future_.wait_for(std::chrono::seconds(0)) != std::future_status::ready)
            return std::nullopt;
        return future_.get();
    }
    T wait() { return future_.get(); }
    void start(std::string name, std::future<T> future) {
        pendingName_ = std::move(name);
        future_ = std::move(future);
    }

  private:
    std::future<T> future_;
    std::string pendingName_;
};

std::future<LoadedEnvironment> loadEnvironmentAsync(const std::string& nameOrPath);
std::future<LoadedModel> loadModelAsync(const std::string& nameOrPath);

}  // namespace pbr::app
