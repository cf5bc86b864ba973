// lobe_diffuse.glsl — Lambert, Burley's retro-reflective diffuse and the Hanrahan-Krueger-like
// subsurface lobe. Each returns f / albedo (multiply by the albedo colour). All are sampled
// with sampleCosineHemisphere.
#ifndef PBR_SHARED_LOBE_DIFFUSE_GLSL
#define PBR_SHARED_LOBE_DIFFUSE_GLSL

#include "math.glsl"

// Lambert: f = albedo / pi; its directional albedo is exactly the albedo.
FN float Fd_Lambert() { return INV_PI; }

// Burley 2012 sec. 5.3 eq. (3): (1 + (F_D90 - 1)(1 - NoL)^5)(1 + (F_D90 - 1)(1 - NoV)^5) / pi
// with F_D90 = 0.5 + 2 roughness LoH^2 (perceptual roughness). Not energy conserving: its
// directional albedo exceeds 1 at grazing view on rough surfaces (measured in
// tests/bsdf/energy_test.cpp), and that is Disney's model as published, kept on purpose.
// diffuse_moments.glsl re-expands this lobe for the raster's moment maps: a change of F_D90
// here must be made there too (DiffuseMoments.ExpansionIsBurleyOnSingleDirections checks it).
FN float Fd_Burley(float NoV, float NoL, float LoH, float perceptualRoughness) {
    float fd90 = 0.5f + 2.0f * perceptualRoughness * LoH * LoH;
    float lightScatter = 1.0f + (fd90 - 1.0f) * pow5(1.0f - NoL);
    float viewScatter = 1.0f + (fd90 - 1.0f) * pow5(1.0f - NoV);
    return lightScatter * viewScatter * INV_PI;
}

// Burley 2012 sec. 5.3 (disney.brdf in BRDF Explorer): the Hanrahan-Krueger 1993 single-
// scattering shape, 1.25 (F_ss (1 / (NoL + NoV) - 0.5) + 0.5) / pi with F_ss90 = roughness LoH^2.
// 1 / (NoL + NoV) >= 0.5, so the lobe is positive; callers pass NoL, NoV > 0.
FN float Fd_SubsurfaceHK(float NoV, float NoL, float LoH, float perceptualRoughness) {
    float fss90 = LoH * LoH * perceptualRoughness;
    float fss = mix(1.0f, fss90, pow5(1.0f - NoL)) * mix(1.0f, fss90, pow5(1.0f - NoV));
    return 1.25f * (fss * (1.0f / (NoL + NoV) - 0.5f) + 0.5f) * INV_PI;
}

#endif  // PBR_SHARED_LOBE_DIFFUSE_GLSL
