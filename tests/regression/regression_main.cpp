// regression_main.cpp — the image-regression driver. ctest runs `check` once per scene; the
// re-baseline target runs `rebaseline` (the only mode that writes goldens; the suite never does).
//
//   pbr_regression check      --scenes F --golden DIR --work DIR --report DIR NAME [--set k=v]...
//   pbr_regression rebaseline --scenes F --golden DIR [NAME...]
//   pbr_regression measure    --scenes F --golden DIR --work DIR --set k=v [--set k=v]...
//   pbr_regression lint       --scenes F --golden DIR
//   pbr_regression sensitivity --scenes F --golden DIR --work DIR --set k=v NAME
//
// check: renders NAME with the rasterizer (OSMesa), writes it as its golden would be written
// (WORK/NAME.png), and compares it with GOLDEN/NAME.png by mean LDR-FLIP over the whole image
// (background included: a broken skybox is a regression too). Exit 0 pass, 1 fail (the report is
// written and its path printed), 2 bad input. --set perturbs the material (the sensitivity test).
// measure: for every scene, the FLIP that the perturbation --set causes against the golden (how
// the tolerances in scenes.json were chosen). sensitivity: exit 0 when NAME's tolerance catches
// the perturbation between two fresh renders (the suite's check that tolerances can fail).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "../tool_cli.h"
#include "core/error.h"
#include "core/material_io.h"
#include "diff/diff_metrics.h"
#include "image/image_io.h"
#include "raster/renderer.h"
#include "regression_report.h"
#include "regression_scenes.h"

namespace fs = std::filesystem;
using namespace pbr;

