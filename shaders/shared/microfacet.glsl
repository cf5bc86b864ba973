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

// Smith Lambda of the GTR1 (Berry) distribution, derived here from Heitz 2014 eq. (72),
// Lambda(mu) = (1/mu) integral_mu^inf (q - mu) P2(q) dq with mu = cot(theta), for the GTR1 slope
// marginal P2(q) = (pi c / (1 - a^2)) (1/sqrt(q^2 + a^2) - 1/sqrt(q^2 + 1)), c the D_GTR1 constant:
//   Lambda = [sqrt(mu^2+1) - sqrt(mu^2+a^2) + mu ln((mu + sqrt(mu^2+a^2)) / (mu + sqrt(mu^2+1)))]
//            / (mu ln(1/a^2)).
// Burley 2012 paired GTR1 with GGX's G at alpha 0.25 instead; that pairing is not the masking of
// GTR1 and reflects up to 1.5x the incident energy at grazing view (tests/bsdf/energy_test.cpp).
// The first difference is written as (1 - a^2) / (A + B) to avoid cancellation near normal
// incidence. Valid for 0 < alpha < 1 (clearcoat alpha is in [0.001, 0.1]).
FN float Lambda_GTR1(vec3 w, float alpha) {
    float cosTheta = abs(w.z);
    if (cosTheta >= 1.0f) return 0.0f;
    // cot(theta) floored at 1e-7 so the grazing limit (Lambda -> inf, G -> 0) stays finite.
    float mu = max(cosTheta / safeSqrt(1.0f - cosTheta * cosTheta), 1e-7f);
    float a2 = alpha * alpha;
    float a = sqrt(mu * mu + a2);
    float b = sqrt(mu * mu + 1.0f);
    float numerator = (1.0f - a2) / (a + b) + mu * log((mu + a) / (mu + b));
    return max(numerator, 0.0f) / (mu * log(1.0f / a2));
}

// Height-correlated G2 of GTR1 divided by 4 NoV NoL, the clearcoat's visibility term.
FN float V_SmithGTR1Correlated(vec3 wo, vec3 wi, float alpha) {
    float denom = 4.0f * abs(wo.z) * abs(wi.z) *
                  (1.0f + Lambda_GTR1(wo, alpha) + Lambda_GTR1(wi, alpha));
    return denom > 0.0f ? 1.0f / denom : 0.0f;
}

// cos of the angle between wo (or wi) and their half vector, from the half-angle identity
// cos(theta_d) = sqrt((1 + wo.wi) / 2): exactly symmetric in float, unlike dot(wi, m), so that
// every lobe that depends on LoH is reciprocal to the last bit.
FN float halfAngleCosine(vec3 wo, vec3 wi) { return safeSqrt(0.5f + 0.5f * dot(wo, wi)); }

#endif  // PBR_SHARED_MICROFACET_GLSL
