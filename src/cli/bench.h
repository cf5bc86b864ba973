// bench.h — how a benchmark plugs into `pbrview bench`: one file bench_<name>.cpp per benchmark,
// registering itself with PBR_REGISTER_BENCH; cmd_bench.cpp adds them as `pbrview bench NAME`.
// Benchmarks print machine, date and numbers (ratios against a baseline measured in the same run).
#pragma once

#include <string>
#include <vector>

#include "cli/command.h"
#include "image/image.h"

namespace pbr::cli {

std::vector<CommandRegistration>& benchRegistry();

struct BenchRegistrar {
    BenchRegistrar(std::string name, int order, CommandSetup setup) {
        benchRegistry().push_back({std::move(name), order, std::move(setup)});
    }
};

// "machine: <cpu model>, <cores> cores; date: <UTC ISO date>" for benchmark headers.
std::string benchMachineLine();

// `pbrview diff`'s relMAE of `test` against `reference` (diff/diff_metrics.h: over the pixels
// the reference's alpha covers), the convergence figure of the tracer benchmarks.
double benchRelMae(const Image& test, const Image& reference);

}  // namespace pbr::cli

#define PBR_REGISTER_BENCH(name, order, setup) \
    static ::pbr::cli::BenchRegistrar pbr_bench_registrar_##name(#name, order, setup)
