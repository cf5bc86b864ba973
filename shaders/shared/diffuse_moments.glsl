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

// The sheen lobe (evalSheen: (1 - LoH)^5, LoH^2 = (1 + l.v) / 2) is a function of l.v alone, a
// round lobe about -v (0.09 of its peak at 45 degrees from it), which lies below the horizon for
// every view: what the horizon leaves of it, weighted by NoL, is a crescent along the far horizon,
// spread in azimuth. The raster reads it as three prefiltered lobes (D(h) NoL about each
// direction, the chain's levels blended as prefilteredLod does), all at `elevation` above the far
// horizon (in the plane of n and -v's tangent), the centre one there and two at +-`azimuth` about
// n from it, sharing 1 - centreWeight. Each parameter is linear in NoV: a least-squares line
// through the per-NoV minima (NoV 0.05 to 0.95 in steps of 0.1, grids of 0.02 in elevation, 0.025
// in azimuth, 0.05 in lod, 0.05 in weight) of the L1 distance between the normalised lobe and the
// reads' mixture over the sphere (the reads' mass below the horizon counts as error). The distance
// (out of 2) is 0.34-0.45 for NoV <= 0.85, 0.58 at 0.95 (11% of the reads' mass lies below the
// horizon); one read about the centroid, as before, 0.51-0.78 and 0.93
// (DiffuseMoments.SheenReadsFitTheLobe measures it). The level fraction
// sqrt(roughness) (prefilteredLod) is what is linear: 3.54 - 0.57 NoV of the chain's 5 levels.
struct SheenReads {
    float elevation;     // radians above the horizon, on the side away from v
    float azimuth;       // radians about n between the centre read and each side read
    float roughness;     // perceptual roughness of the three prefiltered reads
    float centreWeight;  // the centre read's share; the side reads take half the rest each
};
FN SheenReads sheenReads(float NoV) {
    SheenReads s;
    s.elevation = 0.471f - 0.222f * NoV;
    s.azimuth = 0.392f + 0.167f * NoV;
    s.roughness = sqr(0.7082f - 0.1146f * NoV);
    s.centreWeight = 0.5f - 0.12f * NoV;
    return s;
}

#endif  // PBR_SHARED_DIFFUSE_MOMENTS_GLSL