namespace {

struct Args {
    std::string mode;
    fs::path scenes, golden, work, report;
    std::vector<std::string> names, sets;
};

// The usage at the top of this file, through CLI11 (as pbrview's own commands).
Args parseArgs(int argc, char** argv) {
    Args a;
    CLI::App app("pbr_regression: the image-regression driver (tests/regression/README.md)");
    app.add_option("mode", a.mode, "check | rebaseline | measure | sensitivity | lint")->required();
    app.add_option("names", a.names, "scene names (all scenes when none is given)");
    app.add_option("--scenes", a.scenes, "the scene list (scenes.json)")->required();
    app.add_option("--golden", a.golden, "folder of the golden PNGs")->required();
    app.add_option("--work", a.work, "folder for the actual images");
    app.add_option("--report", a.report, "folder of the HTML report");
    // One value per --set, so that a scene name after it stays a name.
    app.add_option("--set", a.sets, "material perturbation key=value (repeatable)")
        ->allow_extra_args(false);
    pbr::test::parseToolArgs(app, argc, argv, "check, rebaseline, measure, sensitivity, lint");
    return a;
}

const regression::RegressionScene& findScene(const std::vector<regression::RegressionScene>& all,
                                             const std::string& name) {
    for (const auto& s : all)
        if (s.name == name) return s;
    throw Error("no scene '" + name + "' in the scene list");
}

Image render(const regression::RegressionScene& scene, const std::vector<std::string>& sets) {
    Scene s = scene.scene;
    for (const std::string& assignment : sets) applyMaterialOverride(s.material, assignment);
    validateMaterial(s.material, "--set");
    raster::RenderSettings settings;
    settings.refinePasses = scene.refine ? raster::kRefinePasses : 0;
    return raster::renderRaster(s, gl::Backend::OSMesa, settings);
}

// Both images as the PNG bytes hold them (sRGB-decoded), compared by LDR-FLIP over every pixel.
diff::DiffReport compare(const fs::path& actualPng, const fs::path& goldenPng, double tolerance) {
    Image actual = loadImage(actualPng);
    Image golden = loadImage(goldenPng);
    diff::DiffSettings settings;
    settings.metric = diff::Metric::Flip;
    settings.mask = diff::MaskMode::None;
    settings.fail = tolerance;
    return diff::compareImages(actual, golden, settings);
}

int check(const Args& a) {
    if (a.names.size() != 1) throw Error("check takes exactly one scene name");
    if (a.work.empty() || a.report.empty()) throw Error("check needs --work and --report");
    const auto all = regression::loadRegressionScenes(a.scenes);
    const regression::RegressionScene& scene = findScene(all, a.names[0]);
    const fs::path golden = a.golden / (scene.name + ".png");
    if (!fs::exists(golden))
        throw Error("'" + golden.string() + "': no golden for scene '" + scene.name +
                    "' (create it on purpose with the regression_rebaseline target)");
    fs::create_directories(a.work);
    const fs::path actual = a.work / (scene.name + ".png");
    regression::writeRegressionPng(render(scene, a.sets), scene.scene, actual);
    regression::CheckResult result{scene.name, scene.flipTolerance,
                                   compare(actual, golden, scene.flipTolerance)};
    const diff::DiffReport& r = result.report;
    std::printf("%s: LDR-FLIP mean %.6f (tolerance %.6f), max %.4f, relMAE %.5f, PSNR %.2f dB\n",
                scene.name.c_str(), r.flipMean, scene.flipTolerance, r.flipMax, r.relMae, r.psnr);
    if (r.status == diff::kExitPass) {
        if (a.sets.empty()) regression::clearFailure(a.report, scene.name);
        return 0;
    }
    fs::path index = regression::writeFailure(a.report, result, actual, golden);
    std::printf("FAILED: %s differs from its golden %s\nreport: %s\n", scene.name.c_str(),
                golden.c_str(), index.c_str());
    return 1;
}

// Renders NAME as it is and with the --set perturbation, both fresh (independent of the golden),
// and exits 0 when the scene's tolerance catches the perturbation, 1 when it would let it pass.
int sensitivity(const Args& a) {
    if (a.names.size() != 1 || a.sets.empty())
        throw Error("sensitivity takes one scene name and at least one --set");
    if (a.work.empty()) throw Error("sensitivity needs --work");
    const auto all = regression::loadRegressionScenes(a.scenes);
    const regression::RegressionScene& scene = findScene(all, a.names[0]);
    fs::create_directories(a.work);
    const fs::path plain = a.work / (scene.name + "_plain.png");
    const fs::path perturbed = a.work / (scene.name + "_perturbed.png");
    regression::writeRegressionPng(render(scene, {}), scene.scene, plain);
    regression::writeRegressionPng(render(scene, a.sets), scene.scene, perturbed);
    diff::DiffReport r = compare(perturbed, plain, scene.flipTolerance);
    bool caught = r.status != diff::kExitPass;
    std::printf("%s perturbed by --set: LDR-FLIP mean %.6f against tolerance %.6f: %s\n",
                scene.name.c_str(), r.flipMean, scene.flipTolerance,
                caught ? "caught" : "MISSED (the tolerance is too loose)");
    return caught ? 0 : 1;
}

// The list covers what the issue asks: every preset at least once, at least two models and three
// environments, and a golden for every scene (exit 1 naming what is missing).
int lint(const Args& a) {
    const auto all = regression::loadRegressionScenes(a.scenes);
    std::set<std::string> models, environments;
    int problems = 0;
    for (const auto& s : all) {
        models.insert(s.scene.model);
        environments.insert(s.scene.environment);
        if (!fs::exists(a.golden / (s.name + ".png"))) {
            std::printf("scene '%s' has no golden\n", s.name.c_str());
            ++problems;
        }
    }
    for (const std::string& preset : materialPresetNames()) {
        bool used = false;
        for (const auto& s : all) used = used || s.preset == preset;
        if (!used) {
            std::printf("preset '%s' is in no scene\n", preset.c_str());
            ++problems;
        }
    }
    if (models.size() < 2 || environments.size() < 3) {
        std::printf("%zu models and %zu environments: want at least 2 and 3\n", models.size(),
                    environments.size());
        ++problems;
    }
    std::printf("%zu scenes, %zu models, %zu environments, %d problem(s)\n", all.size(),
                models.size(), environments.size(), problems);
    return problems == 0 ? 0 : 1;
}

int rebaseline(const Args& a) {
    const auto all = regression::loadRegressionScenes(a.scenes);
    fs::create_directories(a.golden);
    for (const auto& scene : all) {
        if (!a.names.empty() &&
            std::find(a.names.begin(), a.names.end(), scene.name) == a.names.end())
            continue;
        fs::path golden = a.golden / (scene.name + ".png");
        regression::writeRegressionPng(render(scene, {}), scene.scene, golden);
        std::printf("wrote %s\n", golden.c_str());
    }
    return 0;
}

int measure(const Args& a) {
    if (a.sets.empty()) throw Error("measure needs at least one --set perturbation");
    if (a.work.empty()) throw Error("measure needs --work");
    fs::create_directories(a.work);
    for (const auto& scene : regression::loadRegressionScenes(a.scenes)) {
        const fs::path actual = a.work / (scene.name + "_perturbed.png");
        regression::writeRegressionPng(render(scene, a.sets), scene.scene, actual);
        diff::DiffReport r = compare(actual, a.golden / (scene.name + ".png"), scene.flipTolerance);
        std::printf("%-40s perturbed FLIP mean %.6f  tolerance %.6f  %s\n", scene.name.c_str(),
                    r.flipMean, scene.flipTolerance,
                    r.status == diff::kExitPass ? "MISSED" : "caught");
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        Args a = parseArgs(argc, argv);
        if (a.mode == "check") return check(a);
        if (a.mode == "rebaseline") return rebaseline(a);
        if (a.mode == "measure") return measure(a);
        if (a.mode == "sensitivity") return sensitivity(a);
        if (a.mode == "lint") return lint(a);
        throw Error("unknown mode '" + a.mode +
                    "' (check, rebaseline, measure, sensitivity, lint)");
    } catch (const Error& e) {
        std::fprintf(stderr, "pbr_regression: error: %s\n", e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "pbr_regression: internal error: %s\n", e.what());
        return 2;
    }
}
