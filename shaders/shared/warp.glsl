// warp.glsl — maps from uniform random numbers in [0,1)^2 to directions, with their densities.
// All densities are per unit solid angle, in the local frame (+z = normal).
#ifndef PBR_SHARED_WARP_GLSL
#define PBR_SHARED_WARP_GLSL

#include "math.glsl"
#include "microfacet.glsl"

// Van der Corput radical inverse in base 2 (Hammersley point set, Pharr et al. pbrt-v4 7.4.1).
// 2^-32 turns the reversed 32-bit integer into [0,1).
FN float radicalInverseBase2(uint i) { return float(bitfieldReverse(i)) * 2.3283064365386963e-10f; }

// The i-th of n Hammersley points; the deterministic set both LUT builders (GPU and CPU) use.
FN vec2 hammersley(uint i, uint n) {
    return vec2((float(i) + 0.5f) / float(n), radicalInverseBase2(i));
}

// Cosine-weighted hemisphere (Malley's method on a polar disk warp): pdf = cos(theta) / pi.
FN vec3 sampleCosineHemisphere(vec2 u) {
    float r = sqrt(u.x);
    vec2 azimuth = cosSinTwoPi(u.y);
    return vec3(r * azimuth.x, r * azimuth.y, safeSqrt(1.0f - u.x));
}

FN float pdfCosineHemisphere(vec3 w) { return max(w.z, 0.0f) * INV_PI; }

// GGX NDF sampling: draws m with density D(m) cos(theta_m). Slopes of the unit GGX distribution
// have radial CDF 1 - 1 / (1 + r^2), so r^2 = u / (1 - u); stretching the slopes by (alphaX,
// alphaY) gives the anisotropic distribution (Heitz 2014, sec. 5.3; Walter 2007 eq. 35-36).
FN vec3 sampleGgxNdf(vec2 u, float alphaX, float alphaY) {
    // 1 - u never reaches 0 for u in [0,1); the floor guards u supplied as exactly 1.
    float slopeRadius = sqrt(u.x / max(1.0f - u.x, 1e-7f));
    vec2 azimuth = cosSinTwoPi(u.y);
    return normalize(
        vec3(alphaX * slopeRadius * azimuth.x, alphaY * slopeRadius * azimuth.y, 1.0f));
}

// Density of the microfacet normal m under sampleGgxNdf.
FN float pdfGgxNdfNormal(vec3 m, float alphaX, float alphaY) {
    return D_GGX_Aniso(m, alphaX, alphaY) * max(m.z, 0.0f);
}

// Visible-normal sampling, Heitz 2018, "Sampling the GGX Distribution of Visible Normals",
// listing 1, split in two: the view's frame in the stretched space (vh and the disk's axes t1,
// t2), and the normal for a point (p1, p2) of the unit disk in that frame. Uniform points on the
// disk give m with density D_wo(m); the rasterizer's anisotropic lobe (ibl_shading.glsl) places
// its own points along a line of the disk, one frame per fragment.
struct GgxVndfFrame {
    vec3 vh;
    vec3 t1;
    vec3 t2;
};
FN GgxVndfFrame makeGgxVndfFrame(vec3 wo, float alphaX, float alphaY) {
    GgxVndfFrame f;
    f.vh = normalize(vec3(alphaX * wo.x, alphaY * wo.y, wo.z));
    float lensq = f.vh.x * f.vh.x + f.vh.y * f.vh.y;
    f.t1 = lensq > 0.0f ? vec3(-f.vh.y, f.vh.x, 0.0f) / sqrt(lensq) : vec3(1.0f, 0.0f, 0.0f);
    f.t2 = cross(f.vh, f.t1);
    return f;
}
FN vec3 ggxVndfNormalFromDisk(GgxVndfFrame f, float p1, float p2, float alphaX, float alphaY) {
    float s = 0.5f * (1.0f + f.vh.z);
    float q2 = (1.0f - s) * safeSqrt(1.0f - p1 * p1) + s * p2;
    vec3 nh = p1 * f.t1 + q2 * f.t2 + safeSqrt(1.0f - p1 * p1 - q2 * q2) * f.vh;
    return normalize(vec3(alphaX * nh.x, alphaY * nh.y, max(nh.z, 0.0f)));
}
// Requires wo.z > 0; draws m with density D_wo(m) = G1(wo) max(0, wo.m) D(m) / wo.z.
FN vec3 sampleGgxVndf(vec3 wo, vec2 u, float alphaX, float alphaY) {
    float r = sqrt(u.x);
    vec2 azimuth = cosSinTwoPi(u.y);
    return ggxVndfNormalFromDisk(makeGgxVndfFrame(wo, alphaX, alphaY), r * azimuth.x,
                                 r * azimuth.y, alphaX, alphaY);
}

// Density of m (upper hemisphere) under sampleGgxVndf for wo on either side of the surface:
// wo below is mirrored up first, as the sampler sees it. Normals facing away from the (mirrored)
// wo are invisible and have density 0 (pbrt-v4's D(w, wm) takes |w.wm| and relies on its
// callers to reject those; here the density itself integrates to 1).
// The same with D = D_GGX_Aniso(m, alphaX, alphaY) supplied by a caller that has it.
FN float pdfGgxVndfNormalWithD(vec3 wo, vec3 m, float D, float alphaX, float alphaY) {
    float cosO = abs(wo.z);
    if (cosO <= 0.0f) return 0.0f;
    float cosOM = max(dot(wo.z < 0.0f ? -wo : wo, m), 0.0f);
    return G1_SmithGGX(wo, alphaX, alphaY) * cosOM * D / cosO;
}

FN float pdfGgxVndfNormal(vec3 wo, vec3 m, float alphaX, float alphaY) {
    return pdfGgxVndfNormalWithD(wo, m, D_GGX_Aniso(m, alphaX, alphaY), alphaX, alphaY);
}

// GTR1 (clearcoat) half-vector sampling, Burley 2012 appendix B.2 eq. (2):
// cos^2 theta_h = (1 - alpha^(2 (1 - u))) / (1 - alpha^2); density D_GTR1(m) cos(theta_m).
FN vec3 sampleGtr1(vec2 u, float alpha) {
    float a2 = alpha * alpha;
    float cos2Theta = alpha >= 1.0f ? 1.0f - u.x : (1.0f - pow(a2, 1.0f - u.x)) / (1.0f - a2);
    float cosTheta = safeSqrt(cos2Theta);
    float sinTheta = safeSqrt(1.0f - cos2Theta);
    vec2 azimuth = cosSinTwoPi(u.y);
    return vec3(sinTheta * azimuth.x, sinTheta * azimuth.y, cosTheta);
}

FN float pdfGtr1Normal(vec3 m, float alpha) { return D_GTR1(m.z, alpha) * max(m.z, 0.0f); }

// Change of variables from the half vector to the reflected direction, Walter 2007 eq. (14):
// dwh / dwi = 1 / (4 |wo . m|).
FN float reflectionJacobian(vec3 wo, vec3 m) {
    float cosOM = abs(dot(wo, m));
    return cosOM > 0.0f ? 0.25f / cosOM : 0.0f;
}

#endif  // PBR_SHARED_WARP_GLSL
