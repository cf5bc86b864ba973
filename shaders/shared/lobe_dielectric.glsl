// lobe_dielectric.glsl — rough dielectric BSDF (reflection + refraction), Walter et al. 2007,
// "Microfacet Models for Refraction through Rough Surfaces", with VNDF sampling as in pbrt-v4's
// DielectricBxDF. wo and wi may lie on either side; +z is the outside. Values are for radiance
// transport (the 1 / eta'^2 factor of Walter eq. 21 / Veach 1997 sec. 5.2 is applied).
#ifndef PBR_SHARED_LOBE_DIELECTRIC_GLSL
#define PBR_SHARED_LOBE_DIELECTRIC_GLSL

#include "fresnel.glsl"
#include "microfacet.glsl"
#include "warp.glsl"

// With eta = 1 the refraction half vector eta wi + wo vanishes (Walter eq. 16) and the BTDF is
// a delta for any roughness; an index-matched interface is modelled as eta = 1.001.
const float DIELECTRIC_ETA_MIN = 1.001f;

// The generalized half vector of the pair, facing +z, or the zero vector if it is undefined.
// etaPrime is the relative index seen from wo (eta outside-in, 1 / eta inside-out).
FN vec3 dielectricHalfVector(vec3 wo, vec3 wi, float eta) {
    bool reflectPair = wo.z * wi.z > 0.0f;
    float etaPrime = reflectPair ? 1.0f : (wo.z > 0.0f ? eta : 1.0f / eta);
    vec3 m = wi * etaPrime + wo;
    float len2 = dot(m, m);
    if (len2 <= 0.0f) return vec3(0.0f);
    m = m / sqrt(len2);
    return m.z < 0.0f ? -m : m;
}

FN float evalDielectric(vec3 wo, vec3 wi, float eta, float alphaX, float alphaY) {
    if (wo.z == 0.0f || wi.z == 0.0f) return 0.0f;
    vec3 m = dielectricHalfVector(wo, wi, eta);
    // Back-facing microfacets do not contribute (Walter eq. 17's chi+ factors).
    if (m.z <= 0.0f || dot(m, wi) * wi.z < 0.0f || dot(m, wo) * wo.z < 0.0f) return 0.0f;
    float D = D_GGX_Aniso(m, alphaX, alphaY);
    float G = G2_SmithGGXCorrelated(wo, wi, alphaX, alphaY);
    if (wo.z * wi.z > 0.0f) {
        // Reflection: the symmetric half-angle cosine keeps this lobe exactly reciprocal.
        float cosOM = wo.z > 0.0f ? halfAngleCosine(wo, wi) : -halfAngleCosine(wo, wi);
        return D * G * F_Dielectric(cosOM, eta) / abs(4.0f * wo.z * wi.z);
    }
    float F = F_Dielectric(dot(wo, m), eta);
    float etaPrime = wo.z > 0.0f ? eta : 1.0f / eta;
    // Walter eq. (21): |wi.m||wo.m| / (|wi.n||wo.n|) * (1 - F) D G / (wi.m + wo.m / eta')^2.
    float denom = sqr(dot(wi, m) + dot(wo, m) / etaPrime) * wi.z * wo.z;
    float ft = D * (1.0f - F) * G * abs(dot(wi, m) * dot(wo, m) / denom);
    return ft / sqr(etaPrime);
}

FN float pdfDielectric(vec3 wo, vec3 wi, float eta, float alphaX, float alphaY) {
    if (wo.z == 0.0f || wi.z == 0.0f) return 0.0f;
    vec3 m = dielectricHalfVector(wo, wi, eta);
    if (m.z <= 0.0f || dot(m, wi) * wi.z < 0.0f || dot(m, wo) * wo.z < 0.0f) return 0.0f;
    float R = F_Dielectric(dot(wo, m), eta);
    float pdfM = pdfGgxVndfNormal(wo, m, alphaX, alphaY);
    if (wo.z * wi.z > 0.0f) return pdfM * reflectionJacobian(wo, m) * R;
    float etaPrime = wo.z > 0.0f ? eta : 1.0f / eta;
    // Walter eq. (17): dwm / dwi = |wi.m| / (wi.m + wo.m / eta')^2 (pbrt-v4's form).
    float denom = sqr(dot(wi, m) + dot(wo, m) / etaPrime);
    return pdfM * abs(dot(wi, m)) / denom * (1.0f - R);
}

// Draws wi: a visible normal m (seen from the side wo is on), then reflection with probability
// F(wo.m) or refraction otherwise; u.x makes that choice, (u.y, u.z) pick m. Returns the zero
// vector where no valid direction results (refraction at total internal reflection cannot
// happen: F = 1 there, so reflection is chosen).
FN vec3 sampleDielectric(vec3 wo, vec3 u, float eta, float alphaX, float alphaY) {
    float side = wo.z >= 0.0f ? 1.0f : -1.0f;
    // m faces +z; sampling with the upward-flipped wo draws normals visible from wo's side.
    vec3 m = sampleGgxVndf(wo * side, vec2(u.y, u.z), alphaX, alphaY);
    float cosOM = dot(wo, m);
    float R = F_Dielectric(cosOM, eta);
    if (u.x < R) {
        vec3 wi = reflect(-wo, m);
        return wi.z * wo.z > 0.0f ? wi : vec3(0.0f);
    }
    // Refract wo through m (pbrt-v4 Refract), with the normal flipped to wo's side.
    float relEta = cosOM >= 0.0f ? eta : 1.0f / eta;
    vec3 n = cosOM >= 0.0f ? m : -m;
    float cosI = abs(cosOM);
    float sin2T = (1.0f - cosI * cosI) / (relEta * relEta);
    if (sin2T >= 1.0f) return vec3(0.0f);
    float cosT = safeSqrt(1.0f - sin2T);
    vec3 wi = -wo / relEta + (cosI / relEta - cosT) * n;
    return wi.z * wo.z < 0.0f ? wi : vec3(0.0f);
}

#endif  // PBR_SHARED_LOBE_DIELECTRIC_GLSL
