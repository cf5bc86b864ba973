// reference_main.cpp — regenerates and tabulates the raster-against-reference set.
//
//   pbr_reference regenerate --refs DIR [--spp N] [--threads T] [PRESET_ENV...]
//       path-traces the canonical scene of every preset x environment (or the named ones,
//       e.g. glass_studio) at N spp (default kReferenceSpp) and writes DIR/<preset>_<env>.exr.
//   pbr_reference table --refs DIR --budgets FILE [--markdown OUT]
//       renders the rasterizer side and prints the relMAE table (and writes it to OUT).
//   pbr_reference budgets --refs DIR --markdown OUT.json
//       writes the budgets file from a fresh table (see budgets() for the rule).
//   pbr_reference noise --spp N PRESET ENV
//       relMAE between two traces of N spp with different seeds (how much of a number is noise).
//   pbr_reference rings --refs DIR [--set KEY=VALUE...] [--trace SPP] PRESET ENV
//       where on the sphere the table's relMAE comes from: per ring of NoV, its share of the
//       relMAE, the part of it where the raster is too bright, and the ratio raster / reference
//       of the ring's summed radiance. --set overrides material parameters (a lobe switched off:
//       specular=0, sheen=0); --trace compares against a fresh trace of SPP samples of that
//       variant instead of the committed reference (which only holds the presets).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "../tool_cli.h"
#include "core/error.h"
#include "core/material_io.h"
#include "core/mesh.h"
#include "gl/context.h"
#include "image/environment.h"
#include "image/image_io.h"
#include "raster/renderer.h"
#include "reference_set.h"
#include "reference_table.h"
#include "trace/tracer.h"

namespace fs = std::filesystem;
using namespace pbr;
using namespace pbr::reference;

