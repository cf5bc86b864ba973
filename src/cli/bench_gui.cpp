// `pbrview bench gui`: frame time of the previewer at 1280x720 with the panel open, raster view,
// on whatever GL the display gives (llvmpipe under Xvfb here). Target: <= 33 ms (30 fps).
//
// Three cases, because the previewer only redraws the raster view when it changes:
//   orbiting   the camera turns every frame, adaptive quality on (what dragging feels like)
//   full       the camera turns every frame, adaptive quality off (full size, 4x MSAA)
//   still      nothing changes (the panel and the cached raster view are drawn again)
#include <algorithm>
#include <cstdio>
#include <numeric>
#include <vector>

#include "app/app.h"
#include "cli/bench.h"
#include "core/error.h"

namespace pbr::cli {

namespace {

struct BenchGuiOptions {
    int frames = 60;
    int warmup = 10;
    std::string size = "1280x720";
    bool profile = false;
    float rasterScale = 1.0f;
};

struct CaseResult {
    double median = 0.0, mean = 0.0, p95 = 0.0;
    app::App::PhaseTimes phases;
    glm::ivec2 rasterSize{0};
    int redraws = 0;
};

CaseResult runCase(app::App& previewer, const BenchGuiOptions& options, bool orbit, bool adaptive,
                   bool refine) {
    previewer.state().adaptiveQuality = adaptive;
    previewer.state().refineWhenStill = refine;
    auto step = [&]() {
        if (orbit) previewer.state().scene.camera.azimuthDeg += 1.0f;
        previewer.frame();
    };
    for (int i = 0; i < options.warmup; ++i) step();
    std::vector<double> ms;
    CaseResult result;
    for (int i = 0; i < options.frames; ++i) {
        step();
        ms.push_back(previewer.lastFrameMs());
        const app::App::PhaseTimes& p = previewer.lastPhaseTimes();
        result.phases.uiMs += p.uiMs / options.frames;
        result.phases.rasterMs += p.rasterMs / options.frames;
        result.phases.displayMs += p.displayMs / options.frames;
        result.phases.imguiMs += p.imguiMs / options.frames;
        result.redraws += previewer.lastFrameRedrewRaster() ? 1 : 0;
    }
    result.rasterSize = previewer.lastRasterSize();
    std::sort(ms.begin(), ms.end());
    result.mean = std::accumulate(ms.begin(), ms.end(), 0.0) / static_cast<double>(ms.size());
    result.median = ms[ms.size() / 2];
    result.p95 = ms[std::min(ms.size() - 1, ms.size() * 95 / 100)];
    return result;
}

void run(const BenchGuiOptions& options) {
    if (!app::displayAvailable())
        throw Error("bench gui needs a display: run it as `xvfb-run -a pbrview bench gui`");
    if (options.frames < 1 || options.warmup < 0) throw Error("bench gui: --frames must be >= 1");
    app::GuiOptions gui;
    parseSize(options.size, gui.width, gui.height);
    gui.frames = 1;  // scripted: no vsync, loading errors are fatal
    app::App previewer(gui);
    previewer.waitUntilReady();
    previewer.setProfiling(options.profile);
    previewer.state().rasterScale = options.rasterScale;
    std::printf("pbrview bench gui\n%s\n", benchMachineLine().c_str());
    std::printf("gl: %s\n", previewer.glDescription().c_str());
    std::printf(
        "window %s, panel open (BRDF plots included), raster view, red_plastic sphere, "
        "studio; %d timed frames after %d warm-up per case; a frame = events, panel, "
        "raster draw if needed, tone map, ImGui draw, glFinish\n\n",
        options.size.c_str(), options.frames, options.warmup);
    std::printf("| case | raster size, MSAA | redraws | median | mean | p95 |%s\n",
                options.profile ? " ui / raster / display / imgui (mean) |" : "");
    std::printf("|---|---|---|---|---|---|%s\n", options.profile ? "---|" : "");
    struct Case {
        const char* name;
        bool orbit, adaptive;
        int msaa;
        bool refine;
    };
    // "still" without the refinement redraws nothing; "still, refining" draws one refinement
    // pass a frame (a slider let go: the live frame first, then the passes).
    const Case cases[] = {{"orbiting (adaptive)", true, true, 1, false},
                          {"orbiting, full quality", true, false, 4, false},
                          {"still", false, true, 4, false},
                          {"still, refining", false, true, 4, true}};
    double interactiveMedian = 0.0;
    for (const Case& c : cases) {
        if (c.refine) previewer.state().scene.camera.azimuthDeg += 1.0f;  // a fresh refinement
        CaseResult r = runCase(previewer, options, c.orbit, c.adaptive, c.refine);
        if (c.orbit && c.adaptive) interactiveMedian = r.median;
        std::printf("| %s | %dx%d, %dx | %d/%d | %.1f ms | %.1f ms | %.1f ms |", c.name,
                    r.rasterSize.x, r.rasterSize.y, c.msaa, r.redraws, options.frames, r.median,
                    r.mean, r.p95);
        if (options.profile)
            std::printf(" %.1f / %.1f / %.1f / %.1f ms |", r.phases.uiMs, r.phases.rasterMs,
                        r.phases.displayMs, r.phases.imguiMs);
        std::printf("\n");
    }
    std::printf("\ntarget <= 33 ms while orbiting: %s (median %.1f ms)\n",
                interactiveMedian <= 33.0 ? "met" : "NOT met", interactiveMedian);
}

void setup(CLI::App& bench) {
    auto options = std::make_shared<BenchGuiOptions>();
    CLI::App* gui = bench.add_subcommand(
        "gui",
        "Frame time of `pbrview gui` (panel open, raster view) at 1280x720: orbiting "
        "with adaptive quality, orbiting at full quality, and still; needs a display "
        "(xvfb-run -a pbrview bench gui)");
    gui->add_option("--frames", options->frames, "timed frames per case")->capture_default_str();
    gui->add_option("--warmup", options->warmup, "untimed frames first, per case")
        ->capture_default_str();
    gui->add_option("--size", options->size, "window size WxH")->capture_default_str();
    gui->add_option("--raster-scale", options->rasterScale,
                    "the panel's raster scale (0.25..1): the view's resolution before adaptation")
        ->check(CLI::Range(0.25f, 1.0f))
        ->capture_default_str();
    gui->add_flag("--profile", options->profile,
                  "also time the phases (ui, raster, display, imgui), each followed by a glFinish");
    gui->callback([options]() { run(*options); });
}

}  // namespace

PBR_REGISTER_BENCH(gui, 60, setup);

}  // namespace pbr::cli
