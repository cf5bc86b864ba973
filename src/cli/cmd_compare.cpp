// `pbrview compare`: render one scene with the rasterizer (split-sum IBL) and with the reference
// path tracer, write both and raster | trace | FLIP heat map side by side, and print the metrics
// of `pbrview diff` (raster as TEST, trace as REF, over the trace's covered pixels).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>

#include "cli/command.h"
#include "cli/scene_options.h"
#include "core/error.h"
#include "diff/diff_metrics.h"
#include "diff/diff_report.h"
#include "diff/heatmap.h"
#include "diff/side_by_side.h"
#include "image/image_io.h"
#include "raster/renderer.h"
#include "trace/tracer.h"

namespace pbr::cli {

namespace {

const char* kCompareFooter =
    R"(Writes into --out-dir: raster.exr and trace.exr (linear Rec.709, alpha = coverage;
`pbrview diff raster.exr trace.exr` gives the same numbers), and compare.png: raster |
trace (both with the scene's exposure and tone map) | FLIP heat map (magma, 0 black to
1 white). Metrics as `pbrview diff` defines them (see `pbrview diff --help`), HDR-FLIP,
PSNR on the scene's display encoding, over the pixels the trace covers (alpha >= 0.5).
The difference is the split-sum approximation plus the trace's Monte Carlo noise: give
enough --spp for the noise to sit well under the error you care about.
Exit status: 0, or with --fail T: 2 when relMAE > T, 1 when relMAE > --warn T;
2 also for bad input.)";

struct CompareOptions {
    SceneOptions scene;
    std::string outDir;
    std::string backend = "osmesa";
    int supersample = 1;
    bool refine = false;
    int spp = 256;
    uint64_t seed = 0;
    int threads = 0;
    double fail = 0.0, warn = 0.0;
    bool json = false;
    bool noCache = false;
};

void run(const CompareOptions& o, bool failSet, bool warnSet) {
    gl::Backend backend = gl::parseBackend(o.backend);
    Scene scene = o.scene.build();
    if (o.spp < 1) throw Error("--spp must be at least 1");
    std::filesystem::path dir(o.outDir);
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw Error("--out-dir '" + o.outDir + "': cannot create the folder: " + ec.message());

    raster::RenderSettings rasterSettings;
    rasterSettings.supersample = o.supersample;
    rasterSettings.refinePasses = o.refine ? raster::kRefinePasses : 0;
    rasterSettings.iblCache = !o.noCache;
    Image raster = raster::renderRaster(scene, backend, rasterSettings);
    trace::TraceOptions traceOptions;
    traceOptions.spp = o.spp;
    traceOptions.seed = o.seed;
    traceOptions.threads = o.threads;
    traceOptions.progress = !o.json;
    Image traced = trace::renderTrace(scene, traceOptions);

    diff::DiffSettings settings;
    settings.metric = diff::Metric::RelMae;
    settings.mask = diff::MaskMode::Alpha;
    settings.hdrFlip = true;
    settings.exposureEv = scene.view.exposureEv;
    settings.tonemap = scene.view.tonemap;
    // No --fail: report only (diff's "any difference fails" would make every compare fail).
    settings.fail = failSet ? o.fail : std::numeric_limits<double>::infinity();
    if (warnSet) settings.warn = o.warn;
    diff::DiffReport report = diff::compareImages(raster, traced, settings);

    const std::filesystem::path rasterPath = dir / "raster.exr", tracePath = dir / "trace.exr",
                                panelsPath = dir / "compare.png";
    saveExr(raster, rasterPath);
    saveExr(traced, tracePath);
    Image panels =
        diff::sideBySide({diff::displayed(raster, scene.view.exposureEv, scene.view.tonemap),
                          diff::displayed(traced, scene.view.exposureEv, scene.view.tonemap),
                          diff::flipHeatmap(report.flipMap, report.width, report.height)});
    savePng(panels, panelsPath, 0.0f, shading::TONEMAP_LINEAR);

    if (o.json) {
        nlohmann::json object = diff::reportJson(report, settings);
        object["raster"] = rasterPath.string();
        object["trace"] = tracePath.string();
        object["side_by_side"] = panelsPath.string();
        object["spp"] = o.spp;
        object["scene"] = sceneToJson(scene);
        std::printf("%s\n", object.dump(2).c_str());
    } else {
        std::printf("raster        %s\ntrace         %s (%d spp)\nside by side  %s\n%s",
                    rasterPath.c_str(), tracePath.c_str(), o.spp, panelsPath.c_str(),
                    diff::reportText(report, settings).c_str());
    }
    std::fflush(stdout);
    setExitCode(report.status);
}

void setup(CLI::App& app) {
    auto options = std::make_shared<CompareOptions>();
    CLI::App* cmd = app.add_subcommand(
        "compare",
        "Render one scene with the rasterizer and with the path tracer; write both and\n"
        "raster | trace | heat map side by side; print RMSE, PSNR, relMAE, max error, FLIP.\n"
        "Scene flags as for `pbrview render`.");
    cmd->footer(kCompareFooter);
    options->scene.add(*cmd);
    cmd->add_option("--out-dir", options->outDir,
                    "folder for raster.exr, trace.exr and compare.png (created if missing)")
        ->required();
    cmd->add_option("--spp", options->spp, "path tracer samples per pixel (default 256)")
        ->check(CLI::Range(1, 1 << 20));
    cmd->add_option("--seed", options->seed, "path tracer seed (default 0)");
    cmd->add_option("--threads", options->threads, "path tracer threads (default 0: all)")
        ->check(CLI::Range(0, 1024));
    cmd->add_option("--backend", options->backend, "rasterizer GL backend: osmesa (default) | egl");
    cmd->add_option("--supersample", options->supersample,
                    "rasterizer: render at N x the size and box-filter down (1..4, default 1)")
        ->check(CLI::Range(1, 4));
    cmd->add_flag("--refine", options->refine, std::string("rasterizer: ") + kRefineHelp);
    CLI::Option* fail = cmd->add_option("--fail", options->fail, "exit 2 when relMAE > T");
    CLI::Option* warn = cmd->add_option("--warn", options->warn, "exit 1 when relMAE > T");
    cmd->add_flag("--no-cache", options->noCache, kNoCacheHelp);
    cmd->add_flag("--json", options->json, "print one JSON object (pbrview diff's keys + paths)");
    cmd->callback([options, fail, warn] { run(*options, fail->count() > 0, warn->count() > 0); });
}

}  // namespace

PBR_REGISTER_COMMAND(compare, 32, setup);

}  // namespace pbr::cli
