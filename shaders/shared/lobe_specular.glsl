// lobe_specular.glsl — anisotropic GGX reflection with Schlick Fresnel (the metal / dielectric
// specular of the Disney BRDF) and GTR1 clearcoat.
#ifndef PBR_SHARED_LOBE_SPECULAR_GLSL
#define PBR_SHARED_LOBE_SPECULAR_GLSL

#include "fresnel.glsl"
#include "microfacet.glsl"
#include "warp.glsl"

// Cook-Torrance single scattering, Walter 2007 eq. (20): f = D F G2 / (4 NoL NoV) = D V F,
// with D anisotropic GGX and V height-correlated Smith. Callers pass wo.z, wi.z > 0 and the
// half vector m = normalize(wo + wi).
// evalSpecularGGX with D = D_GGX_Aniso(m, alphaX, alphaY) already known (the BSDF's value and
// density at one wi share it: evalPdfBsdfVertex).
FN vec3 evalSpecularGGXWithD(vec3 wo, vec3 wi, float D, vec3 f0, float alphaX, float alphaY) {
    float V = V_SmithGGXCorrelated(wo, wi, alphaX, alphaY);
    return F_Schlick(f0, halfAngleCosine(wo, wi)) * (D * V);
}

FN vec3 evalSpecularGGX(vec3 wo, vec3 wi, vec3 m, vec3 f0, float alphaX, float alphaY) {
    return evalSpecularGGXWithD(wo, wi, D_GGX_Aniso(m, alphaX, alphaY), f0, alphaX, alphaY);
}

// pdfSpecularVndf for wo.z, wi.z > 0 with m = normalize(wo + wi) and D = D_GGX_Aniso(m) known.
FN float pdfSpecularVndfWithD(vec3 wo, vec3 m, float D, float alphaX, float alphaY) {
    return pdfGgxVndfNormalWithD(wo, m, D, alphaX, alphaY) * reflectionJacobian(wo, m);
}

// Density of wi when m is drawn with sampleGgxVndf and reflected: G1(wo) D(m) / (4 wo.z).
FN float pdfSpecularVndf(vec3 wo, vec3 wi, float alphaX, float alphaY) {
    if (wo.z <= 0.0f || wi.z <= 0.0f) return 0.0f;
    vec3 m = normalize(wo + wi);
    return pdfSpecularVndfWithD(wo, m, D_GGX_Aniso(m, alphaX, alphaY), alphaX, alphaY);
}

// Density of wi when m is drawn with sampleGgxNdf and reflected: D(m) NoH / (4 VoH).
FN float pdfSpecularNdf(vec3 wo, vec3 wi, float alphaX, float alphaY) {
    if (wo.z <= 0.0f || wi.z <= 0.0f) return 0.0f;
    vec3 m = normalize(wo + wi);
    return pdfGgxNdfNormal(m, alphaX, alphaY) * reflectionJacobian(wo, m);
}

// A coat of index 1.5: F0 = ((1.5 - 1) / (1.5 + 1))^2 = 0.04.
const float CLEARCOAT_F0 = 0.04f;

// What a clearcoat of weight `clearcoat` lets through to the base below it for a direction pair
// with half-angle cosine LoH (bsdf.glsl's layering): 1 - clearcoat F_coat(LoH).
FN float clearcoatTransmittance(float clearcoat, float LoH) {
    return 1.0f - clearcoat * F_Schlick(CLEARCOAT_F0, LoH);
}

// Clearcoat, Burley 2012 sec. 5.6: D_GTR1 with alpha = mix(0.1, 0.001, clearcoatGloss),
// Schlick F with F0 = 0.04; masking is GTR1's own height-correlated Smith G (microfacet.glsl)
// rather than Burley's GGX G at alpha 0.25, which is not energy conserving.
FN float evalClearcoat(vec3 wo, vec3 wi, vec3 m, float alpha) {
    float D = D_GTR1(m.z, alpha);
    float V = V_SmithGTR1Correlated(wo, wi, alpha);
    return D * V * F_Schlick(CLEARCOAT_F0, halfAngleCosine(wo, wi));
}

FN float pdfClearcoat(vec3 wo, vec3 wi, float alpha) {
    if (wo.z <= 0.0f || wi.z <= 0.0f) return 0.0f;
    vec3 m = normalize(wo + wi);
    return pdfGtr1Normal(m, alpha) * reflectionJacobian(wo, m);
}

#endif  // PBR_SHARED_LOBE_SPECULAR_GLSL
