// ms_table.h — the Kulla-Conty E(mu, roughness) / E_avg(roughness) table of energy.glsl.
#pragma once

#include <vector>

#include "core/shading.h"

namespace pbr {

// Samples per texel of the single-scattering albedo estimate (Hammersley points, VNDF-sampled
// integrand G2/G1 in [0, 1]). The table is computed at build time (ms_table_generator), so the
// count costs nothing at run time; tests/bsdf/energy_test.cpp measures its convergence.
constexpr int kMsTableSamples = 16384;

// Row-major MS_TABLE_SIZE^2 texels: .x = 1 - E(mu_i, roughness_j), .y = 1 - E_avg(roughness_j)
// (losses, for their precision near the mirror: energy.glsl).
struct MsTable {
    std::vector<glm::vec2> texels;
};

// Builds the table from the shared integrand (deterministic: Hammersley points).
MsTable buildMsTable(int samplesPerTexel);

// The process-wide table, a copy of the build-time numbers (ms_table_data.inc) that the shared
// BSDF reads through shading::msTableTexel over shading::msTableData (core/shading.h).
const MsTable& msTable();

}  // namespace pbr
