// `pbrview bench trace`: the path tracer's speed figures (issue 4) on the canonical scene
// (sphere, red_plastic, studio, camera distance 4.2, fov 30, 128x128) and on the shaderball
// mesh: camera paths per second, and the render time to reach 1% relMAE (`pbrview diff`'s
// definition, diff/diff_metrics.h) against a long reference rendered with another seed.
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "cli/bench.h"
#include "core/error.h"
#include "core/scene.h"
#include "trace/tracer.h"

namespace pbr::cli {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

// CPU seconds of all the process's threads: on a machine shared with other jobs the wall clock
// measures the contention too, the CPU time only our work.
double processCpuSeconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

struct BenchOptions {
    int spp = 64;             // throughput run
    int repeat = 5;           // throughput runs, the best counts
    int referenceSpp = 8192;  // the "long reference"
    int maxSpp = 4096;        // convergence run gives up here
    int threads = 0;
    int size = 128;
    double target = 0.01;  // relMAE
    // sphere-mesh: the canonical scene with the sphere as triangles, as Cycles traces it.
    std::vector<std::string> models{"sphere", "sphere-mesh", "shaderball"};
};

struct CaseResult {
    std::string model;
    double pathsPerSecond = 0.0;
    double pathsPerCpuSecond = 0.0;
    double coverage = 0.0;
    int sppToTarget = 0;  // 0 = not reached by maxSpp; interpolated between checkpoints
    double secondsToTarget = 0.0;
    double relMaeAt64 = 0.0;
};

CaseResult runCase(const BenchOptions& o, const std::string& model) {
    CaseResult result;
    result.model = model;
    Scene scene = defaultScene();
    scene.model = model;
    scene.view.width = scene.view.height = o.size;
    const double pixels = double(o.size) * double(o.size);

    trace::TraceOptions options;
    options.threads = o.threads;
    options.seed = 1;
    trace::ProgressiveTracer tracer(options);
    Clock::time_point start = Clock::now();
    tracer.reset(scene);  // loads the environment (and builds the BVH); not part of the figures
    std::printf("\n%s: scene loaded in %.2f s\n", model.c_str(), secondsSince(start));
    tracer.addSamples(4);  // warm-up: page in the environment and the BVH

    // Throughput: every camera path counts, hit or miss (as a renderer's samples per pixel).
    // The best of --repeat runs: on a machine shared with other jobs the fastest run is the
    // one least disturbed by them (the median is printed too).
    std::vector<double> wall, cpu;
    for (int run = 0; run < o.repeat; ++run) {
        tracer.reset(scene);
        start = Clock::now();
        double cpuStart = processCpuSeconds();
        tracer.addSamples(o.spp);
        wall.push_back(secondsSince(start));
        cpu.push_back(processCpuSeconds() - cpuStart);
    }
    std::vector<double> sortedWall = wall;
    std::sort(sortedWall.begin(), sortedWall.end());
    double seconds = sortedWall.front();
    double cpuSeconds = *std::min_element(cpu.begin(), cpu.end());
    result.pathsPerSecond = pixels * o.spp / seconds;
    result.pathsPerCpuSecond = pixels * o.spp / cpuSeconds;
    std::printf("  throughput runs (wall s):");
    for (double w : wall) std::printf(" %.3f", w);
    std::printf("; median %.2f M paths/s\n",
                pixels * o.spp / sortedWall[sortedWall.size() / 2] * 1e-6);
    Image image = tracer.image();
    for (const glm::vec4& p : image.pixels) result.coverage += double(p.a);
    result.coverage /= pixels;
    std::printf(
        "  throughput (best): %d spp in %.3f s = %.2f M paths/s; %.3f CPU s = %.2f M paths per "
        "CPU second (%.0f%% of primary rays hit)\n",
        o.spp, seconds, result.pathsPerSecond * 1e-6, cpuSeconds, result.pathsPerCpuSecond * 1e-6,
        100.0 * result.coverage);

    trace::TraceOptions referenceOptions = options;
    referenceOptions.seed = 0x5EEDF00Du;
    trace::ProgressiveTracer referenceTracer(referenceOptions);
    referenceTracer.reset(scene);
    start = Clock::now();
    referenceTracer.addSamples(o.referenceSpp);
    Image reference = referenceTracer.image();
    std::printf("  reference: %d spp (seed %#x) in %.2f s\n", o.referenceSpp,
                unsigned(referenceOptions.seed), secondsSince(start));

    // Convergence: passes that double the sample count; the clock runs only while rendering.
    tracer.reset(scene);
    double renderSeconds = 0.0;
    double previousSpp = 0.0, previousSeconds = 0.0, previousError = 0.0;
    std::printf("  %8s %10s %10s\n", "spp", "seconds", "relMAE");
    for (int next = 1; tracer.samplesPerPixel() < o.maxSpp; next = tracer.samplesPerPixel()) {
        start = Clock::now();
        tracer.addSamples(next);
        renderSeconds += secondsSince(start);
        double error = benchRelMae(tracer.image(), reference);
        std::printf("  %8d %10.4f %10.5f\n", tracer.samplesPerPixel(), renderSeconds, error);
        if (tracer.samplesPerPixel() == 64) result.relMaeAt64 = error;
        if (error <= o.target && result.sppToTarget == 0) {
            // Between the last two checkpoints, where the error falls as ~1/sqrt(spp): the spp
            // where it crosses the target, and the time at that spp (linear in spp).
            double spp = double(tracer.samplesPerPixel());
            if (previousSpp > 0) {
                spp = std::clamp(
                    previousSpp * (previousError / o.target) * (previousError / o.target),
                    previousSpp, spp);
                result.secondsToTarget =
                    previousSeconds + (renderSeconds - previousSeconds) * (spp - previousSpp) /
                                          (double(tracer.samplesPerPixel()) - previousSpp);
            } else {
                result.secondsToTarget = renderSeconds;
            }
            result.sppToTarget = int(std::lround(spp));
        }
        if (result.sppToTarget != 0 && tracer.samplesPerPixel() >= 64) break;
        previousSpp = double(tracer.samplesPerPixel());
        previousSeconds = renderSeconds;
        previousError = error;
    }
    // The reference has noise of its own, ~ error(N) sqrt(N / N_ref) (same estimator); it
    // inflates every measured relMAE a little (roughly in quadrature).
    if (previousSpp > 0)
        std::printf("  reference's own relMAE, estimated: %.4f\n",
                    previousError * std::sqrt(previousSpp / double(o.referenceSpp)));
    return result;
}

void run(const BenchOptions& o) {
    if (o.spp < 1 || o.repeat < 1 || o.referenceSpp < 1 || o.maxSpp < 1 || o.size < 1)
        throw Error(
            "bench trace: --spp, --repeat, --reference-spp, --max-spp and --size must be >= 1");
    // Line-buffered, so that a long run shows its progress when piped to a file.
    std::setvbuf(stdout, nullptr, _IOLBF, 0);
    std::printf(
        "pbrview bench trace\n%s\nthreads: %d; tracer kernel: %s; %dx%d; red_plastic, studio "
        "environment, camera distance 4.2, fov 30\n",
        benchMachineLine().c_str(), trace::resolveThreadCount(o.threads), trace::tracerKernelIsa(),
        o.size, o.size);
    std::vector<CaseResult> results;
    for (const std::string& model : o.models) results.push_back(runCase(o, model));
    std::printf(
        "\n| model | M paths/s (wall, best of %d) | M paths per CPU s | spp to %.3g%% relMAE | "
        "time to %.3g%% relMAE | relMAE at 64 spp |\n|---|---|---|---|---|---|\n",
        o.repeat, 100.0 * o.target, 100.0 * o.target);
    for (const CaseResult& r : results) {
        std::printf("| %s | %.2f | %.2f | ", r.model.c_str(), r.pathsPerSecond * 1e-6,
                    r.pathsPerCpuSecond * 1e-6);
        if (r.sppToTarget > 0)
            std::printf("%d | %.3f s | %.4f |\n", r.sppToTarget, r.secondsToTarget, r.relMaeAt64);
        else
            std::printf("> %d | - | %.4f |\n", o.maxSpp, r.relMaeAt64);
    }
    std::printf(
        "(Blender 3.4 Cycles on the sphere scene: ~1.6 M paths/s on this machine class, issue 4; "
        "`pbrview bench cycles` measures it here. Cycles traces that sphere as a UV mesh, so "
        "sphere-mesh is the like-for-like row for a mesh)\n");
}

void setup(CLI::App& bench) {
    auto options = std::make_shared<BenchOptions>();
    CLI::App* cmd = bench.add_subcommand(
        "trace",
        "Path tracer throughput (camera paths per second, hits and misses) and the render time\n"
        "to reach 1% relMAE against a long reference, on the canonical sphere scene, the same\n"
        "scene with the sphere as triangles (sphere-mesh) and the shaderball mesh (128x128,\n"
        "red_plastic, studio).");
    cmd->add_option("--spp", options->spp, "samples per pixel of each throughput run (default 64)");
    cmd->add_option("--repeat", options->repeat,
                    "throughput runs; the fastest is reported, the median printed (default 5)");
    cmd->add_option("--reference-spp", options->referenceSpp,
                    "samples per pixel of the reference (default 8192)");
    cmd->add_option("--max-spp", options->maxSpp,
                    "give up the convergence run at this many samples (default 4096)");
    cmd->add_option("--threads", options->threads, "worker threads (default 0 = all)");
    cmd->add_option("--size", options->size, "image side in pixels (default 128)");
    cmd->add_option("--target", options->target, "relMAE to reach (default 0.01)");
    cmd->add_option("--model", options->models,
                    "models to run (default: sphere sphere-mesh shaderball); repeatable");
    cmd->callback([options] { run(*options); });
}

}  // namespace

PBR_REGISTER_BENCH(trace, 30, setup);

}  // namespace pbr::cli
