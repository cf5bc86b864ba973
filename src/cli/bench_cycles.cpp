// `pbrview bench cycles`: issue 4's comparison with Blender's Cycles, measured instead of quoted.
// The canonical scene (sphere, camera distance 4.2, fov 30, 128x128, red_plastic, studio) is
// rendered by Blender (bench_cycles_scene.py builds it: the same axes, camera, box film and
// environment) and by pbrview's tracer, each at the same sample counts with two seeds. A
// renderer's noise at N spp is relMAE(seed 1, seed 2) / sqrt(2) (`pbrview diff`'s relMAE,
// diff/diff_metrics.h): the difference of two independent estimates has sqrt(2) times the error
// of one, and no reference's own noise or bias enters. The two BSDF implementations differ a
// little (Blender's Principled BSDF against pbrview's Disney lobes), so the renderers' images are
// compared with each other only as a check that the scenes agree.
// Blender is not a dependency of the build or the tests: this benchmark needs it on PATH
// (Debian 12: `apt-get install blender`, 3.4.1) or --blender.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "cli/bench.h"
#include "core/error.h"
#include "core/lap_clock.h"
#include "core/material_io.h"
#include "core/paths.h"
#include "core/scene.h"
#include "image/environment.h"
#include "image/image_io.h"
#include "trace/tracer.h"

