#include "app/app.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#define GLFW_INCLUDE_NONE  // glad provides the GL declarations
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include "app/screenshot.h"
#include "app/scripted_settings.h"
#include "core/error.h"
#include "diff/flip.h"
#include "diff/heatmap.h"
#include "image/environment.h"

namespace pbr::app {

namespace {

// Panel width in window pixels at content scale 1: room for a slider, its label and a reset.
constexpr float kPanelWidth = 380.0f;
// The interactive frame budget (30 fps, issue 6) and the lowest resolution scale used to meet it:
// 0.2 of 1280x720's view is 180x144 pixels, still a recognisable preview while dragging.
constexpr double kFrameBudgetMs = 33.0;
constexpr float kMinInteractiveScale = 0.2f;
// A still view's refinement: raster::kGuiRefinePasses (256) passes of 4 samples, one a frame
// (16-sample passes were ~200 ms frames on llvmpipe at the 620x600 view of a 1000x600 window;
// 4-sample ones are 63 ms at bench gui's 900x720 view, so a slider still answers within a
// frame), shown once all of them are in: a partial mean is noisier than the live split-sum frame
// it would replace (copper under the studio map at a quarter of the samples was speckled with
// the small lights' reflections).
using raster::kGuiRefinePasses;
// Half-width of the split divider's grab zone, in window pixels at scale 1.
constexpr float kDividerGrab = 6.0f;
// The |raster - traced| view multiplies the display-space difference by this, so that the
// split-sum approximation's few-percent errors are visible.
constexpr float kAbsDifferenceGain = 4.0f;

Bounds boundingSphere(const Mesh& mesh) {
    glm::vec3 lo, hi;
    meshBounds(mesh, lo, hi);
    Bounds bounds;
    bounds.center = 0.5f * (lo + hi);
    float radius2 = 0.0f;
    for (const glm::vec3& p : mesh.positions)
        radius2 = std::max(radius2, glm::dot(p - bounds.center, p - bounds.center));
    bounds.radius = std::max(std::sqrt(radius2), 1e-6f);
    return bounds;
}

std::string lowerExtension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

// What the difference view compares: the display images (exposure, tone map, sRGB encode of
// the shared tonemap.glsl) decoded back to [0, 1] linear, as FLIP's LDR pipeline expects.
Image displayImage(const Image& linear, float exposureEv, int tonemap) {
    Image out(linear.width, linear.height);
    for (size_t i = 0; i < linear.pixels.size(); ++i) {
        glm::vec3 encoded =
            shading::displayEncode(glm::vec3(linear.pixels[i]), exposureEv, tonemap);
        out.pixels[i] = glm::vec4(shading::srgbDecode(encoded), 1.0f);
    }
    return out;
}

Image differenceHeat(const Image& raster, const Image& traced, float exposureEv, int tonemap,
                     bool flip) {
    Image a = displayImage(raster, exposureEv, tonemap);
    Image b = displayImage(traced, exposureEv, tonemap);
    if (flip) {
        std::vector<float> errors = diff::ldrFlip(b, a, diff::defaultPixelsPerDegree());
        return diff::flipHeatmap(errors, a.width, a.height);
    }
    Image out(a.width, a.height);
    for (size_t i = 0; i < a.pixels.size(); ++i) {
        glm::vec3 d = glm::abs(shading::srgbEncode(glm::vec3(a.pixels[i])) -
                               shading::srgbEncode(glm::vec3(b.pixels[i])));
        out.pixels[i] = glm::vec4(shading::srgbDecode(d * kAbsDifferenceGain), 1.0f);
    }
    return out;
}

}  // namespace

App::App(const GuiOptions& options) : options_(options), scripted_(options.frames > 0) {
    // Everything that can be bad input is checked before a window opens.
    state_ = defaultAppState();
    if (!options.scene.empty()) state_.scene = loadSceneFile(options.scene);
    materialUi_.reference = state_.scene.material;
    if (!options.material.empty()) {
        state_.scene.material = loadMaterial(options.material);
        materialUi_.reference = state_.scene.material;
        materialUi_.referenceName = options.material;
    }
    if (!options.model.empty()) state_.scene.model = options.model;
    if (!options.environment.empty()) state_.scene.environment = options.environment;
    for (const std::string& setting : options.settings) applySetting(state_, setting);
    // A model other than the canonical sphere is framed on arrival, unless the camera distance
    // was given (a scene file or --set distance=).
    bool distanceGiven = !options.scene.empty();
    for (const std::string& setting : options.settings)
        distanceGiven = distanceGiven || setting.rfind("distance=", 0) == 0;
    reframeOnModel_ = state_.scene.model != "sphere" && !distanceGiven;
    materialUi_.presets = materialPresetNames();
    materialUi_.environments = environmentNames();

    context_ =
        gl::WindowContext::create(options.width, options.height, "pbrview", options.visible, 0);
    GLFWwindow* window = context_->window();
    // Interactive: vsync. Scripted runs and benchmarks measure the frame itself.
    glfwSwapInterval(scripted_ || !options.visible ? 0 : 1);
    glfwSetWindowUserPointer(window, this);
    glfwSetDropCallback(window, dropCallback);

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // no imgui.ini in the user's folder; the layout is fixed anyway
    ImGui::StyleColorsDark();
    float xscale = 1.0f, yscale = 1.0f;
    glfwGetWindowContentScale(window, &xscale, &yscale);
    contentScale_ = std::max(1.0f, xscale);
    ImGui::GetStyle().ScaleAllSizes(contentScale_);
    io.FontGlobalScale = contentScale_;
    ImGui_ImplGlfw_InitForOpenGL(window, true);
    ImGui_ImplOpenGL3_Init("#version 450 core");

    renderer_ = std::make_unique<raster::Renderer>();
    display_ = std::make_unique<DisplayPass>();
    reference_ = std::make_unique<ReferenceView>();
    startEnvironment(state_.scene.environment);
    startModel(state_.scene.model);
    previousScene_ = state_.scene;  // the first frame is a still one: full quality
    lastFrameStart_ = std::chrono::steady_clock::now();
}

App::~App() {
    reference_.reset();
    if (heatJob_.valid()) heatJob_.wait();
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    context_->makeCurrent();
    display_.reset();
    renderer_.reset();
}

void App::dropCallback(GLFWwindow* window, int count, const char** paths) {
    App* app = static_cast<App*>(glfwGetWindowUserPointer(window));
    for (int i = 0; i < count; ++i) app->dropped_.emplace_back(paths[i]);
}

void App::setMessage(std::string message) {
    message_ = std::move(message);
}

void App::startEnvironment(const std::string& name) {
    if (environmentJob_.busy()) {
        queuedEnvironment_ = name;
        return;
    }
    environmentJob_.start(name, loadEnvironmentAsync(name));
}

void App::startModel(const std::string& name) {
    if (modelJob_.busy()) {
        queuedModel_ = name;
        return;
    }
    modelJob_.start(name, loadModelAsync(name));
}

void App::pollLoads(bool block) {
    try {
        std::optional<LoadedEnvironment> environment;
        if (block && environmentJob_.busy())
            environment = environmentJob_.wait();
        else
            environment = environmentJob_.poll();
        if (environment) {
            // The GPU half: cube, prefilter and irradiance passes, one frame's stall.
            renderer_->setEnvironment(environment->equirect);
            traceEnvironment_ = environment->traceMap;
            environmentName_ = environment->name;
            ++inputsVersion_;
            state_.scene.environment = environment->name;
            environmentReady_ = true;
        }
    } catch (const Error& e) {
        if (scripted_) throw;
        setMessage(e.what());
    }
    if (!environmentJob_.busy() && queuedEnvironment_) {
        std::string next = *queuedEnvironment_;
        queuedEnvironment_.reset();
        startEnvironment(next);
    }
    try {
        std::optional<LoadedModel> model;
        if (block && modelJob_.busy())
            model = modelJob_.wait();
        else
            model = modelJob_.poll();
        if (model) {
            if (isAnalyticSphere(model->name)) {
                renderer_->setSphere();
                bounds_ = Bounds{};  // the unit sphere at the origin
            } else {
                renderer_->setModel(model->mesh);
                bounds_ = boundingSphere(model->mesh);
            }
            traceGeometry_ = model->traceGeometry;
            modelName_ = model->name;
            ++inputsVersion_;
            state_.scene.model = model->name;
            modelReady_ = true;
            if (reframeOnModel_) orbitFrame(state_.scene.camera, bounds_);
            reframeOnModel_ = false;
        }
    } catch (const Error& e) {
        if (scripted_) throw;
        setMessage(e.what());
    }
    if (!modelJob_.busy() && queuedModel_) {
        std::string next = *queuedModel_;
        queuedModel_.reset();
        startModel(next);
    }
}

void App::waitUntilReady() {
    while (environmentJob_.busy() || modelJob_.busy() || queuedEnvironment_ || queuedModel_)
        pollLoads(true);
    if (!environmentReady_ || !modelReady_)
        throw Error("gui: the environment or the model could not be loaded");
}

void App::waitForReference(int spp, double timeoutSeconds) {
    auto start = std::chrono::steady_clock::now();
    auto done = [&]() {
        if (reference_->samplesPerPixel() < spp || tracedSpp_ < spp) return false;
        return state_.mode != ViewMode::Difference || heatReady_;
    };
    while (!done()) {
        if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >
            timeoutSeconds)
            throw Error("gui: the reference view did not reach " + std::to_string(spp) +
                            " spp in " + std::to_string(timeoutSeconds) + " s",
                        1);
        frame();
    }
}

