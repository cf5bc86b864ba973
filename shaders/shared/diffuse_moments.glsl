// diffuse_moments.glsl — Burley's diffuse lobe (lobe_diffuse.glsl) as a sum of five fixed
// functions of L, so that its integral against an environment is a sum of five precomputed maps
// instead of one irradiance lookup along a fitted direction.
//
// Fd_Burley = (1 + A F_L)(1 + A F_V) / pi, F_L = (1 - NoL)^5, F_V = (1 - NoV)^5 and
// A = F_D90 - 1 = 2 r LoH^2 - 0.5 = a0 + r (l.v) with a0 = r - 0.5, since 2 LoH^2 = 1 + l.v for
// the half vector of l and v (r: perceptual roughness). Expanded,
//   pi Fd_Burley = 1 + A F_V + A F_L + A^2 F_L F_V,
// and A is linear in l.v, so int L pi Fd_Burley NoL dl is exactly
//   w.irradiance E0 + w.horizon E_F + w.moment v.M0 + w.horizonMoment v.M_F + w.horizonSecond S_F
// with E0 = int L NoL, M0 = int L NoL l, E_F = int L NoL F_L, M_F = int L NoL F_L l and
// S_F = v^T (int L NoL F_L l l^T) v: all but the last are functions of the normal alone, baked
// into cube maps like the irradiance (ibl/irradiance.frag). tests/bsdf/diffuse_moments_test.cpp
// checks the expansion against Fd_Burley on single directions and the uniform albedo against a
// Monte Carlo integral of it.
#ifndef PBR_SHARED_DIFFUSE_MOMENTS_GLSL
#define PBR_SHARED_DIFFUSE_MOMENTS_GLSL

#include "math.glsl"

// The weights of the five integrals (see above), for a view at NoV.
struct BurleyMomentWeights {
    float irradiance;      // E0
    float horizon;         // E_F
    float moment;          // v.M0
    float horizonMoment;   // v.M_F
    float horizonSecond;   // v^T S_F v
};

FN BurleyMomentWeights burleyMomentWeights(float NoV, float perceptualRoughness) {
    float r = perceptualRoughness;
    float a0 = r - 0.5f;
    float viewScatter = pow5(1.0f - NoV);
    BurleyMomentWeights w;
    w.irradiance = 1.0f + viewScatter * a0;                      // 1 + a0 F_V
    w.horizon = a0 + viewScatter * a0 * a0;                      // a0 F_L + a0^2 F_L F_V
    w.moment = viewScatter * r;                                  // r (l.v) F_V
    w.horizonMoment = r + 2.0f * viewScatter * a0 * r;           // r (l.v) F_L (1 + 2 a0 F_V)
    w.horizonSecond = viewScatter * r * r;                       // r^2 (l.v)^2 F_L F_V
    return w;
}

// The moments of a uniform unit environment over the hemisphere about n, per pi, with
// mu = NoL: E0 = 2 pi int mu = pi; E_F = 2 pi int mu (1 - mu)^5 = 2 pi B(2, 6) = pi / 21;
// v.M0 = NoV 2 pi int mu^2 = (2/3) pi NoV; v.M_F = NoV 2 pi B(3, 6) = pi NoV / 84; the second
// moment's normal part 2 pi B(4, 6) = pi / 252 and each tangent part half the rest,
// (pi / 21 - pi / 252) / 2 = 11 pi / 504.
FN float uniformHorizonIrradiance() { return 1.0f / 21.0f; }
FN float uniformIrradianceMoment(float NoV) { return (2.0f / 3.0f) * NoV; }
FN float uniformHorizonMoment(float NoV) { return NoV / 84.0f; }
// v^T S_F v / pi per unit E_F / pi: the uniform environment's shape, (NoV^2 / 252 + (1 - NoV^2)
// 11 / 504) * 21. The raster uses it as the second moment of any environment (it carries
// F_V r^2 <= 0.03 r^2 for NoV > 0.5, so only grazing views see its error).
FN float horizonSecondShape(float NoV) {
    float c2 = NoV * NoV;
    return c2 / 12.0f + (1.0f - c2) * (11.0f / 24.0f);
}

// The directional albedo of Fd_Burley (int Fd_Burley NoL dl) from the weights and the uniform
// moments: exact, the value the raster's sum takes under a uniform environment.
FN float burleyMomentAlbedo(BurleyMomentWeights w, float NoV) {
    float eF = uniformHorizonIrradiance();
    return w.irradiance + w.horizon * eF + w.moment * uniformIrradianceMoment(NoV) +
           w.horizonMoment * uniformHorizonMoment(NoV) +
           w.horizonSecond * eF * horizonSecondShape(NoV);
}

// The Hanrahan-Krueger subsurface lobe (Fd_SubsurfaceHK) has 1 / (NoL + NoV) in it, no
// polynomial, so it is not expanded: its shape in NoL is read as a + b NoL, with b / a chosen so
// that the lobe's NoL-weighted mean NoL (its centroid along n) is the HK lobe's, i.e.
// (1/3 + g/4) / (1/2 + g/3) = mean NoL for g = b / a. Then int L HK NoL ~ albedo (E0 + g n.M0) /
// (1 + 2 g / 3) (per pi; the denominator is the same sum for a uniform environment). g is a fit
// over (NoV, roughness) of the centroid's g from a quadrature of Fd_SubsurfaceHK (0.05 <= NoV <=
// 1, roughness 0 to 1; tests/bsdf/diffuse_moments_test.cpp measures the fit's error). The lobe
// is flatter than the cosine (g < 0): it weighs the horizon more. Its lean toward V (a centroid
// off n by < 0.02 for NoV > 0.3) is left out.
FN float subsurfaceProfileSlope(float NoV, float perceptualRoughness) {
    float r = perceptualRoughness;
    return -0.5398f - 0.2883f * r + (0.0912f + 0.6368f * r) * NoV +
           (0.0971f - 0.4335f * r) * NoV * NoV;
}

// The sheen lobe (evalSheen: (1 - LoH)^5) peaks where l is opposite v, so it sees the
// environment behind the surface, near the far horizon: its NoL-weighted centroid, in (n, t)
// with t the unit tangent toward v, is about (0.46 - 0.17 NoV, -0.77) (a fit to quadrature,
// 59 degrees from n at grazing view, 68 at NoV 0.9; the test measures it). The raster reads
// the irradiance along it.
FN vec2 sheenCentroid(float NoV) { return vec2(0.46f - 0.17f * NoV, -0.77f); }

#endif  // PBR_SHARED_DIFFUSE_MOMENTS_GLSL
