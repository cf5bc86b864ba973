// reference_table.h — the raster-against-reference table: the rasterizer's relMAE against the
// committed path-traced reference for every preset x environment (reference_set.h).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "reference_set.h"

namespace pbr::reference {

struct TableRow {
    std::string preset;
    std::vector<double> relMae;  // one per referenceEnvironments(), in that order
};

// Renders every preset under every environment with one OSMesa context and one Renderer per
// environment (the IBL precompute runs once per map), reads the references from `refsDir`.
// `supersample` as raster::RenderSettings (edges get 4 x supersample^2 samples, closer to the
// tracer's box-filtered pixels). 4 rather than 2: the 16 coverage samples of 2 left each
// silhouette pixel's coverage up to 1/32 off, and under the furnace the background (1) is far
// brighter than a dark sphere (rubber furnace 0.0144 -> 0.0107; chrome studio/outdoor 0.027/0.041
// -> 0.020/0.024, glass outdoor 0.055 -> 0.030 where a mirror's pixel footprint matters; table
// CPU time 3.8 -> 6.0 s).
// `refinePasses` as raster::RenderSettings: 0 the live split-sum frame, raster::kRefinePasses the
// refined one (the table's second half).
std::vector<TableRow> measureTable(const std::filesystem::path& refsDir, int supersample = 4,
                                   int refinePasses = 0);

// The references' own noise (refs/noise.json: relMAE of each reference against the truth it
// estimates), by "<preset>_<env>"; empty when the file is missing.
std::map<std::string, double> loadNoise(const std::filesystem::path& refsDir);

// A Markdown table: preset | relMAE per environment, then "(budget B)" where there is one,
// "MISSES TARGET" where the budget is above the target, and the reference's own noise
// ("ref noise N"; part of every number, so a relMAE near N is as good as this reference can tell).
std::string formatTable(const std::vector<TableRow>& rows, const Budgets& budgets,
                        const std::map<std::string, double>& noise = {});

// The targets: 0.03 for opaque presets, 0.01 under the furnace.
double targetRelMae(const std::string& environment);

}  // namespace pbr::reference