namespace pbr::cli {

namespace {

namespace fs = std::filesystem;

struct BenchOptions {
    std::string blender = "blender";
    std::vector<int> spp{16, 64, 256, 1024};
    int size = 128;
    int threads = 0;
    int segments = 256;  // Cycles' UV sphere (rings: half)
    std::string material = "red_plastic";
    std::string environment = "studio";
    std::string outDir;  // keep the EXRs here; empty: a temporary folder, removed at the end
};

// Runs argv[0] (looked up on PATH) without a shell, so that no argument needs quoting; returns
// its exit status and what it wrote to stdout (stderr passes through).
int runProcess(const std::vector<std::string>& args, std::string& output) {
    int pipeFds[2];
    if (pipe(pipeFds) != 0) throw Error("bench cycles: pipe() failed", 1);
    pid_t pid = fork();
    if (pid < 0) throw Error("bench cycles: fork() failed", 1);
    if (pid == 0) {
        dup2(pipeFds[1], STDOUT_FILENO);
        close(pipeFds[0]);
        close(pipeFds[1]);
        std::vector<char*> argv;
        for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        execvp(argv[0], argv.data());
        _exit(127);  // not found or not executable
    }
    close(pipeFds[1]);
    std::array<char, 4096> buffer;
    for (ssize_t n; (n = read(pipeFds[0], buffer.data(), buffer.size())) > 0;)
        output.append(buffer.data(), size_t(n));
    close(pipeFds[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

struct Render {
    int spp = 0;
    double seconds = 0.0;
    double cpuSeconds = 0.0;
    Image image;
};

// key=value fields of one "PBRVIEW_CYCLES ..." line.
std::map<std::string, std::string> fieldsOf(const std::string& line) {
    std::map<std::string, std::string> fields;
    std::istringstream in(line);
    for (std::string word; in >> word;) {
        size_t eq = word.find('=');
        if (eq != std::string::npos) fields[word.substr(0, eq)] = word.substr(eq + 1);
    }
    return fields;
}

std::string blenderVersion(const BenchOptions& o) {
    std::string output;
    int rc = runProcess({o.blender, "--version"}, output);
    if (rc != 0 || output.find("Blender") == std::string::npos)
        throw Error("bench cycles: cannot run Blender ('" + o.blender +
                        "'): install it (Debian 12: apt-get install blender, version 3.4.1) or "
                        "pass --blender PATH",
                    1);
    return output.substr(0, output.find('\n'));
}

// Cycles' renders: for each sample count, seed 1 then seed 2. A first 1-spp render is not
// counted: it loads the kernels and builds the environment's importance map (seconds, once per
// Blender process).
std::vector<std::array<Render, 2>> renderCycles(const BenchOptions& o, const fs::path& dir,
                                                const Material& material,
                                                const fs::path& environment) {
    fs::path script = dataDir() / "src" / "cli" / "bench_cycles_scene.py";
    if (!fs::exists(script))
        throw Error("bench cycles: " + script.string() +
                        " is missing (PBRVIEW_DATA_DIR must be a pbrview checkout)",
                    1);
    std::vector<std::string> args{o.blender,
                                  "-b",
                                  "--factory-startup",
                                  "-noaudio",
                                  "--python",
                                  script.string(),
                                  "--",
                                  "--env",
                                  environment.string(),
                                  "--material",
                                  materialToJson(material).dump(),
                                  "--out",
                                  dir.string(),
                                  "--size",
                                  std::to_string(o.size),
                                  "--threads",
                                  std::to_string(trace::resolveThreadCount(o.threads)),
                                  "--segments",
                                  std::to_string(o.segments),
                                  "--render",
                                  "1:3"};
    for (int spp : o.spp)
        for (int seed : {1, 2})
            args.insert(args.end(), {"--render", std::to_string(spp) + ":" + std::to_string(seed)});
    std::printf("Cycles: rendering %zu sample counts, two seeds each...\n", o.spp.size());
    std::string output;
    int rc = runProcess(args, output);
    std::vector<std::array<Render, 2>> renders(o.spp.size());
    size_t done = 0;
    std::istringstream lines(output);
    for (std::string line; std::getline(lines, line);) {
        if (line.rfind("PBRVIEW_CYCLES ", 0) != 0) continue;
        auto fields = fieldsOf(line);
        int seed = std::stoi(fields["seed"]);
        if (seed == 3) continue;  // the warm-up
        Render& r = renders[done / 2][seed - 1];
        r.spp = std::stoi(fields["spp"]);
        r.seconds = std::stod(fields["seconds"]);
        r.cpuSeconds = std::stod(fields["cpu"]);
        r.image = loadImage(fields["file"]);
        ++done;
    }
    if (rc != 0 || done != 2 * o.spp.size())
        throw Error("bench cycles: Blender exited with status " + std::to_string(rc) + " after " +
                        std::to_string(done) + " of " + std::to_string(2 * o.spp.size()) +
                        " renders",
                    1);
    return renders;
}

// One render of `spp` samples with `seed`; `tracer` keeps the environment and its sampling
// tables between renders (reset() reloads nothing for the same scene).
Render tracePbrview(trace::ProgressiveTracer& tracer, const Scene& scene, int spp, uint64_t seed) {
    trace::TraceOptions options = tracer.options();
    options.seed = seed;
    tracer.setOptions(options);
    tracer.reset(scene);
    Render r;
    r.spp = spp;
    LapClock clock;
    tracer.addSamples(spp);
    const LapTime time = clock.lap();
    r.seconds = 1e-3 * time.wallMs;
    r.cpuSeconds = 1e-3 * time.cpuMs;
    r.image = tracer.image();
    return r;
}

void run(const BenchOptions& o) {
    if (o.spp.empty() || o.size < 1 || o.segments < 3 ||
        std::any_of(o.spp.begin(), o.spp.end(), [](int s) { return s < 1; }))
        throw Error("bench cycles: --spp and --size must be >= 1, --segments >= 3");
    std::setvbuf(stdout, nullptr, _IOLBF, 0);
    Material material = loadMaterial(o.material);
    if (material.subsurface > 0.0f || material.model != shading::MATERIAL_MODEL_DISNEY)
        throw Error("bench cycles: material '" + o.material +
                    "' uses subsurface or the Lambert model, which Blender's Principled BSDF "
                    "does not have in pbrview's form; pick another preset");
    fs::path environment = fs::absolute(environmentPath(o.environment));
    const std::string version = blenderVersion(o);
    const int threads = trace::resolveThreadCount(o.threads);
    std::printf(
        "pbrview bench cycles\n%s\n%s; threads: %d; pbrview's tracer kernel: %s; %dx%d; %s, %s "
        "environment, camera distance 4.2, fov 30\n",
        benchMachineLine().c_str(), version.c_str(), threads, trace::tracerKernelIsa(), o.size,
        o.size, o.material.c_str(), o.environment.c_str());

    fs::path dir = o.outDir.empty() ? fs::temp_directory_path() /
                                          ("pbrview_bench_cycles_" + std::to_string(getpid()))
                                    : fs::path(o.outDir);
    fs::create_directories(dir);
    std::vector<std::array<Render, 2>> cycles = renderCycles(o, dir, material, environment);
    if (o.outDir.empty()) fs::remove_all(dir);

    Scene scene = defaultScene();
    scene.material = material;
    scene.environment = o.environment;
    scene.view.width = scene.view.height = o.size;
    scene.view.background.kind = BackgroundKind::Transparent;  // as Cycles' transparent film
    std::printf("pbrview: tracing the same sample counts and seeds...\n");
    trace::TraceOptions options;
    options.threads = threads;
    trace::ProgressiveTracer tracer(options);
    tracePbrview(tracer, scene, 1, 3);  // loads the scene and pages it in, as Cycles' warm-up
    // Every sample count with seeds 1 and 2.
    auto traceAll = [&](trace::ProgressiveTracer& t, const Scene& sc) {
        std::vector<std::array<Render, 2>> renders;
        for (int spp : o.spp)
            renders.push_back({tracePbrview(t, sc, spp, 1), tracePbrview(t, sc, spp, 2)});
        return renders;
    };
    const std::vector<std::array<Render, 2>> ours = traceAll(tracer, scene);
    // The same scene with the sphere as triangles through Embree (the shipped UV sphere, 128 x 64
    // segments), as Cycles traces its sphere: the like-for-like figure for issue 4's mesh target.
    Scene meshScene = scene;
    meshScene.model = "sphere-mesh";
    std::printf("pbrview: the same with the sphere as a mesh (%s)...\n", meshScene.model.c_str());
    trace::ProgressiveTracer meshTracer(options);
    tracePbrview(meshTracer, meshScene, 1, 3);
    const std::vector<std::array<Render, 2>> oursMesh = traceAll(meshTracer, meshScene);

    std::printf(
        "\nNoise: relMAE of one render against the converged image, estimated as relMAE(seed 1, "
        "seed 2) / sqrt(2) (covered pixels)\n"
        "| spp | Cycles | pbrview | pbrview / Cycles |\n|---|---|---|---|\n");
    for (size_t i = 0; i < o.spp.size(); ++i) {
        double c = benchRelMae(cycles[i][0].image, cycles[i][1].image) / std::sqrt(2.0);
        double p = benchRelMae(ours[i][0].image, ours[i][1].image) / std::sqrt(2.0);
        std::printf("| %d | %.4f | %.4f | %.2f |\n", o.spp[i], c, p, p / c);
    }
    const double pixels = double(o.size) * double(o.size);
    auto rate = [&](const Render& r, double seconds) { return pixels * r.spp / seconds * 1e-6; };
    std::printf(
        "\nThroughput: camera paths (hits and misses) per second of rendering, the faster seed "
        "(Cycles: bpy.ops.render.render after a warm-up render, its file write included)\n"
        "| spp | Cycles M paths/s (wall) | per CPU s | pbrview M paths/s (wall) | per CPU s | "
        "pbrview / Cycles (wall) | pbrview, sphere as a mesh | mesh / Cycles (wall) |\n"
        "|---|---|---|---|---|---|---|---|\n");
    for (size_t i = 0; i < o.spp.size(); ++i) {
        auto best = [](const std::array<Render, 2>& pair, double Render::*field) {
            return std::min(pair[0].*field, pair[1].*field);
        };
        const Render& c = cycles[i][0];
        const Render& p = ours[i][0];
        double cWall = rate(c, best(cycles[i], &Render::seconds));
        double pWall = rate(p, best(ours[i], &Render::seconds));
        double mWall = rate(oursMesh[i][0], best(oursMesh[i], &Render::seconds));
        std::printf("| %d | %.3f | %.3f | %.3f | %.3f | %.1fx | %.3f | %.1fx |\n", c.spp, cWall,
                    rate(c, best(cycles[i], &Render::cpuSeconds)), pWall,
                    rate(p, best(ours[i], &Render::cpuSeconds)), pWall / cWall, mWall,
                    mWall / cWall);
    }
    std::printf(
        "\nScene check: at %d spp, Cycles against pbrview (seed 1 each): relMAE %.4f (the BSDF "
        "implementations, Blender's Principled against pbrview's Disney lobes, Cycles' "
        "tessellated sphere, and both renders' noise; a mirrored or turned environment gives "
        "~1)\n",
        o.spp.back(), benchRelMae(cycles.back()[0].image, ours.back()[0].image));
}

std::vector<int> parseSppList(const std::string& text) {
    std::vector<int> list;
    std::istringstream in(text);
    for (std::string item; std::getline(in, item, ',');) {
        try {
            size_t used = 0;
            list.push_back(std::stoi(item, &used));
            if (used != item.size()) throw std::invalid_argument(item);
        } catch (const std::exception&) {
            throw Error("bench cycles: --spp takes a comma-separated list of integers, not '" +
                        text + "'");
        }
    }
    return list;
}

void setup(CLI::App& bench) {
    auto options = std::make_shared<BenchOptions>();
    auto sppText = std::make_shared<std::string>("16,64,256,1024");
    CLI::App* cmd = bench.add_subcommand(
        "cycles",
        "Blender Cycles against the path tracer on the canonical scene: noise at equal spp\n"
        "(relMAE between two seeds / sqrt 2) and paths per second, pbrview's also with the\n"
        "sphere as a mesh. Needs Blender (Debian 12: apt-get install blender) on PATH or\n"
        "--blender; not used by the tests.");
    cmd->add_option("--blender", options->blender, "Blender executable (default: blender)");
    cmd->add_option("--spp", *sppText, "comma-separated sample counts (default 16,64,256,1024)");
    cmd->add_option("--size", options->size, "image side in pixels (default 128)");
    cmd->add_option("--threads", options->threads, "threads of both renderers (default 0 = all)");
    cmd->add_option("--material", options->material,
                    "material preset or .json (default red_plastic; no subsurface)");
    cmd->add_option("--env", options->environment, "environment (default studio)");
    cmd->add_option("--segments", options->segments,
                    "segments of Cycles' UV sphere, rings half as many (default 256; pbrview's "
                    "mesh sphere has 128)");
    cmd->add_option("--out-dir", options->outDir, "keep Cycles' EXRs in this folder");
    cmd->callback([options, sppText] {
        options->spp = parseSppList(*sppText);
        run(*options);
    });
}

}  // namespace

PBR_REGISTER_BENCH(cycles, 40, setup);

}  // namespace pbr::cli
