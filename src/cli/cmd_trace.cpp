// `pbrview trace`: the reference path tracer on the same scene flags as `pbrview render`
// (cli/scene_options.h), to PNG or EXR written the same way (image/image_io.h).
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli/command.h"
#include "cli/scene_options.h"
#include "core/error.h"
#include "image/image_io.h"
#include "trace/progress.h"
#include "trace/tracer.h"

namespace pbr::cli {

namespace {

const char* kTraceFooter =
    R"(EXR: linear Rec.709 radiance, alpha = coverage (fraction of primary rays that hit the
model). PNG: exposure, tone map and sRGB encode from shaders/shared (the rasterizer's output
path), opaque unless --background transparent (then alpha = coverage). The image is the same for a given --seed whatever --threads is. With --time-limit the
render stops after the first sample pass that ends past the limit, and the image holds the
samples done so far. Exit status: 0, or 2 for bad input (nothing is written then).)";

struct TraceCommandOptions {
    SceneOptions scene;
    std::string out;
    trace::TraceOptions trace;
    bool progress = false, noProgress = false;
};

void run(const TraceCommandOptions& o) {
    // Everything that can be refused is checked before the (long) render.
    std::filesystem::path out(o.out);
    std::string ext = out.extension().string();
    if (ext != ".png" && ext != ".exr")
        throw Error("--out '" + o.out + "': the file name must end in .png or .exr");
    if (o.trace.spp < 1) throw Error("--spp must be at least 1");
    if (o.trace.maxDepth < 1) throw Error("--max-depth must be at least 1");
    if (o.trace.threads < 0) throw Error("--threads must be >= 0 (0 = all hardware threads)");
    if (!(o.trace.timeLimitSeconds >= 0.0)) throw Error("--time-limit must be >= 0 seconds");
    Scene scene = o.scene.build();
    trace::TraceOptions options = o.trace;
    options.progress = o.progress || (!o.noProgress && trace::ProgressBar::stderrIsTerminal());
    Image image = trace::renderTrace(scene, options);
    saveRender(image, out, scene.view);
}

void setup(CLI::App& app) {
    auto options = std::make_shared<TraceCommandOptions>();
    CLI::App* cmd = app.add_subcommand(
        "trace",
        "Render the scene with the CPU reference path tracer (the shared BSDF, environment\n"
        "importance sampling + BSDF sampling with MIS), to PNG or EXR. Same scene flags and\n"
        "defaults as `pbrview render`: sphere, red_plastic, the studio environment, camera\n"
        "0,0,4.2, fov 30, 512x512, neutral tone mapping; flags override --scene.");
    cmd->footer(kTraceFooter);
    options->scene.add(*cmd);
    cmd->add_option("--spp", options->trace.spp, "samples (camera paths) per pixel (default 256)");
    cmd->add_option("--seed", options->trace.seed, "random seed (default 0)");
    cmd->add_option("--threads", options->trace.threads,
                    "worker threads (default 0 = all hardware threads)");
    cmd->add_option("--max-depth", options->trace.maxDepth,
                    "most scattering events per path (default 1024; Russian roulette ends "
                    "most paths long before)");
    cmd->add_option("--time-limit", options->trace.timeLimitSeconds,
                    "stop after about SECONDS with the samples done so far (default 0 = none)");
    cmd->add_flag("--progress", options->progress,
                  "progress bar on stderr even when it is not a terminal");
    cmd->add_flag("--no-progress", options->noProgress, "no progress bar");
    cmd->add_option("--out", options->out, "output FILE.png or FILE.exr (written atomically)")
        ->required();
    cmd->callback([options] { run(*options); });
}

}  // namespace

PBR_REGISTER_COMMAND(trace, 20, setup);

}  // namespace pbr::cli
