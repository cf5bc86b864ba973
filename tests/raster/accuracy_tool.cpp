// raster_accuracy — the rasterizer against the reference path tracer on the canonical scene
// (sphere, distance 4.2, fov 30, 128x128) for every preset: prints relMAE (pbrview diff's
// definition, covered pixels) per preset and environment, and with --out DIR writes both images.
// Not a ctest (the tracer needs tens of seconds per preset at a converged spp); accuracy_test.cpp
// checks a few presets at a lower spp.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "core/material_io.h"
#include "image/image_io.h"
#include "raster_test_util.h"
#include "trace/tracer.h"

int main(int argc, char** argv) {
    using namespace pbr;
    std::vector<std::string> envs = {"studio", "outdoor", "furnace"};
    std::vector<std::string> presets;
    int spp = 512, size = 128;
    std::string out;
    bool noise = false;  // also trace with a second seed: the reference's own noise floor
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        if (a == "--spp" && i + 1 < argc)
            spp = std::atoi(argv[++i]);
        else if (a == "--size" && i + 1 < argc)
            size = std::atoi(argv[++i]);
        else if (a == "--out" && i + 1 < argc)
            out = argv[++i];
        else if (a == "--env" && i + 1 < argc)
            envs = {argv[++i]};
        else if (a == "--noise")
            noise = true;
        else
            presets.push_back(a);
    }
    if (presets.empty()) presets = materialPresetNames();
    if (!out.empty()) std::filesystem::create_directories(out);
    std::printf("raster vs trace (%d spp), %dx%d, relMAE over covered pixels\n", spp, size, size);
    for (const std::string& env : envs) {
        test::RasterFixture f(env, "sphere");
        for (const std::string& preset : presets) {
            Scene scene = test::canonicalScene(preset, env, size);
            raster::RenderSettings rs;
            if (const char* v = std::getenv("RASTER_SS")) rs.supersample = std::atoi(v);
            Image raster = f.renderer->render(scene, rs);
            trace::TraceOptions options;
            options.spp = spp;
            options.seed = 1;
            auto start = std::chrono::steady_clock::now();
            Image traced = trace::renderTrace(scene, options);
            double s =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            double floor = 0.0;
            if (noise) {
                options.seed = 2;
                // relMAE between two independent tracer images, / sqrt(2): one image's own noise.
                floor =
                    test::relativeMae(trace::renderTrace(scene, options), traced) / std::sqrt(2.0);
            }
            std::printf("%-8s %-16s relMAE %.4f  tracer noise floor %.4f  (trace %.1f s)\n",
                        env.c_str(), preset.c_str(), test::relativeMae(raster, traced), floor, s);
            if (std::getenv("RASTER_WORST")) {
                std::vector<std::pair<float, int>> err;
                double total = 0.0;
                for (int k = 0; k < size * size; ++k) {
                    if (traced.pixels[static_cast<size_t>(k)].a < 0.5f) continue;
                    glm::vec4 d = raster.pixels[static_cast<size_t>(k)] -
                                  traced.pixels[static_cast<size_t>(k)];
                    float e = std::abs(d.r) + std::abs(d.g) + std::abs(d.b);
                    total += e;
                    err.push_back({e, k});
                }
                std::sort(err.rbegin(), err.rend());
                double top = 0.0;
                for (size_t i = 0; i < err.size() && i < 100; ++i) top += err[i].first;
                std::printf("   top 100 pixels hold %.0f%% of the error\n", 100.0 * top / total);
                for (size_t i = 0; i < 8 && i < err.size(); ++i) {
                    int k = err[i].second;
                    std::printf("   (%d,%d) raster %.3f trace %.3f\n", k % size, k / size,
                                raster.pixels[static_cast<size_t>(k)].g,
                                traced.pixels[static_cast<size_t>(k)].g);
                }
            }
            if (std::getenv("RASTER_PROFILE"))
                for (int x = 2; x < size; x += 6)
                    std::printf(
                        "   x=%3d raster %.4f %.4f %.4f a=%.2f  trace %.4f %.4f %.4f a=%.2f\n", x,
                        raster.at(x, size / 2).r, raster.at(x, size / 2).g,
                        raster.at(x, size / 2).b, raster.at(x, size / 2).a,
                        traced.at(x, size / 2).r, traced.at(x, size / 2).g,
                        traced.at(x, size / 2).b, traced.at(x, size / 2).a);
            std::fflush(stdout);
            if (!out.empty()) {
                saveExr(raster, out + "/" + env + "_" + preset + "_raster.exr");
                saveExr(traced, out + "/" + env + "_" + preset + "_trace.exr");
                savePng(raster, out + "/" + env + "_" + preset + "_raster.png", 0.0f, 2);
                savePng(traced, out + "/" + env + "_" + preset + "_trace.png", 0.0f, 2);
            }
        }
    }
    return 0;
}
