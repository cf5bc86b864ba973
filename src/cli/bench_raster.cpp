// `pbrview bench raster`: the rasterizer's three speed figures (issue 3): cold start of
// `pbrview render` at 512x512 (process start to PNG on disk), the IBL precompute of a 1k x 512
// environment, and the steady-state frame time of Renderer::draw() at 1280x720.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "cli/bench.h"
#include "core/error.h"
#include "core/lap_clock.h"
#include "core/material_io.h"
#include "core/paths.h"
#include "core/scene.h"
#include "ibl/environment_maps.h"
#include "ibl/ibl_cache.h"
#include "ibl/luts.h"
#include "ibl/ms_texture.h"
#include "image/environment.h"
#include "raster/renderer.h"

namespace pbr::cli {

namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct BenchOptions {
    std::string backend = "osmesa";
    int runs = 5;
    int frames = 20;
    bool stagesOnly = false;  // --stages: only the IBL stage table (no cold start, no frames)
    bool framesOnly = false;  // --frames-only: only the frame rows (one bake, no cold start)
    // --baseline-shaders DIR: a fourth frame row, the default sphere shaded by DIR/shaders.
    std::string baselineShaders;
    bool sphereOnly = false;  // --sphere-only: no mesh rows (the sphere and the baseline's)
    // --material: the preset (or .json) every frame row draws, instead of the default scene's;
    // a material's own shading variant (e.g. the anisotropic lobe) timed against the others.
    std::string material;
};

// The 1-minute load average: the figures below are wall times on a shared machine.
std::string loadLine() {
    std::ifstream in("/proc/loadavg");
    std::string a, b, c;
    in >> a >> b >> c;
    return "load average (1, 5, 15 min): " + a + " " + b + " " + c;
}

std::string renderCommand(const BenchOptions& o, const std::filesystem::path& out,
                          const std::string& extra, const std::string& environment = "") {
    std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe");
    return environment + "'" + self.string() + "' render --size 512x512 --backend " + o.backend +
           " --out '" + out.string() + "'" + extra;
}

// The environment of a machine's very first run: neither pbrview's IBL cache nor Mesa's own
// shader cache (~/.cache/mesa_shader_cache) is read or written.
const char* const kNoCaches = "PBRVIEW_NO_CACHE=1 MESA_SHADER_CACHE_DISABLE=true ";

// The median of o.runs cold starts. With caches warm (environment ""), one untimed run first
// fills both caches, so that every timed run finds them warm.
double coldStartMs(const BenchOptions& o, std::vector<double>& all,
                   const std::string& environment = "") {
    std::filesystem::path out = std::filesystem::temp_directory_path() /
                                ("pbrview_bench_" + std::to_string(getpid()) + ".png");
    std::string command = renderCommand(o, out, " > /dev/null 2>&1", environment);
    if (environment.empty() && std::system(command.c_str()) != 0)
        throw Error("bench raster: `" + command + "` failed", 1);
    for (int i = 0; i < o.runs; ++i) {
        std::filesystem::remove(out);
        Clock::time_point start = Clock::now();
        int rc = std::system(command.c_str());
        double ms = msSince(start);
        if (rc != 0 || !std::filesystem::exists(out))
            throw Error("bench raster: `" + command + "` failed", 1);
        all.push_back(ms);
    }
    std::filesystem::remove(out);
    return median(all);
}

// One more cold start (caches warm) with --stage-times: its steps (load, context, renderer, ibl,
// frame, save; wall/CPU ms) and the rest of the process (start-up before main, library loading,
// exit).
std::string coldStartStages(const BenchOptions& o) {
    std::filesystem::path dir = std::filesystem::temp_directory_path();
    std::string tag = std::to_string(getpid());
    std::filesystem::path out = dir / ("pbrview_bench_" + tag + ".png");
    std::filesystem::path log = dir / ("pbrview_bench_" + tag + ".txt");
    std::string command =
        renderCommand(o, out, " --stage-times > /dev/null 2> '" + log.string() + "'");
    Clock::time_point start = Clock::now();
    int rc = std::system(command.c_str());
    double total = msSince(start);
    std::ifstream in(log);
    std::string line;
    std::getline(in, line);
    std::filesystem::remove(out);
    std::filesystem::remove(log);
    if (rc != 0) throw Error("bench raster: `" + command + "` failed", 1);
    double inside = 0.0;
    for (size_t at = line.find('='); at != std::string::npos; at = line.find('=', at + 1))
        inside += std::atof(line.c_str() + at + 1);
    char tail[96];
    std::snprintf(tail, sizeof tail, " (total %.0f, outside main's steps %.0f)", total,
                  total - inside);
    return line + tail;
}

struct BakeStages {
    std::vector<double> upload, cube, irradiance, total, cpuTotal;
    std::vector<std::vector<double>> levels;
    // Wall and CPU medians side by side.
    std::vector<double> uploadCpu, cubeCpu, irradianceCpu;
    std::vector<std::vector<double>> levelsCpu;
    void add(const ibl::BakeTimings& t, double totalMs) {
        upload.push_back(t.upload.wallMs);
        cube.push_back(t.cube.wallMs);
        irradiance.push_back(t.irradiance.wallMs);
        uploadCpu.push_back(t.upload.cpuMs);
        cubeCpu.push_back(t.cube.cpuMs);
        irradianceCpu.push_back(t.irradiance.cpuMs);
        total.push_back(totalMs);
        double cpu = t.upload.cpuMs + t.cube.cpuMs + t.irradiance.cpuMs;
        levels.resize(t.prefilter.size());
        levelsCpu.resize(t.prefilter.size());
        for (size_t i = 0; i < t.prefilter.size(); ++i) {
            levels[i].push_back(t.prefilter[i].wallMs);
            levelsCpu[i].push_back(t.prefilter[i].cpuMs);
            cpu += t.prefilter[i].cpuMs;
        }
        cpuTotal.push_back(cpu);
    }
};

void printStages(const BakeStages& stages, const Image& env, double contextMs, double bakerMs,
                 double firstBakeMs, double gpuLutMs) {
    std::printf(
        "\n| IBL stage (%dx%d map, each finished by glFinish) | median wall ms | median CPU ms "
        "(all threads) |\n|---|---|---|\n",
        env.width, env.height);
    std::printf("| equirect upload + mips | %.1f | %.1f |\n", median(stages.upload),
                median(stages.uploadCpu));
    std::printf("| equirect -> cube %d^2 + mips | %.1f | %.1f |\n", ibl::IblSettings{}.cubeSize,
                median(stages.cube), median(stages.cubeCpu));
    for (size_t i = 0; i < stages.levels.size(); ++i)
        std::printf("| prefilter level %zu (roughness %.2f, %d^2) | %.1f | %.1f |\n", i,
                    static_cast<double>(ibl::prefilterLevelRoughness(
                        static_cast<int>(i), static_cast<int>(stages.levels.size()))),
                    ibl::IblSettings{}.prefilterSize >> i, median(stages.levels[i]),
                    median(stages.levelsCpu[i]));
    std::printf("| irradiance %d^2 | %.1f | %.1f |\n", ibl::IblSettings{}.irradianceSize,
                median(stages.irradiance), median(stages.irradianceCpu));
    std::printf("| whole bake (stages finished one by one) | %.1f | %.1f |\n", median(stages.total),
                median(stages.cpuTotal));
    std::printf("\n| start-up piece (once) | ms |\n|---|---|\n");
    std::printf("| headless context | %.0f |\n", contextMs);
    std::printf("| IBL programs: GLSL compile + link (IblBaker) | %.0f |\n", bakerMs);
    std::printf("| IBL programs: LLVM code at first draw (first bake - median bake) | %.0f |\n",
                firstBakeMs - median(stages.total));
    std::printf("| DFG/sheen/coat LUTs on the GPU (program + pass) | %.0f |\n", gpuLutMs);
}

void run(const BenchOptions& o) {
    gl::Backend backend = gl::parseBackend(o.backend);
    std::printf("pbrview bench raster\n%s\n%s (start)\n", benchMachineLine().c_str(),
                loadLine().c_str());

    std::vector<double> cold, first;
    const bool coldStarts = !o.stagesOnly && !o.framesOnly;
    double coldMedian = coldStarts ? coldStartMs(o, cold) : 0.0;
    std::string coldStages = coldStarts ? coldStartStages(o) : std::string();
    double firstMedian = coldStarts ? coldStartMs(o, first, kNoCaches) : 0.0;

    Scene scene = defaultScene();
    if (!o.material.empty()) scene.material = loadMaterial(o.material);
    // The issue times the precompute on a 1k x 512 map; the shipped maps are 512 x 256, so the
    // studio map is enlarged 2x by pixel replication (same content, the size that is timed).
    Image shipped = loadEnvironment(scene.environment);
    const int scale = std::max(1, 1024 / shipped.width);
    Image env(shipped.width * scale, shipped.height * scale);
    for (int y = 0; y < env.height; ++y)
        for (int x = 0; x < env.width; ++x) env.at(x, y) = shipped.at(x / scale, y / scale);
    Clock::time_point start = Clock::now();
    std::unique_ptr<gl::Context> context = gl::createHeadlessContext(backend);
    double contextMs = msSince(start);
    std::printf("context: %s: %s\n", gl::backendName(backend), context->description().c_str());

    // The precompute's pieces, each finished before the next starts. llvmpipe compiles a
    // program's LLVM code at its first draw, so the first bake holds that compilation.
    start = Clock::now();
    ibl::IblBaker baker;
    double bakerMs = msSince(start);
    start = Clock::now();
    gl::Texture ms = ibl::uploadMsTable();
    ibl::GpuLuts gpuLuts = ibl::computeLutsGpu({}, ms.id());
    glFinish();
    double gpuLutMs = msSince(start);
    ibl::BakeTimings timings;
    start = Clock::now();
    baker.bake(env, {}, &timings);
    double firstBakeMs = msSince(start);
    BakeStages stages;
    const int bakeRuns = o.framesOnly ? 1 : o.runs;
    for (int i = 0; i < bakeRuns; ++i) {
        start = Clock::now();
        ibl::EnvironmentMaps maps = baker.bake(env, {}, &timings);
        stages.add(timings, msSince(start));
    }
    if (o.stagesOnly) {
        printStages(stages, env, contextMs, bakerMs, firstBakeMs, gpuLutMs);
        std::printf("%s (end)\n", loadLine().c_str());
        return;
    }

    start = Clock::now();
    raster::Renderer renderer;
    renderer.setIblCache(ibl::iblCacheOff());  // it times the bake, not the cache
    glFinish();
    double constructMs = msSince(start);
    std::vector<double> bake;
    for (int i = 0; i < bakeRuns; ++i) {
        start = Clock::now();
        renderer.setEnvironment(env);
        glFinish();
        bake.push_back(msSince(start));
    }
    // The GUI's frame: a 1280x720 multisampled half-float target (4x, as render() uses).
    const int width = 1280, height = 720;
    gl::Renderbuffer color = gl::createRenderbuffer(), depth = gl::createRenderbuffer();
    glNamedRenderbufferStorageMultisample(color.id(), 4, GL_RGBA16F, width, height);
    glNamedRenderbufferStorageMultisample(depth.id(), 4, GL_DEPTH_COMPONENT24, width, height);
    gl::Framebuffer fbo = gl::createFramebuffer();
    glNamedFramebufferRenderbuffer(fbo.id(), GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color.id());
    glNamedFramebufferRenderbuffer(fbo.id(), GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth.id());
    glBindFramebuffer(GL_FRAMEBUFFER, fbo.id());
    gl::checkFramebuffer("the benchmark target");
    // draw() resolves into it and composites the background there, as in the GUI.
    gl::Texture resolved = gl::createTexture(GL_TEXTURE_2D);
    glTextureStorage2D(resolved.id(), 1, GL_RGBA16F, width, height);
    gl::Framebuffer resolveFbo = gl::createFramebuffer();
    glNamedFramebufferTexture(resolveFbo.id(), GL_COLOR_ATTACHMENT0, resolved.id(), 0);
    glBindFramebuffer(GL_FRAMEBUFFER, resolveFbo.id());
    gl::checkFramebuffer("the benchmark's resolve target");
    const raster::FrameTargets targets{fbo.id(), resolveFbo.id()};
    scene.view.width = width;
    scene.view.height = height;
    // Three models, one renderer each, their frames interleaved so that a change of the
    // machine's load falls on all three alike: the default scene's sphere (ray-cast), its glTF
    // UV sphere loaded by path (the mesh path, as the sphere was drawn before the impostor) and
    // the shader ball (the mesh path), at the same camera. Wall and process CPU (all threads:
    // llvmpipe's) milliseconds of each frame.
    // With --baseline-shaders, a fourth: the default sphere again, its programs compiled from
    // another checkout's shaders (a shader change timed against its parent in one process,
    // frames interleaved, so that a change of the machine's load falls on both alike). The C++
    // is this build's: the other shaders must take the same files and uniforms.
    const std::string models[] = {scene.model, (assetsDir() / "models" / "sphere.gltf").string(),
                                  "shaderball", scene.model};
    const int kModels = o.baselineShaders.empty() ? 3 : 4;
    std::unique_ptr<raster::Renderer> more[3];
    raster::Renderer* renderers[4] = {&renderer};
    std::vector<double> frames[4], framesCpu[4];
    auto skipped = [&o](int m) { return o.sphereOnly && (m == 1 || m == 2); };
    for (int m = 0; m < kModels; ++m) {
        if (skipped(m)) continue;
        if (m > 0) {
            more[m - 1] = std::make_unique<raster::Renderer>();
            renderers[m] = more[m - 1].get();
            renderers[m]->setIblCache(ibl::iblCacheOff());
            renderers[m]->setEnvironment(env);
        }
        renderers[m]->loadModel(models[m]);
        // shadersDir() follows $PBRVIEW_DATA_DIR (core/paths.h) on every program it builds:
        // the baseline's programs, built at its first draw, come from the other checkout.
        const char* dataDir = std::getenv("PBRVIEW_DATA_DIR");
        const std::string previous = dataDir ? dataDir : "";
        if (m == 3) setenv("PBRVIEW_DATA_DIR", o.baselineShaders.c_str(), 1);
        renderers[m]->draw(scene, targets, width, height);  // warm-up: programs, residency
        if (m == 3) {
            if (dataDir)
                setenv("PBRVIEW_DATA_DIR", previous.c_str(), 1);
            else
                unsetenv("PBRVIEW_DATA_DIR");
        }
    }
    glFinish();
    // One draw, finished, timed into its lists.
    auto timedDraw = [&](const raster::Renderer& r, raster::RefinePass refine,
                         std::vector<double>& wall, std::vector<double>& cpu) {
        LapClock clock;
        r.draw(scene, targets, width, height, refine);
        glFinish();
        LapTime t = clock.lap();
        wall.push_back(t.wallMs);
        cpu.push_back(t.cpuMs);
    };
    for (int i = 0; i < o.frames; ++i) {
        scene.camera.azimuthDeg = static_cast<float>(i) * 3.0f;  // as an orbiting user would
        for (int m = 0; m < kModels; ++m)
            if (!skipped(m)) timedDraw(*renderers[m], {}, frames[m], framesCpu[m]);
    }
    // The refinement's passes on the default sphere (Renderer::draw with a RefinePass): the
    // GUI's 4-sample passes and the headless 16-sample ones.
    const int refinePassCounts[2] = {raster::kGuiRefinePasses, raster::kRefinePasses};
    std::vector<double> refineFrames[2], refineCpu[2];
    scene.camera.azimuthDeg = 0.0f;
    for (int r = 0; r < 2; ++r) {
        renderer.draw(scene, targets, width, height, raster::RefinePass{0, refinePassCounts[r]});
        glFinish();
        for (int i = 0; i < o.frames; ++i)
            timedDraw(renderer, raster::RefinePass{i % refinePassCounts[r], refinePassCounts[r]},
                      refineFrames[r], refineCpu[r]);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);

    std::printf("\n| measurement | median | target | runs |\n|---|---|---|---|\n");
    if (coldStarts) {
        std::printf(
            "| cold start `pbrview render --size 512x512` (process to PNG), IBL + Mesa shader "
            "caches warm | %.0f ms | <= 500 ms | %d |\n",
            coldMedian, o.runs);
        std::printf(
            "| first run on a machine: the same with both caches off (PBRVIEW_NO_CACHE=1 "
            "MESA_SHADER_CACHE_DISABLE=true) | %.0f ms | - | %d |\n",
            firstMedian, o.runs);
    }
    if (!o.framesOnly) {
        std::printf(
            "| IBL precompute, %dx%d environment (cube, prefilter, irradiance) | %.0f ms | <= "
            "200 ms | %d |\n",
            env.width, env.height, median(bake), o.runs);
        std::printf(
            "| Renderer construction (LUT upload; shading programs are built on first draw) | "
            "%.0f ms | - | 1 |\n",
            constructMs);
    }
    const std::string rowNames[4] = {
        "sphere (ray-cast, its 4 samples' coverage written at 1 sample per pixel)",
        "the sphere's UV mesh (sphere.gltf by path; 4x MSAA + resolve)",
        "shaderball (mesh; 4x MSAA + resolve)",
        "sphere shaded by the baseline shaders in " + o.baselineShaders + "/shaders"};
    for (int m = 0; m < kModels; ++m)
        if (!skipped(m))
            std::printf(
                "| frame: draw() at %dx%d, 4 samples per pixel, background included, %s | %.1f ms "
                "(CPU "
                "%.1f ms) | %s "
                "| %d |\n",
                width, height, rowNames[m].c_str(), median(frames[m]), median(framesCpu[m]),
                m == 0 ? "<= 33 ms" : "-", o.frames);
    for (int r = 0; r < 2; ++r)
        std::printf(
            "| refinement pass of the sphere at %dx%d, %d samples per pixel of each sampled "
            "lobe (%d passes refine a frame%s) | %.1f ms (CPU %.1f ms) | - | %d |\n",
            width, height, raster::kRefineSamples / refinePassCounts[r], refinePassCounts[r],
            r == 0 ? ": the GUI's" : ": render --refine", median(refineFrames[r]),
            median(refineCpu[r]), o.frames);

    if (coldStarts) {
        std::printf("\ncold start (caches warm), one run with --stage-times:%s\n",
                    coldStages.c_str());
        printStages(stages, env, contextMs, bakerMs, firstBakeMs, gpuLutMs);
    }
    std::printf("%s (end)\n", loadLine().c_str());
}

void setup(CLI::App& bench) {
    auto options = std::make_shared<BenchOptions>();
    CLI::App* cmd = bench.add_subcommand(
        "raster",
        "Rasterizer timings: cold start of `pbrview render` 512x512 (caches warm, and a "
        "first run with both caches off), IBL precompute, "
        "frame time at 1280x720 (median of the runs)");
    cmd->add_option("--backend", options->backend, "osmesa (default) | egl");
    cmd->add_option("--runs", options->runs, "cold starts and precomputes to time (default 5)")
        ->check(CLI::Range(1, 100));
    cmd->add_option("--frames", options->frames, "frames to time (default 20)")
        ->check(CLI::Range(1, 10000));
    cmd->add_flag("--stages", options->stagesOnly,
                  "only the IBL precompute's per-stage table (no cold start, no frames)");
    cmd->add_flag("--frames-only", options->framesOnly,
                  "only the 1280x720 frame rows (one untimed bake, no cold start)");
    cmd->add_flag("--sphere-only", options->sphereOnly,
                  "only the default sphere's frame row (and the baseline's): no mesh rows");
    cmd->add_option("--material", options->material,
                    "material preset name or .json file every frame row draws (default: the "
                    "default scene's, red_plastic)");
    cmd->add_option("--baseline-shaders", options->baselineShaders,
                    "a data folder (a checkout: DIR/shaders) whose shaders draw the default sphere "
                    "in a fourth frame row, interleaved with the others: a shader change against "
                    "its parent in one process (the shaders must take this build's files and "
                    "uniforms, i.e. differ in shader code only)")
        ->check([](const std::string& dir) {
            for (const char* file : {"raster/sphere.frag", "raster/sphere.vert",
                                     "raster/background.vert", "raster/background.frag"})
                if (!std::filesystem::is_regular_file(std::filesystem::path(dir) / "shaders" /
                                                      file))
                    return dir + "/shaders/" + file +
                           " is missing: not a checkout whose shaders this build can draw with";
            return std::string();
        });
    cmd->callback([options] { run(*options); });
}

}  // namespace

PBR_REGISTER_BENCH(raster, 20, setup);

}  // namespace pbr::cli
