// microfacet.glsl — GGX (Trowbridge-Reitz) and GTR1 distributions, Smith masking-shadowing.
//
// Directions live in the local shading frame: +z is the normal, +x the tangent along which
// alphaX applies. Smith G is the *height-correlated* form for GGX (Heitz 2014, eq. 99), the
// exact G2 for a microsurface with uncorrelated heights and slopes; Burley 2012 used the
// separable G1 G1 instead. Rasterizer and path tracer both use the form written here.
#ifndef PBR_SHARED_MICROFACET_GLSL
#define PBR_SHARED_MICROFACET_GLSL

#include "math.glsl"

// GGX alpha below this is a mirror for every practical purpose; it keeps D's peak
// 1 / (pi alpha^2) ~ 3e5 inside float range, so roughness 0 needs no delta-lobe special case.
const float GGX_ALPHA_MIN = 1e-3f;

// Isotropic GGX NDF, Walter et al. 2007 eq. (33):
// D = alpha^2 / (pi (NoH^2 (alpha^2 - 1) + 1)^2).
FN float D_GGX(float NoH, float alpha) {
    if (NoH <= 0.0f) return 0.0f;
    float a2 = alpha * alpha;
    float t = NoH * NoH * (a2 - 1.0f) + 1.0f;
    return a2 / (PI * t * t);
}

// Anisotropic GGX NDF, Heitz 2014 eq. (85); Burley 2012 eq. (13) with the same aspect mapping.
FN float D_GGX_Aniso(vec3 m, float alphaX, float alphaY) {
    if (m.z <= 0.0f) return 0.0f;
    float t = sqr(m.x / alphaX) + sqr(m.y / alphaY) + m.z * m.z;
    return 1.0f / (PI * alphaX * alphaY * t * t);
}

// Length of the direction in the "stretched" configuration, |(ax wx, ay wy, wz)|. The Smith
// Lambda of GGX is (stretchedLength / |wz| - 1) / 2 (Heitz 2014 eq. 86), and writing G1, G2 and
// V through it avoids dividing by cos theta at grazing angles.
FN float ggxStretchedLength(vec3 w, float alphaX, float alphaY) {
    return length(vec3(alphaX * w.x, alphaY * w.y, w.z));
}

// Smith masking G1 = 1 / (1 + Lambda(w)), Heitz 2014 eq. (43).
FN float G1_SmithGGX(vec3 w, float alphaX, float alphaY) {
    float cosTheta = abs(w.z);
    return 2.0f * cosTheta / (cosTheta + ggxStretchedLength(w, alphaX, alphaY));
}

// Height-correlated masking-shadowing G2 = 1 / (1 + Lambda(wo) + Lambda(wi)), Heitz 2014 eq. (99).
// Symmetric in wo and wi, which keeps every microfacet lobe reciprocal.
FN float G2_SmithGGXCorrelated(vec3 wo, vec3 wi, float alphaX, float alphaY) {
    float cosO = abs(wo.z);
    float cosI = abs(wi.z);
    float denom = ggxStretchedLength(wo, alphaX, alphaY) * cosI +
                  ggxStretchedLength(wi, alphaX, alphaY) * cosO;
    return denom > 0.0f ? 2.0f * cosO * cosI / denom : 0.0f;
}

// Visibility V = G2 / (4 NoV NoL) in the form of Filament's V_SmithGGXCorrelated_Anisotropic
// (Heitz 2014 eq. 99 divided through): 0.5 / (NoL |stretched wo| + NoV |stretched wi|).
FN float V_SmithGGXCorrelated(vec3 wo, vec3 wi, float alphaX, float alphaY) {
    float lambdaV = abs(wi.z) * ggxStretchedLength(wo, alphaX, alphaY);
    float lambdaL = abs(wo.z) * ggxStretchedLength(wi, alphaX, alphaY);
    return 0.5f / (lambdaV + lambdaL);
}

// Generalized-Trowbridge-Reitz with gamma = 1 (Berry), normalised, Burley 2012 eq. (4) and
// appendix B.2: D = (alpha^2 - 1) / (pi ln(alpha^2) (1 + (alpha^2 - 1) NoH^2)). Clearcoat only.
FN float D_GTR1(float NoH, float alpha) {
    if (NoH <= 0.0f) return 0.0f;
    if (alpha >= 1.0f) return INV_PI;
    float a2 = alpha * alpha;
    float t = 1.0f + (a2 - 1.0f) * NoH * NoH;
    return (a2 - 1.0f) / (PI * log(a2) * t);
}

#endif  // PBR_SHARED_MICROFACET_GLSL
