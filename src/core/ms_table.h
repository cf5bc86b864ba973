// ms_table.h — the Kulla-Conty E(mu, roughness) / E_avg(roughness) table of energy.glsl.
#pragma once

#include <vector>

#include "core/shading.h"

namespace pbr {

// Samples per texel of the single-scattering albedo estimate. VNDF sampling makes the integrand
// G2/G1 smooth and bounded by 1; at 512 Hammersley points the estimate changes by < 2e-4 against
// 8192 points (tests/bsdf/energy_test.cpp measures it).
constexpr int kMsTableSamples = 512;

// Row-major MS_TABLE_SIZE^2 texels: .x = E(mu_i, roughness_j), .y = E_avg(roughness_j).
struct MsTable {
    std::vector<glm::vec2> texels;
};

// Builds the table from the shared integrand (deterministic: Hammersley points).
MsTable buildMsTable(int samplesPerTexel);

// The process-wide table the shared BSDF reads, built on first use (thread-safe).
const MsTable& msTable();

}  // namespace pbr
