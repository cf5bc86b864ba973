// `pbrview render`: one headless rasterizer frame (split-sum IBL) to PNG or EXR, through OSMesa
// or EGL. The scene comes from the defaults (sphere, red_plastic, studio), then --scene FILE.json,
// then the individual flags, so a flag always wins over the file.
#include <cstdio>
#include <filesystem>
#include <string>

#include "cli/command.h"
#include "cli/scene_options.h"
#include "core/error.h"
#include "core/lap_clock.h"
#include "core/scene.h"
#include "image/image_io.h"
#include "raster/renderer.h"

namespace pbr::cli {

namespace {

struct RenderOptions {
    SceneOptions scene;
    std::string backend = "osmesa", out;
    int supersample = 1;
    bool refine = false;
    bool stageTimes = false;
    bool noCache = false;
};

// Wall and process CPU milliseconds (core/lap_clock.h) of the steps of one render, printed by
// --stage-times as "name=wall/cpu" (bench raster reads them to break its cold-start figure down).
class StageTimes {
  public:
    void lap(const char* name) {
        LapTime time = clock_.lap();
        char entry[80];
        std::snprintf(entry, sizeof entry, " %s=%.1f/%.1f", name, time.wallMs, time.cpuMs);
        text_ += entry;
    }
    const std::string& text() const { return text_; }

  private:
    LapClock clock_;
    std::string text_;
};

void run(const RenderOptions& o) {
    // Everything that can be refused is checked before any GL work or file write.
    std::filesystem::path out(o.out);
    std::string ext = out.extension().string();
    if (ext != ".png" && ext != ".exr")
        throw Error("--out '" + o.out + "': the file name must end in .png or .exr");
    gl::Backend backend = gl::parseBackend(o.backend);
    Scene scene = o.scene.build();
    raster::RenderSettings settings;
    settings.supersample = o.supersample;
    settings.refinePasses = o.refine ? raster::kRefinePasses : 0;
    settings.iblCache = !o.noCache;
    StageTimes times;
    raster::StageHook lap;
    if (o.stageTimes) lap = [&times](const char* stage) { times.lap(stage); };
    Image image = raster::renderRaster(scene, backend, settings, lap);
    saveRender(image, out, scene.view);
    times.lap("save");
    if (o.stageTimes) std::fprintf(stderr, "stage ms (wall/cpu):%s\n", times.text().c_str());
}

void setup(CLI::App& app) {
    auto options = std::make_shared<RenderOptions>();
    CLI::App* cmd = app.add_subcommand(
        "render",
        "Render one frame with the rasterizer (split-sum IBL) headless, to PNG or EXR.\n"
        "Default scene: sphere, red_plastic, the studio environment, camera 0,0,4.2, fov 30,\n"
        "512x512, neutral tone mapping. Flags override --scene. EXR: linear Rec.709 radiance,\n"
        "alpha = coverage. PNG: exposure, tone map and sRGB encode (shaders/shared/tonemap.glsl),\n"
        "opaque unless --background transparent (then alpha = coverage).");
    options->scene.add(*cmd);
    cmd->add_option("--backend", options->backend,
                    "osmesa (default; llvmpipe) | egl (set EGL_PLATFORM=surfaceless for "
                    "llvmpipe without a GPU)");
    cmd->add_option("--supersample", options->supersample,
                    "render at N x the size and box-filter down (1..4, default 1; 4x MSAA always)")
        ->check(CLI::Range(1, 4));
    cmd->add_flag("--refine", options->refine, kRefineHelp);
    cmd->add_flag("--no-cache", options->noCache, kNoCacheHelp);
    cmd->add_flag("--stage-times", options->stageTimes,
                  "print the wall/CPU milliseconds of each step to stderr (bench raster uses it)");
    cmd->add_option("--out", options->out, "output FILE.png or FILE.exr (written atomically)")
        ->required();
    cmd->callback([options] { run(*options); });
}

}  // namespace

PBR_REGISTER_COMMAND(render, 10, setup);

}  // namespace pbr::cli
