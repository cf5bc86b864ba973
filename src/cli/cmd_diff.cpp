// `pbrview diff TEST REF`: compare two images (PNG, HDR, EXR) with RMSE, PSNR, relMAE, max error
// and LDR-/HDR-FLIP, optionally write the FLIP heat map, exit with an idiff-style status.
#include <cstdio>
#include <memory>

#include "cli/command.h"
#include "core/error.h"
#include "core/scene.h"
#include "diff/diff_files.h"

namespace pbr::cli {

namespace {

const char* kDiffFooter =
    R"(Images are compared in linear radiance (PNG is sRGB-decoded on reading) over the
covered pixels: those where REF's alpha >= 0.5 (--mask alpha, the default), or every
pixel (--mask none). With N covered pixels, c over r,g,b, t = TEST, r = REF:
  RMSE    sqrt(sum (t-r)^2 / 3N)
  PSNR    10 log10(1 / MSE) dB, MSE of the display images displayEncode(x, --exposure,
          --tonemap) in [0,1]; inf when identical (null in --json)
  relMAE  sum |t-r| / sum |r|  (relative mean absolute error; the project's budgets)
  max     max |t-r| over pixels and channels, and its pixel (x, y from the top left)
  FLIP    mean over covered pixels of the FLIP map (Andersson et al. 2020, LDR-FLIP;
          HDR-FLIP per Andersson et al. 2021 when TEST or REF is .exr/.hdr, or --flip hdr),
          observer at --ppd pixels per degree; every pixel's FLIP is in [0,1].

Thresholds apply to the deciding metric: the --metric chosen, FLIP's mean for 'all'.
  --fail T   fail if the metric exceeds T (for psnr: falls below T). Without --fail any
             difference fails (metric > 0, or PSNR < inf), as in idiff.
  --warn T   warn (exit 1) on the same test with T, when it does not fail.
  --fail-percent P  switches both tests to pixels (idiff's semantics): fail (warn) if more
             than P percent of the covered pixels have a pixel error > T. Pixel errors: FLIP
             value (flip, all); max_c |t-r| (rmse); sum_c |t-r| / (sum |r| / N) (relmae,
             whose mean is relMAE). Not available for psnr.
  A covered pixel that is NaN or infinite in either image always fails.

Exit status (as OpenImageIO's idiff): 0 pass, 1 warn, 2 fail, 3 the images differ in
size, 4 a file cannot be read; 2 also for a usage error (bad option, no covered pixel).
--json prints one object with every metric (also for exits 3 and 4, with "error").)";

struct DiffCommandOptions {
    diff::DiffFilesOptions files;
    std::string metric = "all";
    std::string mask = "alpha";
    std::string flip = "auto";
    std::string tonemap;
    double fail = 0.0, failPercent = 0.0, warn = 0.0;
};

diff::Metric parseMetric(const std::string& name) {
    if (name == "flip") return diff::Metric::Flip;
    if (name == "psnr") return diff::Metric::Psnr;
    if (name == "rmse") return diff::Metric::Rmse;
    if (name == "relmae") return diff::Metric::RelMae;
    return diff::Metric::All;
}

void setup(CLI::App& app) {
    auto options = std::make_shared<DiffCommandOptions>();
    CLI::App* cmd = app.add_subcommand(
        "diff", "compare TEST against REF (PNG/HDR/EXR): RMSE, PSNR, relMAE, max error, FLIP");
    cmd->footer(kDiffFooter);
    cmd->add_option("TEST", options->files.testPath, "image under test")->required();
    cmd->add_option("REF", options->files.referencePath, "reference image")->required();
    cmd->add_option("--metric", options->metric, "metric the thresholds apply to")
        ->check(CLI::IsMember({"flip", "psnr", "rmse", "relmae", "all"}))
        ->default_str("all");
    cmd->add_option("--mask", options->mask, "alpha: compare where REF's alpha >= 0.5; none: all")
        ->check(CLI::IsMember({"alpha", "none"}))
        ->default_str("alpha");
    cmd->add_option("--heatmap", options->files.heatmapPath,
                    "write the FLIP error map as a magma PNG (atomically)");
    CLI::Option* fail = cmd->add_option("--fail", options->fail, "fail threshold T");
    CLI::Option* failPercent = cmd->add_option("--fail-percent", options->failPercent,
                                               "fail if more than P % of covered pixels exceed T")
                                   ->check(CLI::Range(0.0, 100.0));
    CLI::Option* warn = cmd->add_option("--warn", options->warn, "warn threshold T");
    cmd->add_flag("--json", options->files.json, "print one JSON object with every metric");
    cmd->add_option("--flip", options->flip, "auto: HDR-FLIP for .exr/.hdr input; ldr; hdr")
        ->check(CLI::IsMember({"auto", "ldr", "hdr"}))
        ->default_str("auto");
    cmd->add_option("--ppd", options->files.settings.pixelsPerDegree,
                    "FLIP observer, pixels per degree (default: 0.7 m from a 0.7 m wide 3840 px "
                    "monitor)")
        ->check(CLI::Range(1.0, 1000.0))
        ->default_str("67.02");
    cmd->add_option("--exposure", options->files.settings.exposureEv,
                    "PSNR display encoding: exposure in EV")
        ->default_str("0");
    cmd->add_option("--tonemap", options->tonemap,
                    "PSNR display encoding: linear|aces|neutral (default: linear for PNG, "
                    "neutral for HDR input)");
    cmd->callback([options, fail, failPercent, warn]() {
        diff::DiffFilesOptions files = options->files;
        diff::DiffSettings& s = files.settings;
        s.metric = parseMetric(options->metric);
        s.mask = options->mask == "none" ? diff::MaskMode::None : diff::MaskMode::Alpha;
        if (fail->count()) s.fail = options->fail;
        if (failPercent->count()) s.failPercent = options->failPercent;
        if (warn->count()) s.warn = options->warn;
        if (options->flip != "auto") files.hdrFlip = options->flip == "hdr";
        if (!options->tonemap.empty()) files.tonemap = parseTonemap(options->tonemap);
        std::fflush(stdout);
        setExitCode(diff::diffFiles(files, stdout, stderr));
    });
}

}  // namespace

PBR_REGISTER_COMMAND(diff, 40, setup);

}  // namespace pbr::cli