void App::requestScreenshot(const std::string& path) {
    pendingScreenshot_ = path;
}

void App::handleDrops() {
    for (const std::string& path : dropped_) {
        std::string ext = lowerExtension(path);
        if (ext == ".hdr" || ext == ".exr") {
            state_.environmentPath = path;
            startEnvironment(path);
        } else if (ext == ".gltf" || ext == ".glb") {
            state_.modelPath = path;
            reframeOnModel_ = true;
            startModel(path);
        } else if (ext == ".json") {
            try {
                state_.scene.material = loadMaterial(path);
                materialUi_.reference = state_.scene.material;
                materialUi_.referenceName = path;
                state_.materialPath = path;
            } catch (const Error& e) {
                setMessage(e.what());
            }
        } else {
            setMessage(path +
                       ": drop a .hdr/.exr environment, a .gltf/.glb model or a .json "
                       "material");
        }
    }
    dropped_.clear();
}

void App::handleInput(const ViewRect& rect) {
    ImGuiIO& io = ImGui::GetIO();
    if (!io.WantCaptureKeyboard) {
        if (ImGui::IsKeyPressed(GLFW_KEY_F, false)) orbitFrame(state_.scene.camera, bounds_);
        if (ImGui::IsKeyPressed(GLFW_KEY_1, false)) state_.mode = ViewMode::Raster;
        if (ImGui::IsKeyPressed(GLFW_KEY_2, false)) state_.mode = ViewMode::Traced;
        if (ImGui::IsKeyPressed(GLFW_KEY_3, false)) state_.mode = ViewMode::Split;
        if (ImGui::IsKeyPressed(GLFW_KEY_4, false)) state_.mode = ViewMode::Difference;
        if (ImGui::IsKeyPressed(GLFW_KEY_P, false)) pendingScreenshot_ = state_.screenshotPath;
        if (ImGui::IsKeyPressed(GLFW_KEY_H, false) || ImGui::IsKeyPressed(GLFW_KEY_F1, false))
            state_.showHelp = !state_.showHelp;
        if (ImGui::IsKeyPressed(GLFW_KEY_ESCAPE, false))
            glfwSetWindowShouldClose(context_->window(), GLFW_TRUE);
    }
    ImVec2 mouse = io.MousePos;
    float x = static_cast<float>(rect.x), w = static_cast<float>(rect.width);
    bool inView = mouse.x >= x && mouse.x < x + w && mouse.y >= 0.0f &&
                  mouse.y < static_cast<float>(rect.height);
    float dividerX = x + state_.splitPosition * w;
    bool nearDivider = state_.mode == ViewMode::Split &&
                       std::abs(mouse.x - dividerX) <= kDividerGrab * contentScale_ && inView;
    if (io.WantCaptureMouse && !draggingDivider_) return;
    if (nearDivider || draggingDivider_) ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeEW);
    if (ImGui::IsMouseClicked(ImGuiMouseButton_Left) && nearDivider) draggingDivider_ = true;
    if (draggingDivider_) {
        if (!ImGui::IsMouseDown(ImGuiMouseButton_Left))
            draggingDivider_ = false;
        else
            state_.splitPosition = std::clamp((mouse.x - x) / w, 0.0f, 1.0f);
        return;
    }
    if (!inView) return;
    glm::vec2 delta(io.MouseDelta.x, io.MouseDelta.y);
    if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left))
        orbitFrame(state_.scene.camera, bounds_);
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Left, 0.0f)) {
        if (io.KeyShift)
            orbitPan(state_.scene.camera, delta, static_cast<float>(rect.height));
        else
            orbitRotate(state_.scene.camera, delta);
    }
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Right, 0.0f))
        orbitPan(state_.scene.camera, delta, static_cast<float>(rect.height));
    if (io.MouseWheel != 0.0f) orbitZoom(state_.scene.camera, io.MouseWheel);
}

