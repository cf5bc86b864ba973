// fresnel.glsl — Fresnel reflectance.
#ifndef PBR_SHARED_FRESNEL_GLSL
#define PBR_SHARED_FRESNEL_GLSL

#include "math.glsl"

// Schlick 1994, "An Inexpensive BRDF Model for Physically-based Rendering", eq. (15): the weight
// (1 - cos)^5 that blends F0 toward 1.
FN float F_SchlickWeight(float cosTheta) { return pow5(1.0f - saturate(cosTheta)); }

FN vec3 F_Schlick(vec3 f0, float cosTheta) {
    return f0 + (vec3(1.0f) - f0) * F_SchlickWeight(cosTheta);
}

FN float F_Schlick(float f0, float cosTheta) {
    return f0 + (1.0f - f0) * F_SchlickWeight(cosTheta);
}

// Hemispherical average 2 * integral of F_Schlick(mu) mu dmu = f0 + (1 - f0) / 21
// (Kulla & Conty 2017, slide 20, evaluated for Schlick's polynomial).
FN vec3 F_SchlickAverage(vec3 f0) { return f0 + (vec3(1.0f) - f0) * (1.0f / 21.0f); }

// Exact unpolarised Fresnel reflectance of a dielectric interface (pbrt-v4 FrDielectric).
// cosThetaI is measured on the side of the incident direction; a negative value means the ray
// arrives from inside, where the relative index is 1/eta. Total internal reflection returns 1.
// Used for the transmissive lobe, where Schlick's curve cannot represent TIR (Burley 2015 sec. 3).
FN float F_Dielectric(float cosThetaI, float eta) {
    float cosI = clamp(cosThetaI, -1.0f, 1.0f);
    float relEta = eta;
    if (cosI < 0.0f) {
        relEta = 1.0f / eta;
        cosI = -cosI;
    }
    float sin2ThetaT = (1.0f - cosI * cosI) / (relEta * relEta);
    if (sin2ThetaT >= 1.0f) return 1.0f;
    float cosT = safeSqrt(1.0f - sin2ThetaT);
    float rParallel = (relEta * cosI - cosT) / (relEta * cosI + cosT);
    float rPerpendicular = (cosI - relEta * cosT) / (cosI + relEta * cosT);
    return 0.5f * (rParallel * rParallel + rPerpendicular * rPerpendicular);
}

#endif  // PBR_SHARED_FRESNEL_GLSL
