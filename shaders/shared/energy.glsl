// energy.glsl — multiple-scattering energy compensation for GGX, Kulla & Conty 2017,
// "Revisiting Physically Based Shading at Imageworks" (SIGGRAPH course), slides 16-20.
//
// Single-scattering GGX with F = 1 reflects only E(mu) < 1 of the light at high roughness; the
// missing 1 - E(mu) is the light that scatters more than once between microfacets. Kulla-Conty
// add the reciprocal lobe
//     f_ms(mu_o, mu_i) = F_ms (1 - E(mu_o)) (1 - E(mu_i)) / (pi (1 - E_avg)),
//     F_ms = F_avg^2 E_avg / (1 - F_avg (1 - E_avg)),
// whose albedo is exactly F_ms (1 - E(mu_o)), so that with F = 1 the total is 1.
// E(mu, roughness) and E_avg(roughness) = 2 integral E(mu) mu dmu come from a table that the host
// builds from ggxSingleScatterAlbedo (src/core/ms_table.cpp, once, on the CPU) and reads back
// through the hook it declares before including this file:
//     vec2 msTableTexel(int ix, int iy);  // x = 1 - E(mu_ix, roughness_iy), y = 1 - E_avg
// The C++ side reads its array; the GPU side a texture holding the very same numbers.
// The table holds the losses 1 - E rather than E: near the mirror E -> 1 and the lobe is a ratio
// of two losses of ~1e-6, which interpolating E and subtracting from 1 afterwards left at the
// mercy of float rounding near 1 (6e-8 absolute, so up to 2% apart between two compilers'
// contractions: the GPU/CPU parity test's outliers at roughness 0.023).
#ifndef PBR_SHARED_ENERGY_GLSL
#define PBR_SHARED_ENERGY_GLSL

#include "fresnel.glsl"
#include "microfacet.glsl"
#include "warp.glsl"

// Table resolution over mu = cos(theta_o) (texel centres at mu = (i + 0.5) / N, the midpoint
// rule's nodes for E_avg) and perceptual roughness (r = j / (N - 1), so that roughness 0 and 1,
// where presets live, are table rows rather than extrapolations).
const int MS_TABLE_SIZE = 32;

// Single-scattering directional albedo of isotropic GGX with F = 1, by VNDF importance sampling
// over a Hammersley set: with m ~ D_wo, f cos / pdf = G2 / G1(wo) (Heitz 2018 sec. 2).
FN float ggxSingleScatterAlbedo(float NoV, float alpha, int sampleCount) {
    vec3 wo = vec3(safeSqrt(1.0f - NoV * NoV), 0.0f, NoV);
    float g1 = G1_SmithGGX(wo, alpha, alpha);
    float sum = 0.0f;
    for (int i = 0; i < sampleCount; ++i) {
        vec2 u = hammersley(uint(i), uint(sampleCount));
        vec3 m = sampleGgxVndf(wo, u, alpha, alpha);
        vec3 wi = reflect(-wo, m);
        if (wi.z > 0.0f) sum += G2_SmithGGXCorrelated(wo, wi, alpha, alpha) / g1;
    }
    return sum / float(sampleCount);
}

FN float msTableMu(int i) { return (float(i) + 0.5f) / float(MS_TABLE_SIZE); }
FN float msTableRoughness(int j) { return float(j) / float(MS_TABLE_SIZE - 1); }

// The roughness half of the table's bilinear lookup: the two rows about a perceptual roughness
// and the weight of the upper one. It depends on the material alone, so makeBsdfParams computes
// it once (BsdfParams.msRow) for the lookups of every path vertex.
struct MsTableRow {
    int y0;
    int y1;
    float ty;
};

FN MsTableRow msTableRow(float perceptualRoughness) {
    MsTableRow row;
    float fy = saturate(perceptualRoughness) * float(MS_TABLE_SIZE - 1);
    // fy is >= 0 here, where int() (truncation) is floor: libm's floorf is a call without SSE4.1.
    row.y0 = int(fy);
    row.y1 = min(row.y0 + 1, MS_TABLE_SIZE - 1);
    row.ty = fy - float(row.y0);
    return row;
}

// Bilinear lookup with clamp-to-edge, written out so that C++ and GLSL interpolate identically.
FN vec2 msTableLookupRow(float mu, MsTableRow row) {
    float last = float(MS_TABLE_SIZE - 1);
    float fx = clamp(saturate(mu) * float(MS_TABLE_SIZE) - 0.5f, 0.0f, last);
    // fx >= 0: truncation is floor (as in msTableRow).
    int x0 = int(fx);
    int x1 = min(x0 + 1, MS_TABLE_SIZE - 1);
    float tx = fx - float(x0);
    vec2 bottom = mix(msTableTexel(x0, row.y0), msTableTexel(x1, row.y0), tx);
    vec2 top = mix(msTableTexel(x0, row.y1), msTableTexel(x1, row.y1), tx);
    return mix(bottom, top, row.ty);
}

FN vec2 msTableLookup(float mu, float perceptualRoughness) {
    return msTableLookupRow(mu, msTableRow(perceptualRoughness));
}

FN float ggxEss(float mu, float perceptualRoughness) {
    return 1.0f - msTableLookup(mu, perceptualRoughness).x;
}

// 1 - E_avg, kept as a loss for the lobe's denominator (see the table's note above).
FN float ggxEavgLoss(float perceptualRoughness) {
    return msTableLookup(0.5f, perceptualRoughness).y;
}

FN float ggxEavg(float perceptualRoughness) { return 1.0f - ggxEavgLoss(perceptualRoughness); }

// F_ms of Kulla & Conty 2017 slide 20, per colour channel, from eavgLoss = 1 - E_avg.
FN vec3 multipleScatterFresnel(vec3 f0, float eavgLoss) {
    vec3 favg = F_SchlickAverage(f0);
    return favg * favg * (1.0f - eavgLoss) / (vec3(1.0f) - favg * eavgLoss);
}

// 1 - E(mu): the energy single scattering loses at mu, floored at 0 (the table is an estimate).
FN float ggxEnergyLossRow(float mu, MsTableRow row) {
    return max(msTableLookupRow(mu, row).x, 0.0f);
}

FN float ggxEnergyLoss(float mu, float perceptualRoughness) {
    return ggxEnergyLossRow(mu, msTableRow(perceptualRoughness));
}

// evalMultipleScatter with the wo side's loss and the roughness's table row already known (they
// depend on wo and the material alone, so a path tracer computes them once per vertex and once
// per render rather than once per wi).
FN float evalMultipleScatterWithLossRow(float lossV, float NoL, MsTableRow row, float eavgLoss) {
    float lossL = ggxEnergyLossRow(NoL, row);
    // 1 - E_avg -> 0 only where both losses do too (a mirror); the floor keeps 0 / 0 away.
    return lossV * lossL / (PI * max(eavgLoss, 1e-6f));
}

FN float evalMultipleScatterWithLoss(float lossV, float NoL, float perceptualRoughness,
                                     float eavgLoss) {
    return evalMultipleScatterWithLossRow(lossV, NoL, msTableRow(perceptualRoughness), eavgLoss);
}

// The reciprocal multiple-scattering lobe without its colour F_ms (eavgLoss = 1 - E_avg).
FN float evalMultipleScatter(float NoV, float NoL, float perceptualRoughness, float eavgLoss) {
    return evalMultipleScatterWithLoss(ggxEnergyLoss(NoV, perceptualRoughness), NoL,
                                       perceptualRoughness, eavgLoss);
}

#endif  // PBR_SHARED_ENERGY_GLSL