void App::updateReference(int viewWidth, int viewHeight) {
    if (auto error = reference_->takeError()) setMessage("reference: " + *error);
    if (state_.mode == ViewMode::Raster || !traceEnvironment_ || !traceGeometry_) {
        reference_->pause();
        return;
    }
    Scene scene = state_.scene;
    int downscale = std::max(1, state_.traceDownscale);
    scene.view.width = std::max(1, viewWidth / downscale);
    scene.view.height = std::max(1, viewHeight / downscale);
    requestedGeneration_ = reference_->request(scene, traceEnvironment_, traceGeometry_);
    if (std::optional<ReferenceFrame> frame = reference_->takeFrame()) {
        display_->uploadTraced(frame->image);
        tracedSpp_ = frame->samplesPerPixel;
        tracedSeconds_ = frame->elapsedSeconds;
        tracedGeneration_ = frame->generation;
        latestTraced_ = std::move(frame->image);
    }
}

void App::updateDifference() {
    if (state_.mode != ViewMode::Difference) return;
    if (heatJob_.valid() &&
        heatJob_.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
        display_->uploadHeat(heatJob_.get());
        heatReady_ = true;
    }
    if (heatJob_.valid() || !latestTraced_ || !renderer_->ready()) return;
    // Recompute at 1, 2, 4, 8, ... spp of each restart, and when the metric changes: FLIP costs
    // more than a frame, so it runs on a worker like the tracer.
    bool stale = tracedGeneration_ != heatGeneration_ || heatFlip_ != state_.flipDifference ||
                 tracedSpp_ >= 2 * heatSpp_;
    if (!stale) return;
    Scene scene = state_.scene;
    scene.view.width = latestTraced_->width;
    scene.view.height = latestTraced_->height;
    Image raster = renderer_->render(scene);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    heatGeneration_ = tracedGeneration_;
    heatSpp_ = tracedSpp_;
    heatFlip_ = state_.flipDifference;
    heatJob_ = std::async(std::launch::async, [raster = std::move(raster), traced = *latestTraced_,
                                               ev = scene.view.exposureEv, tm = scene.view.tonemap,
                                               flip = heatFlip_]() {
        return differenceHeat(raster, traced, ev, tm, flip);
    });
}

