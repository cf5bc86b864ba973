// `pbrview bench raster`: the rasterizer's three speed figures (issue 3): cold start of
// `pbrview render` at 512x512 (process start to PNG on disk), the IBL precompute of a 1k x 512
// environment, and the steady-state frame time of Renderer::draw() at 1280x720.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include "cli/bench.h"
#include "core/error.h"
#include "core/scene.h"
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
};

double coldStartMs(const BenchOptions& o, std::vector<double>& all) {
    std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe");
    std::filesystem::path out = std::filesystem::temp_directory_path() /
                                ("pbrview_bench_" + std::to_string(getpid()) + ".png");
    std::string command = "'" + self.string() + "' render --size 512x512 --backend " + o.backend +
                          " --out '" + out.string() + "' > /dev/null 2>&1";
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

void run(const BenchOptions& o) {
    gl::Backend backend = gl::parseBackend(o.backend);
    std::printf("pbrview bench raster\n%s\n", benchMachineLine().c_str());

    std::vector<double> cold;
    double coldMedian = coldStartMs(o, cold);

    Scene scene = defaultScene();
    Mesh mesh = loadModel(scene.model);
    // The issue times the precompute on a 1k x 512 map; the shipped maps are 512 x 256, so the
    // studio map is enlarged 2x by pixel replication (same content, the size that is timed).
    Image shipped = loadEnvironment(scene.environment);
    const int scale = std::max(1, 1024 / shipped.width);
    Image env(shipped.width * scale, shipped.height * scale);
    for (int y = 0; y < env.height; ++y)
        for (int x = 0; x < env.width; ++x) env.at(x, y) = shipped.at(x / scale, y / scale);
    std::unique_ptr<gl::Context> context = gl::createHeadlessContext(backend);
    std::printf("context: %s: %s\n", gl::backendName(backend), context->description().c_str());
    Clock::time_point start = Clock::now();
    raster::Renderer renderer;
    glFinish();
    double constructMs = msSince(start);
    std::vector<double> bake;
    for (int i = 0; i < o.runs; ++i) {
        start = Clock::now();
        renderer.setEnvironment(env);
        glFinish();
        bake.push_back(msSince(start));
    }
    renderer.setModel(mesh);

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
    scene.view.width = width;
    scene.view.height = height;
    renderer.draw(scene, width, height);  // warm-up: shader variants, texture residency
    glFinish();
    std::vector<double> frames;
    for (int i = 0; i < o.frames; ++i) {
        scene.camera.azimuthDeg = static_cast<float>(i) * 3.0f;  // as an orbiting user would
        start = Clock::now();
        renderer.draw(scene, width, height);
        glFinish();
        frames.push_back(msSince(start));
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);

    std::printf("\n| measurement | median | target | runs |\n|---|---|---|---|\n");
    std::printf(
        "| cold start `pbrview render --size 512x512` (process to PNG) | %.0f ms | <= 500 ms "
        "| %d |\n",
        coldMedian, o.runs);
    std::printf(
        "| IBL precompute, %dx%d environment (cube, prefilter, irradiance) | %.0f ms | <= "
        "200 ms | %d |\n",
        env.width, env.height, median(bake), o.runs);
    std::printf("| Renderer construction (programs + DFG/sheen/coat LUTs) | %.0f ms | - | 1 |\n",
                constructMs);
    std::printf("| frame: draw() at %dx%d, 4x MSAA, sphere | %.1f ms | <= 33 ms | %d |\n", width,
                height, median(frames), o.frames);
}

void setup(CLI::App& bench) {
    auto options = std::make_shared<BenchOptions>();
    CLI::App* cmd = bench.add_subcommand(
        "raster",
        "Rasterizer timings: cold start of `pbrview render` 512x512, IBL precompute, "
        "frame time at 1280x720 (median of the runs)");
    cmd->add_option("--backend", options->backend, "osmesa (default) | egl");
    cmd->add_option("--runs", options->runs, "cold starts and precomputes to time (default 5)")
        ->check(CLI::Range(1, 100));
    cmd->add_option("--frames", options->frames, "frames to time (default 20)")
        ->check(CLI::Range(1, 10000));
    cmd->callback([options] { run(*options); });
}

}  // namespace

PBR_REGISTER_BENCH(raster, 20, setup);

}  // namespace pbr::cli
