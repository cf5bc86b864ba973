// lut_integrands.glsl — the directional-albedo integrals behind the split-sum lookup tables,
// written in the shared GLSL/C++ subset (shared/bridge.glsl rules) so that the GPU LUT pass
// (lut.frag) and the CPU reference (src/ibl/lut_cpu.cpp) run the very same code. Every
// integrand is a term of the shared BSDF; nothing here restates a BRDF formula.
//
// Table layout: x = NoV = (i + 0.5) / N at texel centres (NoV = 0 has no view direction), y = j /
// (N - 1) is the perceptual roughness (the clearcoat column: clearcoatGloss), so that roughness
// 0 and 1, where presets live, are rows rather than clamped extrapolations (as energy.glsl's
// table). Estimates use the Hammersley set.
#ifndef PBR_IBL_LUT_INTEGRANDS_GLSL
#define PBR_IBL_LUT_INTEGRANDS_GLSL

#include "../shared/bsdf.glsl"

FN float lutNoV(int i, int size) { return (float(i) + 0.5f) / float(size); }
FN float lutRoughness(int j, int size) { return float(j) / float(size - 1); }

// The view direction in the local frame for a given NoV (azimuth 0).
FN vec3 lutViewDirection(float NoV) { return vec3(safeSqrt(1.0f - NoV * NoV), 0.0f, NoV); }

// Karis 2013 split-sum DFG term: int f_GGX cos = F0 A + B for Schlick's F, single scattering.
// VNDF sampling (Heitz 2018) makes the F = 1 weight f cos / pdf = G2 / G1(wo); Schlick splits it
// into A = int (1 - Fw) ... and B = int Fw ... with Fw = F_SchlickWeight(VoH).
FN vec2 integrateDfg(float NoV, float perceptualRoughness, int sampleCount) {
    float alpha = max(perceptualRoughness * perceptualRoughness, GGX_ALPHA_MIN);
    vec3 wo = lutViewDirection(NoV);
    float g1 = G1_SmithGGX(wo, alpha, alpha);
    vec2 sum = vec2(0.0f);
    for (int i = 0; i < sampleCount; ++i) {
        vec3 m = sampleGgxVndf(wo, hammersley(uint(i), uint(sampleCount)), alpha, alpha);
        vec3 wi = reflect(-wo, m);
        if (wi.z <= 0.0f) continue;
        float w = G2_SmithGGXCorrelated(wo, wi, alpha, alpha) / g1;
        float fw = F_SchlickWeight(dot(wo, m));
        sum += vec2((1.0f - fw) * w, fw * w);
    }
    return sum / float(sampleCount);
}

// Directional albedos int f cos dwi of the diffuse-side lobes, by cosine sampling (f cos / pdf =
// pi f): x = Burley diffuse, y = the Hanrahan-Krueger subsurface lobe (both per unit albedo,
// view dependent through the retro-reflection / F_ss terms), z = sheen per unit sheen colour.
FN vec3 integrateDiffuseAlbedos(float NoV, float perceptualRoughness, int sampleCount) {
    vec3 wo = lutViewDirection(NoV);
    vec3 sum = vec3(0.0f);
    for (int i = 0; i < sampleCount; ++i) {
        vec3 wi = sampleCosineHemisphere(hammersley(uint(i), uint(sampleCount)));
        if (wi.z <= BSDF_COS_EPSILON) continue;
        float LoH = saturate(dot(wi, normalize(wo + wi)));
        float burley = Fd_Burley(NoV, wi.z, LoH, perceptualRoughness);
        float subsurface = Fd_SubsurfaceHK(NoV, wi.z, LoH, perceptualRoughness);
        float sheen = evalSheen(vec3(1.0f), LoH).x;
        sum += vec3(burley, subsurface, sheen) * PI;
    }
    return sum / float(sampleCount);
}

// Clearcoat albedo int f_coat cos dwi (its F0 = 0.04 included) at coat strength 1, by the
// shared GTR1 sampler and pdf.
FN float integrateClearcoatAlbedo(float NoV, float clearcoatGloss, int sampleCount) {
    float alpha = mix(0.1f, 0.001f, clearcoatGloss);
    vec3 wo = lutViewDirection(NoV);
    float sum = 0.0f;
    for (int i = 0; i < sampleCount; ++i) {
        vec3 m = sampleGtr1(hammersley(uint(i), uint(sampleCount)), alpha);
        vec3 wi = reflect(-wo, m);
        if (wi.z <= BSDF_COS_EPSILON) continue;
        float pdf = pdfClearcoat(wo, wi, alpha);
        if (pdf > 0.0f) sum += evalClearcoat(wo, wi, m, alpha) * wi.z / pdf;
    }
    return sum / float(sampleCount);
}

// What a clearcoat takes from the lobes under it. bsdf.glsl attenuates the base by
// 1 - clearcoat F_Schlick(CLEARCOAT_F0, LoH) per direction pair, and F_Schlick = F0 + (1 - F0) Fw,
// so the base's attenuated albedo needs, besides the lobe's albedo, its albedo weighted by
// Fw(LoH) = F_SchlickWeight(LoH): x = int Fw(VoH)^2 f_GGX cos with F = Fw (single scattering, as
// integrateDfg: with B = int Fw f cos the GGX lobe's Fw-weighted albedo is F0 (B - x) + x);
// y = int Fw(LoH) Fd_Burley cos per unit albedo (as integrateDiffuseAlbedos).
FN vec2 integrateCoatAttenuation(float NoV, float perceptualRoughness, int sampleCount) {
    float alpha = max(perceptualRoughness * perceptualRoughness, GGX_ALPHA_MIN);
    vec3 wo = lutViewDirection(NoV);
    float g1 = G1_SmithGGX(wo, alpha, alpha);
    vec2 sum = vec2(0.0f);
    for (int i = 0; i < sampleCount; ++i) {
        vec2 u = hammersley(uint(i), uint(sampleCount));
        vec3 m = sampleGgxVndf(wo, u, alpha, alpha);
        vec3 wi = reflect(-wo, m);
        if (wi.z > 0.0f) {
            float fw = F_SchlickWeight(dot(wo, m));
            sum.x += fw * fw * G2_SmithGGXCorrelated(wo, wi, alpha, alpha) / g1;
        }
        vec3 wd = sampleCosineHemisphere(u);
        if (wd.z <= BSDF_COS_EPSILON) continue;
        float LoH = saturate(dot(wd, normalize(wo + wd)));
        sum.y += F_SchlickWeight(LoH) * Fd_Burley(NoV, wd.z, LoH, perceptualRoughness) * PI;
    }
    return sum / float(sampleCount);
}

#endif  // PBR_IBL_LUT_INTEGRANDS_GLSL