void App::drawOverlay(const ViewRect& rect) {
    ImDrawList* draw = ImGui::GetForegroundDrawList();
    float x = static_cast<float>(rect.x), w = static_cast<float>(rect.width);
    float h = static_cast<float>(rect.height);
    if (state_.mode == ViewMode::Split) {
        float dividerX = x + state_.splitPosition * w;
        draw->AddLine(ImVec2(dividerX, 0.0f), ImVec2(dividerX, h), IM_COL32(255, 255, 255, 200),
                      2.0f * contentScale_);
        draw->AddText(ImVec2(dividerX - 60.0f * contentScale_, 8.0f), IM_COL32_WHITE, "raster");
        draw->AddText(ImVec2(dividerX + 8.0f * contentScale_, 8.0f), IM_COL32_WHITE, "traced");
    }
    char line[160];
    if (state_.mode == ViewMode::Raster) {
        std::snprintf(line, sizeof line, "raster  %.1f ms (%.0f fps)",
                      static_cast<double>(smoothedMs_),
                      smoothedMs_ > 0.0f ? 1000.0 / static_cast<double>(smoothedMs_) : 0.0);
    } else {
        std::snprintf(line, sizeof line, "%s  %.1f ms  reference %d spp  %.1f s",
                      viewModeName(state_.mode), static_cast<double>(smoothedMs_),
                      reference_->samplesPerPixel(), tracedSeconds_);
    }
    draw->AddText(ImVec2(x + 8.0f * contentScale_, h - 22.0f * contentScale_), IM_COL32_WHITE,
                  line);
    bool busy = environmentJob_.busy() || modelJob_.busy();
    if (!environmentReady_ || !modelReady_ || busy) {
        std::string what =
            busy ? "loading " +
                       (environmentJob_.busy() ? environmentJob_.pendingName()
                                               : modelJob_.pendingName()) +
                       "..."
                 : std::string("nothing to show: pick an environment and a model in the panel");
        draw->AddText(ImVec2(x + 8.0f * contentScale_, 8.0f), IM_COL32(255, 220, 120, 255),
                      what.c_str());
    }
}

