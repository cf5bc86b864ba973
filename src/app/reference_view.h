// reference_view.h — the reference path tracer running progressively on a background thread
// for the traced / split / difference views. Any change of scene restarts it; the GL thread
// picks up a copy of the film whenever a pass has finished.
#pragma once

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "core/scene.h"
#include "image/image.h"
#include "trace/environment_map.h"
#include "trace/geometry.h"

namespace pbr::app {

struct ReferenceFrame {
    Image image;  // linear radiance, alpha = coverage, row 0 at the top
    int samplesPerPixel = 0;
    double elapsedSeconds = 0.0;  // since the last restart
    uint64_t generation = 0;      // which restart it belongs to
};

class ReferenceView {
  public:
    ReferenceView();
    ~ReferenceView();  // stops the worker after its current pass
    ReferenceView(const ReferenceView&) = delete;
    ReferenceView& operator=(const ReferenceView&) = delete;

    // Restarts the film when anything differs from the last request (cheap when nothing did).
    // Returns the generation the request belongs to (ReferenceFrame::generation).
    uint64_t request(const Scene& scene, std::shared_ptr<const trace::EnvironmentMap> environment,
                     std::shared_ptr<const trace::TraceGeometry> geometry);
    // Pauses sampling (the raster view does not need it); request() resumes.
    void pause();
    // The newest finished pass, once (nothing when none is new).
    std::optional<ReferenceFrame> takeFrame();
    int samplesPerPixel() const { return samples_.load(); }
    // An error of the tracer (reported once).
    std::optional<std::string> takeError();

  private:
    void run();

    std::mutex mutex_;
    std::condition_variable wake_;
    bool stop_ = false;
    bool paused_ = true;
    Scene scene_;
    std::shared_ptr<const trace::EnvironmentMap> environment_;
    std::shared_ptr<const trace::TraceGeometry> geometry_;
    uint64_t generation_ = 0;  // bumped by every restart
    std::optional<ReferenceFrame> frame_;
    std::optional<std::string> error_;
    std::atomic<int> samples_{0};
    std::thread worker_;
};

// Two scenes render the same image (everything both renderers read compared).
bool sameRender(const Scene& a, const Scene& b);

}  // namespace pbr::app
