// tonemap.glsl — exposure and the tone mappers, shared by the rasterizer's output pass, the
// path tracer's PNG writer and the image-diff PSNR.
#ifndef PBR_SHARED_TONEMAP_GLSL
#define PBR_SHARED_TONEMAP_GLSL

#include "color.glsl"
#include "math.glsl"

const int TONEMAP_LINEAR = 0;   // clamp to [0,1]
const int TONEMAP_ACES = 1;     // Hill's fit of the ACES RRT + sRGB ODT
const int TONEMAP_NEUTRAL = 2;  // Khronos PBR Neutral

// Exposure in EV: scale by 2^ev.
FN vec3 applyExposure(vec3 linear, float exposureEv) { return linear * exp2(exposureEv); }

// Stephen Hill's ACES fit (BakingLab ACES.hlsl): sRGB -> AP1 (with RRT saturation), the
// RRT+ODT rational fit, then back to sRGB. Matrices are column-major in both GLSL and GLM.
FN vec3 tonemapAcesFitted(vec3 color) {
    mat3 inputMatrix = mat3(0.59719f, 0.07600f, 0.02840f, 0.35458f, 0.90834f, 0.13383f, 0.04823f,
                            0.01566f, 0.83777f);
    mat3 outputMatrix = mat3(1.60475f, -0.10208f, -0.00327f, -0.53108f, 1.10813f, -0.07276f,
                             -0.07367f, -0.00605f, 1.07602f);
    vec3 v = inputMatrix * color;
    vec3 a = v * (v + 0.0245786f) - 0.000090537f;
    vec3 b = v * (0.983729f * v + 0.4329510f) + 0.238081f;
    return clamp(outputMatrix * (a / b), vec3(0.0f), vec3(1.0f));
}

// Khronos PBR Neutral tone mapper (Khronos 3D Commerce, 2024 reference implementation).
FN vec3 tonemapPbrNeutral(vec3 color) {
    const float startCompression = 0.8f - 0.04f;
    const float desaturation = 0.15f;
    float x = min(color.x, min(color.y, color.z));
    float offset = x < 0.08f ? x - 6.25f * x * x : 0.04f;
    vec3 c = color - offset;
    float peak = maxComponent(c);
    if (peak < startCompression) return clamp(c, vec3(0.0f), vec3(1.0f));
    const float d = 1.0f - startCompression;
    float newPeak = 1.0f - d * d / (peak + d - startCompression);
    c = c * (newPeak / peak);
    float g = 1.0f - 1.0f / (desaturation * (peak - newPeak) + 1.0f);
    return clamp(mix(c, vec3(newPeak), g), vec3(0.0f), vec3(1.0f));
}

FN vec3 tonemap(vec3 linear, int tonemapper) {
    vec3 c = max(linear, vec3(0.0f));
    if (tonemapper == TONEMAP_ACES) return tonemapAcesFitted(c);
    if (tonemapper == TONEMAP_NEUTRAL) return tonemapPbrNeutral(c);
    return clamp(c, vec3(0.0f), vec3(1.0f));
}

// Linear radiance -> display sRGB in [0,1]: exposure, tone map, encode.
FN vec3 displayEncode(vec3 linear, float exposureEv, int tonemapper) {
    return srgbEncode(tonemap(applyExposure(linear, exposureEv), tonemapper));
}

#endif  // PBR_SHARED_TONEMAP_GLSL
