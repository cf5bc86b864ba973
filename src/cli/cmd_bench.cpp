// `pbrview bench NAME`: the speed figures the README quotes, each from one benchmark file.
#include <algorithm>
#include <ctime>
#include <fstream>
#include <thread>

#include "cli/bench.h"
#include "diff/diff_metrics.h"

namespace pbr::cli {

std::vector<CommandRegistration>& benchRegistry() {
    static std::vector<CommandRegistration> registry;
    return registry;
}

std::string benchMachineLine() {
    std::string model = "unknown CPU";
    std::ifstream cpuinfo("/proc/cpuinfo");
    for (std::string line; std::getline(cpuinfo, line);) {
        if (line.rfind("model name", 0) == 0) {
            model = line.substr(line.find(':') + 2);
            break;
        }
    }
    char date[32];
    std::time_t now = std::time(nullptr);
    std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
    return "machine: " + model + ", " + std::to_string(std::thread::hardware_concurrency()) +
           " hardware threads; date: " + date;
}

double benchRelMae(const Image& test, const Image& reference) {
    diff::DiffSettings settings;
    settings.metric = diff::Metric::RelMae;
    return diff::compareImages(test, reference, settings).relMae;
}

namespace {

void setup(CLI::App& app) {
    CLI::App* bench = app.add_subcommand("bench", "Run a benchmark and print its numbers");
    bench->require_subcommand(1);
    auto& registry = benchRegistry();
    std::sort(registry.begin(), registry.end(),
              [](const auto& a, const auto& b) { return a.order < b.order; });
    for (const CommandRegistration& b : registry) b.setup(*bench);
}

}  // namespace

PBR_REGISTER_COMMAND(bench, 80, setup);

}  // namespace pbr::cli