namespace {

struct Args {
    std::string mode;
    fs::path refs, budgets, markdown;
    int spp = kReferenceSpp, threads = 0;
    std::vector<std::string> names;
    std::vector<std::string> overrides;  // rings: material key=value
    int traceSpp = 0;                    // rings: > 0 traces the reference
    int refine = 0;                      // table, budgets: the rasterizer's refinement passes
    fs::path reference;                  // rings: the reference's file (read, or the trace's)
};

// The usage at the top of this file, through CLI11 (as pbrview's own commands): MODE, options,
// then PRESET_ENV names or PRESET ENV.
Args parseArgs(int argc, char** argv) {
    Args a;
    CLI::App app("pbr_reference: the raster-against-reference set (tests/reference/README.md)");
    app.add_option("mode", a.mode, "regenerate | table | noise | budgets | rings")->required();
    app.add_option("names", a.names, "PRESET_ENV... (regenerate) or PRESET ENV (noise, rings)");
    app.add_option("--refs", a.refs, "folder of the reference EXRs");
    app.add_option("--budgets", a.budgets, "budgets.json to check the table against");
    app.add_option("--markdown", a.markdown, "file the table (or the budgets) is written to");
    app.add_option("--spp", a.spp, "samples per pixel")->check(CLI::Range(0, 1 << 24));
    app.add_option("--threads", a.threads, "threads (0: all cores)")->check(CLI::Range(0, 1 << 24));
    app.add_option("--set", a.overrides, "rings: material override KEY=VALUE (repeatable)");
    app.add_option("--trace", a.traceSpp, "rings: trace the reference at this many spp")
        ->check(CLI::Range(1, 1 << 24));
    app.add_option("--refine", a.refine,
                   "table, budgets: the rasterizer's refined frame of this many passes (0: the "
                   "live split-sum frame; the refined table uses 64)")
        ->check(CLI::Range(0, 4096));
    app.add_option("--reference", a.reference,
                   "rings: compare against this EXR (with --trace: write the trace there)");
    pbr::test::parseToolArgs(app, argc, argv, "regenerate, table, noise, budgets, rings");
    return a;
}

Image trace(const Scene& scene, int spp, uint64_t seed, int threads) {
    trace::TraceOptions options;
    options.spp = spp;
    options.seed = seed;
    options.threads = threads;
    return trace::renderTrace(scene, options);
}

// Two independent halves per reference: their mean is the reference (kReferenceSpp in all), and
// relMAE(A, B) / 2 estimates the reference's own noise (each half has sqrt(2) times the mean's
// noise, and A - B has sqrt(2) times a half's), written to DIR/noise.json.
int regenerate(const Args& a) {
    if (a.refs.empty()) throw Error("regenerate needs --refs DIR");
    fs::create_directories(a.refs);
    const fs::path noisePath = a.refs / "noise.json";
    nlohmann::json noise = nlohmann::json::object();
    if (std::ifstream in(noisePath); in) noise = nlohmann::json::parse(in, nullptr, false);
    if (!noise.is_object()) noise = nlohmann::json::object();
    const int halfSpp = std::max(1, a.spp / 2);
    for (const std::string& preset : materialPresetNames()) {
        for (const std::string& env : referenceEnvironments()) {
            std::string name = preset + "_" + env;
            if (!a.names.empty() &&
                std::find(a.names.begin(), a.names.end(), name) == a.names.end())
                continue;
            Scene scene = canonicalScene(preset, env);
            Image first = trace(scene, halfSpp, kReferenceSeed, a.threads);
            Image second = trace(scene, halfSpp, kReferenceSeed + 1000, a.threads);
            Image mean = first;
            for (size_t i = 0; i < mean.pixels.size(); ++i)
                mean.pixels[i] = 0.5f * (first.pixels[i] + second.pixels[i]);
            fs::path path = referencePath(a.refs, preset, env);
            saveExr(mean, path, ExrPrecision::Half);
            double floor = 0.5 * coveredRelMae(first, second);
            noise[name] = {{"spp", 2 * halfSpp}, {"noiseRelMae", floor}};
            std::ofstream(noisePath) << noise.dump(2) << "\n";
            std::printf("wrote %s (%d spp, noise relMAE %.4f)\n", path.c_str(), 2 * halfSpp, floor);
            std::fflush(stdout);
        }
    }
    return 0;
}

int table(const Args& a) {
    if (a.refs.empty() || a.budgets.empty()) throw Error("table needs --refs and --budgets");
    std::string text =
        formatTable(measureTable(a.refs, 4, a.refine), loadBudgets(a.budgets), loadNoise(a.refs));
    std::printf("%s", text.c_str());
    if (!a.markdown.empty()) std::ofstream(a.markdown) << text;
    return 0;
}

// Writes budgets.json from a fresh table: the target where the rasterizer meets it, else
// the measured relMAE rounded up to 3 decimals plus 5 % (llvmpipe builds differ in the last bits)
// with a note that it misses the target. Transmission (glass) always gets its measured budget.
int budgets(const Args& a) {
    if (a.refs.empty() || a.markdown.empty())
        throw Error("budgets needs --refs and --markdown OUT");
    const auto& envs = referenceEnvironments();
    nlohmann::json out;
    const std::string frame =
        a.refine > 0 ? "refined frame (" + std::to_string(a.refine) + " passes)" : "live frame";
    out["comment"] = {
        "relMAE budgets of the rasterizer's " + frame +
            " against the path tracer (tests/reference/README.md).",
        "Targets (issue 5): <= 0.03 for opaque presets, <= 0.01 under the furnace, a measured",
        "budget for transmission. A budget above its target says so in its note: it is the",
        "number measured, not a goal. Written by `pbr_reference budgets`; edit by hand only",
        "to tighten."};
    for (const TableRow& row : measureTable(a.refs, 4, a.refine)) {
        for (size_t e = 0; e < envs.size(); ++e) {
            double measured = row.relMae[e];
            double target = targetRelMae(envs[e]);
            bool transmission = row.preset == "glass";
            nlohmann::json entry;
            char note[256];
            if (measured <= target && !transmission) {
                entry["relMae"] = target;
                std::snprintf(note, sizeof note, "meets the target (measured %.4f)", measured);
            } else {
                entry["relMae"] = std::ceil(measured * 1.05 * 1000.0) / 1000.0;
                std::snprintf(
                    note, sizeof note, "%s: measured %.4f%s",
                    transmission ? "transmission, measured budget" : "MISSES the target", measured,
                    measured > target
                        ? (std::string(" > target ") + std::to_string(target).substr(0, 4)).c_str()
                        : "");
            }
            entry["note"] = note;
            out["budgets"][row.preset][envs[e]] = entry;
        }
    }
    std::ofstream(a.markdown) << out.dump(2) << "\n";
    std::printf("wrote %s\n", a.markdown.c_str());
    return 0;
}

int noise(const Args& a) {
    if (a.names.size() != 2) throw Error("noise takes PRESET ENV");
    Scene scene = canonicalScene(a.names[0], a.names[1]);
    Image first = trace(scene, a.spp, 101, a.threads), second = trace(scene, a.spp, 202, a.threads);
    std::printf("%s %s %d spp: relMAE between two seeds %.5f\n", a.names[0].c_str(),
                a.names[1].c_str(), a.spp, coveredRelMae(first, second));
    return 0;
}

// NoV at a pixel centre of the canonical scene (camera on +z at distance 4.2, fov 30, unit
// sphere at the origin), or -1 where the centre ray misses the sphere.
double canonicalNoV(const Scene& scene, int x, int y) {
    double tanHalf =
        std::tan(0.5 * static_cast<double>(scene.camera.fovYDeg) * 3.14159265358979 / 180.0);
    double u = (2.0 * (x + 0.5) / scene.view.width - 1.0) * tanHalf;
    double v = (1.0 - 2.0 * (y + 0.5) / scene.view.height) * tanHalf;
    double len = std::sqrt(u * u + v * v + 1.0);
    double dx = u / len, dy = v / len, dz = -1.0 / len;
    double oz = static_cast<double>(scene.camera.distance);
    // |o + t d|^2 = 1: t^2 + 2 t (o.d) + |o|^2 - 1 = 0.
    double b = oz * dz, c = oz * oz - 1.0, disc = b * b - c;
    if (disc < 0.0) return -1.0;
    double t = -b - std::sqrt(disc);
    double nx = t * dx, ny = t * dy, nz = oz + t * dz;
    return -(nx * dx + ny * dy + nz * dz);
}

int rings(const Args& a) {
    if ((a.refs.empty() && a.traceSpp == 0 && a.reference.empty()) || a.names.size() != 2)
        throw Error("rings takes --refs DIR, --reference FILE or --trace SPP, and PRESET ENV");
    Scene scene = canonicalScene(a.names[0], a.names[1]);
    for (const std::string& assignment : a.overrides)
        applyMaterialOverride(scene.material, assignment);
    std::unique_ptr<gl::Context> context = gl::createHeadlessContext(gl::Backend::OSMesa);
    raster::Renderer renderer;
    renderer.setEnvironment(loadEnvironment(a.names[1]));
    renderer.setSphere();
    raster::RenderSettings settings;
    settings.supersample = 4;  // as measureTable
    Image raster = renderer.render(scene, settings);
    Image reference;
    if (a.traceSpp > 0) {
        reference = trace(scene, a.traceSpp, kReferenceSeed, a.threads);
        if (!a.reference.empty()) saveExr(reference, a.reference, ExrPrecision::Half);
    } else {
        reference = loadImage(a.reference.empty() ? referencePath(a.refs, a.names[0], a.names[1])
                                                  : a.reference);
    }
    // The loop indexes both images by the reference's size.
    if (raster.width != reference.width || raster.height != reference.height)
        throw Error("rings: the raster image is " + std::to_string(raster.width) + "x" +
                    std::to_string(raster.height) + " but the reference " +
                    referencePath(a.refs, a.names[0], a.names[1]).string() + " is " +
                    std::to_string(reference.width) + "x" + std::to_string(reference.height));
    constexpr int kRings = 10;  // ring k: NoV in [k / 10, (k + 1) / 10); the edge pixels first
    double absDiff[kRings + 1] = {}, brightDiff[kRings + 1] = {}, sumRaster[kRings + 1] = {},
                            sumRef[kRings + 1] = {};
    int count[kRings + 1] = {};
    double total = 0.0;
    for (int y = 0; y < reference.height; ++y)
        for (int x = 0; x < reference.width; ++x) {
            glm::vec4 t = reference.at(x, y), r = raster.at(x, y);
            if (t.a < 0.5f) continue;
            double NoV = canonicalNoV(scene, x, y);
            int k = NoV < 0.0 ? 0 : 1 + std::min(kRings - 1, static_cast<int>(NoV * kRings));
            for (int c = 0; c < 3; ++c) {
                absDiff[k] += static_cast<double>(std::abs(r[c] - t[c]));
                brightDiff[k] += static_cast<double>(std::max(r[c] - t[c], 0.0f));
                sumRaster[k] += static_cast<double>(r[c]);
                sumRef[k] += static_cast<double>(t[c]);
                total += static_cast<double>(std::abs(t[c]));
            }
            ++count[k];
        }
    std::printf(
        "%s %s: relMAE %.4f\n  NoV ring     pixels  share of relMAE  (too bright)  "
        "raster/ref\n",
        a.names[0].c_str(), a.names[1].c_str(), coveredRelMae(raster, reference));
    for (int k = 0; k <= kRings; ++k) {
        if (count[k] == 0) continue;
        char ring[32];
        if (k == 0)
            std::snprintf(ring, sizeof ring, "edge     ");
        else
            std::snprintf(ring, sizeof ring, "%.1f-%.1f  ", (k - 1) / double(kRings),
                          k / double(kRings));
        std::printf("  %s %7d  %15.4f  %12.4f  %10.4f\n", ring, count[k], absDiff[k] / total,
                    brightDiff[k] / total, sumRaster[k] / std::max(sumRef[k], 1e-30));
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        Args a = parseArgs(argc, argv);
        if (a.mode == "regenerate") return regenerate(a);
        if (a.mode == "table") return table(a);
        if (a.mode == "noise") return noise(a);
        if (a.mode == "budgets") return budgets(a);
        if (a.mode == "rings") return rings(a);
        throw Error("unknown mode '" + a.mode + "' (regenerate, table, noise, budgets, rings)");
    } catch (const Error& e) {
        std::fprintf(stderr, "pbr_reference: error: %s\n", e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "pbr_reference: internal error: %s\n", e.what());
        return 2;
    }
}