bool App::frame() {
    auto start = std::chrono::steady_clock::now();
    GLFWwindow* window = context_->window();
    glfwPollEvents();
    if (glfwWindowShouldClose(window)) return false;
    pollLoads(false);
    handleDrops();
    int framebufferWidth = 0, framebufferHeight = 0;
    glfwGetFramebufferSize(window, &framebufferWidth, &framebufferHeight);
    if (framebufferWidth <= 0 || framebufferHeight <= 0) {
        // Minimised: nothing to draw into; wait for events instead of spinning.
        glfwWaitEventsTimeout(0.1);
        return true;
    }

    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    ImGuiIO& io = ImGui::GetIO();
    float windowWidth = std::max(io.DisplaySize.x, 1.0f);
    float windowHeight = std::max(io.DisplaySize.y, 1.0f);
    float panelWidth = std::min(kPanelWidth * contentScale_, 0.5f * windowWidth);
    ViewRect windowRect;  // in window pixels, top-left origin
    windowRect.x = static_cast<int>(panelWidth);
    windowRect.width = std::max(1, static_cast<int>(windowWidth) - windowRect.x);
    windowRect.height = static_cast<int>(windowHeight);
    // The same rectangle in framebuffer pixels (high-DPI: framebuffer > window), GL origin.
    float scale = static_cast<float>(framebufferWidth) / windowWidth;
    ViewRect viewRect;
    viewRect.x = static_cast<int>(std::lround(panelWidth * scale));
    viewRect.y = 0;
    viewRect.width = std::max(1, framebufferWidth - viewRect.x);
    viewRect.height = std::max(1, framebufferHeight);

    PanelStatus status;
    status.environment = environmentName_;
    status.model = modelName_;
    status.environmentLoading = environmentJob_.busy();
    status.modelLoading = modelJob_.busy();
    status.frameMs = smoothedMs_;
    status.fps = smoothedMs_ > 0.0f ? 1000.0f / smoothedMs_ : 0.0f;
    status.viewWidth = viewRect.width;
    status.viewHeight = viewRect.height;
    status.tracedSpp = reference_->samplesPerPixel();
    status.refinePercent = refinePass_ * 100 / kGuiRefinePasses;
    status.tracedSeconds = tracedSeconds_;
    status.message = message_;
    PanelRequests requests = drawPanel(state_, materialUi_, status, panelWidth, windowHeight);
    drawHelpOverlay(&state_.showHelp);
    if (requests.environment) startEnvironment(*requests.environment);
    if (requests.model) {
        reframeOnModel_ = true;
        startModel(*requests.model);
    }
    if (requests.reframe) orbitFrame(state_.scene.camera, bounds_);
    if (requests.screenshot) pendingScreenshot_ = state_.screenshotPath;
    handleInput(windowRect);

    auto phaseStart = std::chrono::steady_clock::now();
    auto phaseEnd = [&]() {
        if (!profiling_) return 0.0;
        glFinish();
        auto now = std::chrono::steady_clock::now();
        double ms = std::chrono::duration<double, std::milli>(now - phaseStart).count();
        phaseStart = now;
        return ms;
    };
    phases_.uiMs =
        profiling_ ? std::chrono::duration<double, std::milli>(phaseStart - start).count() : 0.0;
    bool ready = environmentReady_ && modelReady_;
    // Adaptive quality: a view that changes this frame (drag, slider) is drawn at half scale
    // without MSAA (a quarter of the fragments, the cost that dominates on llvmpipe); the first
    // still frame redraws it at full quality, later still frames reuse it.
    bool changing = !sameRender(state_.scene, previousScene_);
    previousScene_ = state_.scene;
    bool interactive = state_.adaptiveQuality && changing;
    redrewRaster_ = false;
    if (ready) {
        float scaleFactor =
            std::clamp(state_.rasterScale, 0.25f, 1.0f) * (interactive ? interactiveScale_ : 1.0f);
        RasterKey key;
        key.scene = state_.scene;
        key.width = std::max(
            1, static_cast<int>(std::lround(static_cast<float>(viewRect.width) * scaleFactor)));
        key.height = std::max(
            1, static_cast<int>(std::lround(static_cast<float>(viewRect.height) * scaleFactor)));
        key.samples = interactive ? 1 : state_.rasterMsaa;
        key.inputs = inputsVersion_;
        key.scene.view.width = key.width;
        key.scene.view.height = key.height;
        bool same = rasterKey_ && rasterKey_->width == key.width &&
                    rasterKey_->height == key.height && rasterKey_->samples == key.samples &&
                    rasterKey_->inputs == key.inputs && sameRender(rasterKey_->scene, key.scene) &&
                    (state_.refineWhenStill || refinePass_ == 0);
        if (!same) {
            const raster::FrameTargets targets =
                display_->beginRaster(key.width, key.height, key.samples);
            renderer_->draw(key.scene, targets, key.width, key.height);
            display_->endRaster();
            rasterKey_ = std::move(key);
            redrewRaster_ = true;
            refinePass_ = 0;
            lastRasterSize_ = glm::ivec2(rasterKey_->width, rasterKey_->height);
        } else if (state_.refineWhenStill && refinePass_ < kGuiRefinePasses) {
            // A still view: one more refinement pass per frame into the running mean, shown
            // with its last pass; any change above starts over from the live frame.
            const raster::FrameTargets targets = display_->beginRefinePass();
            renderer_->draw(key.scene, targets, key.width, key.height,
                            raster::RefinePass{refinePass_, kGuiRefinePasses});
            redrewRaster_ = refinePass_ + 1 == kGuiRefinePasses;
            display_->accumulateRefinePass(refinePass_, redrewRaster_);
            ++refinePass_;
        }
        phases_.rasterMs = phaseEnd();
        updateReference(viewRect.width, viewRect.height);
        updateDifference();
    }
    drawOverlay(windowRect);
    ImGui::Render();
    phaseEnd();  // the reference and difference updates belong to neither phase

    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, framebufferWidth, framebufferHeight);
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (ready) {
        float splitX = static_cast<float>(viewRect.x) +
                       state_.splitPosition * static_cast<float>(viewRect.width);
        if (state_.mode == ViewMode::Raster) {
            display_->toneMapRaster(state_.scene.view.exposureEv, state_.scene.view.tonemap);
            display_->blitRaster(viewRect);
        } else {
            // A film or heat map of an earlier camera/material is not shown: the raster view
            // stands in until the restarted reference has its first pass.
            bool tracedFresh = tracedGeneration_ == requestedGeneration_;
            bool heatFresh = heatReady_ && heatGeneration_ == requestedGeneration_;
            display_->display(viewRect, state_.mode, splitX, state_.scene.view.exposureEv,
                              state_.scene.view.tonemap, tracedFresh, heatFresh);
        }
    }
    phases_.displayMs = phaseEnd();
    glViewport(0, 0, framebufferWidth, framebufferHeight);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    if (!pendingScreenshot_.empty()) {
        std::string path = std::move(pendingScreenshot_);
        pendingScreenshot_.clear();
        try {
            saveWindowScreenshot(path, framebufferWidth, framebufferHeight);
            setMessage("saved " + path);
        } catch (const Error& e) {
            if (scripted_) throw;
            setMessage(e.what());
        }
    }
    // Finish before the clock stops, so that the time is the GPU's (llvmpipe's) too.
    glFinish();
    phases_.imguiMs = profiling_ ? phaseEnd() : 0.0;
    lastFrameMs_ =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    context_->swapBuffers();
    // Exponential average over ~10 frames for the on-screen figure.
    smoothedMs_ = smoothedMs_ == 0.0f
                      ? static_cast<float>(lastFrameMs_)
                      : 0.9f * smoothedMs_ + 0.1f * static_cast<float>(lastFrameMs_);
    lastFrameStart_ = start;
    // Dynamic resolution while the view changes: steer the interactive scale toward the frame
    // budget, 10% down per frame over it, 5% up per frame well under it.
    if (interactive && redrewRaster_) {
        if (lastFrameMs_ > kFrameBudgetMs)
            interactiveScale_ *= 0.9f;
        else if (lastFrameMs_ < 0.7 * kFrameBudgetMs)
            interactiveScale_ *= 1.05f;
        interactiveScale_ = std::clamp(interactiveScale_, kMinInteractiveScale, 1.0f);
    }
    return true;
}

}  // namespace pbr::app
