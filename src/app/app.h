// app.h — the previewer: one window, the panel, the raster view and the progressive reference.
// gui.cpp runs it interactively or scripted; `pbrview bench gui` drives frame() directly.
#pragma once

#include <chrono>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/app_state.h"
#include "app/async_loader.h"
#include "app/display_pass.h"
#include "app/gui.h"
#include "app/orbit_controls.h"
#include "app/panels.h"
#include "app/reference_view.h"
#include "gl/window_context.h"
#include "raster/renderer.h"

namespace pbr::app {

class App {
  public:
    // Opens the window (throws pbr::Error without a display), applies --scene, --material,
    // --model, --env and every --set in that order, and starts loading the environment/model.
    explicit App(const GuiOptions& options);
    ~App();
    App(const App&) = delete;
    App& operator=(const App&) = delete;

    // Blocks until the environment and the model are on the GPU (scripted runs, benchmarks);
    // rethrows their loading error.
    void waitUntilReady();
    // For the traced views: blocks (drawing frames) until the reference has `spp` samples and,
    // in the difference view, a heat map; at most `timeoutSeconds`.
    void waitForReference(int spp, double timeoutSeconds);
    // One frame: events, panel, view, swap. Returns false once the window should close.
    bool frame();
    // Saves the whole window as it is after the next frame's drawing.
    void requestScreenshot(const std::string& path);
    // Milliseconds the last frame took from its start to after glFinish (benchmarks).
    double lastFrameMs() const { return lastFrameMs_; }
    // With profiling on, frame() also finishes the GL work after each phase and records it:
    // ui = events + panel (CPU), raster = Renderer::draw + resolve, display = clear + tone-map
    // pass, imgui = ImGui's draw (+ a screenshot when one is due).
    struct PhaseTimes {
        double uiMs = 0.0, rasterMs = 0.0, displayMs = 0.0, imguiMs = 0.0;
    };
    void setProfiling(bool on) { profiling_ = on; }
    const PhaseTimes& lastPhaseTimes() const { return phases_; }
    // Whether the last frame redrew the raster view, and at which size (framebuffer pixels).
    bool lastFrameRedrewRaster() const { return redrewRaster_; }
    glm::ivec2 lastRasterSize() const { return lastRasterSize_; }
    AppState& state() { return state_; }
    std::string glDescription() const { return context_->description(); }

  private:
    void startEnvironment(const std::string& name);
    void startModel(const std::string& name);
    void pollLoads(bool block);
    void handleInput(const ViewRect& windowRect);
    void handleDrops();
    void updateReference(int viewWidth, int viewHeight);
    void updateDifference();
    void drawOverlay(const ViewRect& windowRect);
    void setMessage(std::string message);
    static void dropCallback(GLFWwindow* window, int count, const char** paths);

    GuiOptions options_;
    std::unique_ptr<gl::WindowContext> context_;
    AppState state_;
    MaterialUi materialUi_;
    std::unique_ptr<raster::Renderer> renderer_;
    std::unique_ptr<DisplayPass> display_;
    std::unique_ptr<ReferenceView> reference_;
    AsyncJob<LoadedEnvironment> environmentJob_;
    AsyncJob<LoadedModel> modelJob_;
    std::string environmentName_, modelName_;  // what the renderer has
    std::shared_ptr<const trace::EnvironmentMap> traceEnvironment_;
    std::shared_ptr<const trace::TraceGeometry> traceGeometry_;
    Bounds bounds_;
    bool environmentReady_ = false, modelReady_ = false;
    // The traced film on screen and, for the difference view, the heat map's job.
    int tracedSpp_ = 0;
    double tracedSeconds_ = 0.0;
    uint64_t tracedGeneration_ = 0;
    uint64_t requestedGeneration_ = 0;  // the reference's current restart
    std::optional<Image> latestTraced_;
    std::future<Image> heatJob_;
    int heatSpp_ = -1;
    bool heatFlip_ = true;
    uint64_t heatGeneration_ = 0;
    bool heatReady_ = false;
    // Split-view divider drag, and the help overlay.
    bool draggingDivider_ = false;
    // The raster view is redrawn only when what it shows changed (rasterKey_ differs).
    struct RasterKey {
        Scene scene;
        int width = 0, height = 0, samples = 0;
        uint64_t inputs = 0;
    };
    std::optional<RasterKey> rasterKey_;
    uint64_t inputsVersion_ = 0;  // bumped by every environment or model upload
    std::string pendingScreenshot_;
    std::vector<std::string> dropped_;  // files dropped on the window since the last frame
    // A load asked for while one of its kind runs starts when that one is done (replacing a
    // running std::async future would block until it finishes).
    std::optional<std::string> queuedEnvironment_, queuedModel_;
    bool reframeOnModel_ = false;
    bool scripted_ = false;
    std::string message_;
    double lastFrameMs_ = 0.0;
    bool profiling_ = false;
    bool redrewRaster_ = false;
    int refinePass_ = 0;  // refinement passes folded into the raster view since its live frame
    float interactiveScale_ = 0.5f;  // raster scale while the view changes (dynamic resolution)
    glm::ivec2 lastRasterSize_{0};
    Scene previousScene_;
    PhaseTimes phases_;
    float smoothedMs_ = 0.0f;
    std::chrono::steady_clock::time_point lastFrameStart_;
    float contentScale_ = 1.0f;
};

}  // namespace pbr::app
