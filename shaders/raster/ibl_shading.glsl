// ibl_shading.glsl — split-sum image-based shading of the shared Disney BSDF (GPU only: it reads
// the precomputed maps). The BsdfParams come from the shared makeBsdfParams, so the weights,
// F0, alphas and F_ms are the path tracer's; each lobe's integral against the environment is
// then approximated as (prefiltered or irradiance lookup) x (directional albedo from the LUTs):
// [1] Karis 2013, "Real Shading in Unreal Engine 4": split sum, DFG scale/bias.
// [2] Kulla & Conty 2017: multiple scattering, albedo F_ms (1 - E(NoV)), near-diffuse angular shape.
// [3] Walter et al. 2007, "Microfacet Models for Refraction", eq. 14: the reflection Jacobian.
// [4] The transmitted lookups follow the chords of a sphere (Filament's "solid sphere" idea,
//     with the exact exit normal and internal reflections).
// [5] Lagarde & de Rousiers 2014, "Moving Frostbite to PBR", sec. 4.9.3, listing 22: the
//     dominant direction of rough specular lobes (specularLean). (Its listing 26, the diffuse
//     one, gave way to [6]: matte_white relMAE studio 0.048 -> 0.011.)
// [6] Burley's diffuse lobe is a polynomial in l.v and (1 - NoL)^5: its integral is a sum of
//     baked moments of the environment (shared/diffuse_moments.glsl); the HK lobe is read
//     through the same maps by its NoL profile, sheen as three prefiltered reads along the far
//     horizon (sheenRadiance).
// Includers define msTableTexel and include shared/bsdf.glsl first. PBR_NO_CLEARCOAT and
// PBR_NO_TRANSMISSION leave out those lobes' code for materials without them (llvmpipe
// executes both sides of a branch; raster/renderer.cpp compiles one program per variant).
#ifndef PBR_RASTER_IBL_SHADING_GLSL
#define PBR_RASTER_IBL_SHADING_GLSL

#include "../shared/diffuse_moments.glsl"
#include "lobe_fades.glsl"

uniform samplerCube uPrefiltered;
uniform samplerCube uIrradiance;  // E(n) / pi
// The moments of Burley's lobe, per pi, of the luminance (irradiance.frag): (M0(n) world
// vector, E_F(n)) and (M_F(n) world vector, 1).
uniform samplerCube uIrradianceMoment;
uniform samplerCube uHorizonMoment;
uniform sampler2D uEquirect;      // the source map at full resolution, with mips
uniform sampler2D uDfgLut;        // A, B, Burley albedo, HK albedo over (NoV, roughness)
uniform sampler2D uCoatLut;       // sheen albedo (NoV), clearcoat albedo (NoV, gloss)
uniform float uPrefilteredMaxLod;
uniform float uEnvRotation;  // radians about +Y (shared rotateY)

// Rotated environment lookups: the maps are built unrotated, the rotation is per frame.
// PBR_NO_ENV_ROTATION (Renderer::shadingProgram, rotation exactly 0, the default): rotateY by 0
// returns d up to the sign of a zero component, so the lookups are the same.
#ifdef PBR_NO_ENV_ROTATION
vec3 envDirection(vec3 d) { return d; }
#else
vec3 envDirection(vec3 d) { return rotateY(d, -uEnvRotation); }
#endif
// Level i of the prefiltered chain holds perceptual roughness (i / maxLod)^2 (environment_maps.h,
// prefilterLevelRoughness): levels crowd toward the mirror, where the lobe changes fastest, so
// a roughness between two levels blends two similar lobes (with a linear spacing, roughness 0.03
// read 16% of the roughness-0.2 level and leaked light into dark reflections).
float prefilteredLod(float perceptualRoughness) {
    return sqrt(saturate(perceptualRoughness)) * uPrefilteredMaxLod;
}
// The GGX alpha prefiltered level `level` holds: prefilteredLod's inverse, alpha = roughness^2.
float prefilterLevelAlpha(float level) { return pow(level / uPrefilteredMaxLod, 4.0f); }

// The unit tangent toward V (V's azimuth about N), or T where V is along N.
vec3 towardView(vec3 N, vec3 T, vec3 V, float NoV) {
    vec3 toward = V - N * NoV;
    float len2 = dot(toward, toward);
    return len2 > 1e-8f ? toward * inversesqrt(len2) : T;
}

// d need not be unit: a cube lookup divides by its major axis.
vec3 prefilteredRadiance(vec3 d, float perceptualRoughness) {
    return textureLod(uPrefiltered, envDirection(d), prefilteredLod(perceptualRoughness)).rgb;
}

// Footprint and source of the sharp lobes. textureGrad over `width` picks the mip whose texel is
// `width`; the box-built mips (s^2 / 12) and the bilinear tap (s^2 / 6) filter with standard
// deviation width / 2. kFootprintScale: the width per unit GGX alpha that matches the GGX lobe's
// core: its slope density falls to half at s = alpha sqrt(sqrt(2) - 1), i.e. L = 1.287 alpha,
// which a Gaussian of deviation 1.093 alpha shares (width = 2.187 alpha). kPixelFootprint:
// the pixel's box (variance |d|^2 / 12 in L) enters alpha^2 as kPixelFootprint |d|^2 / 24,
// which that filter then reads as deviation exactly sqrt(|d|^2 / 12). Against the tracer on the
// exact sphere (relMAE studio/outdoor, table total of the 36 cells, kCoatTopLogAlpha -2):
// scale 2 / pixel 1 (as measured on the UV mesh): chrome 0.0108/0.0138, glass 0.1645/0.0182,
// total 2.1633; 2 / 2: chrome 0.0084/0.0126, glass 0.1617/0.0222, total 2.1619; 2.83 / 1:
// 2.1649; 1.41 / 2: 2.1600; 1.41 / 4: 2.1860 (glass outdoor 0.0335); as here (2.187 / 1.67):
// chrome 0.0091/0.0126, glass 0.1608/0.0208, total 2.1601. Below kSharpAlpha.x the taps read
// the source equirect, above kSharpAlpha.y the prefiltered chain, whose levels 0 and 1 (128^2
// and 64^2 faces) blur more than such lobes (kSharpAlpha: lobe_fades.glsl). PBR_NO_SHARP_LOBE:
// the renderer's variant for a material whose lobes are wider than kSharpAlpha.y at every view
// but the rim's (renderer.cpp), where the equirect reads' weight is 0: llvmpipe ran them
// masked, 9-10% of the red_plastic 720p frame's CPU time.
const float kFootprintScale = 2.187f;
const float kPixelFootprint = 8.0f / (kFootprintScale * kFootprintScale);
// The source equirect averaged over a round footprint `width` radians across about d, through
// the equirect's own mips (textureGrad with the mapping's analytic Jacobian, so the u seam and
// the rows' shrinking azimuth are handled): the map the tracer reads, without the cube's
// resampling and the mirror level's halved resolution.
// e: the direction in the map's frame (envDirection).
vec3 equirectFootprintRadianceAt(vec3 e, float width) {
    vec3 t1 =
        normalize(abs(e.y) < 0.999f ? cross(e, vec3(0.0f, 1.0f, 0.0f)) : vec3(1.0f, 0.0f, 0.0f));
    vec3 t2 = cross(e, t1);
    float rxz2 = max(e.x * e.x + e.z * e.z, 1e-6f);
    // d(phi) = (-z dx + x dz) / (x^2 + z^2), d(theta) = -dy / sqrt(x^2 + z^2)  (equirect.glsl).
    vec2 g1 = vec2((-e.z * t1.x + e.x * t1.z) / (TWO_PI * rxz2), -t1.y / (PI * sqrt(rxz2)));
    vec2 g2 = vec2((-e.z * t2.x + e.x * t2.z) / (TWO_PI * rxz2), -t2.y / (PI * sqrt(rxz2)));
    return textureGrad(uEquirect, equirectUvFromDirection(e), g1 * width, g2 * width).rgb;
}
vec3 equirectFootprintRadiance(vec3 d, float width) {
    return equirectFootprintRadianceAt(envDirection(d), width);
}
vec3 diffuseIrradiance(vec3 n) { return textureLod(uIrradiance, envDirection(n), 0.0f).rgb; }

// The baked moments at a normal [6], in colour: E0, E_F and the dot products of M0 and M_F with
// the view (moment, horizonMoment) and of M0 with the normal (normalMoment). The maps hold
// luminance; each colour takes its share of E0's luminance, exact for an environment of one
// colour (E_F in colour measured no better: irradiance.frag). |d.M| <= E for any unit d
// (the same luminance in both), so the shares stay within [-1, 1] times E.
struct DiffuseMoments {
    vec3 irradiance, horizon, moment, horizonMoment, normalMoment;
};
DiffuseMoments readDiffuseMoments(vec3 N, vec3 V) {
    vec3 n = envDirection(N), v = envDirection(V);
    DiffuseMoments m;
    m.irradiance = textureLod(uIrradiance, n, 0.0f).rgb;
    vec4 m0 = textureLod(uIrradianceMoment, n, 0.0f);
    vec3 mF = textureLod(uHorizonMoment, n, 0.0f).xyz;
    vec3 share = m.irradiance / max(luminance(m.irradiance), 1e-8f);
    m.horizon = share * m0.w;
    m.moment = share * dot(v, m0.xyz);
    m.normalMoment = share * dot(n, m0.xyz);
    m.horizonMoment = share * dot(v, mF);
    return m;
}

// Burley's diffuse lobe against the environment, per unit albedo [6]: the moment sum (the
// second moment takes the uniform environment's shape), scaled by lutAlbedo over the same sum
// for a uniform environment, so that the furnace gives the LUT's albedo exactly.
vec3 burleyDiffuseRadiance(DiffuseMoments m, float NoV, float perceptualRoughness,
                           float lutAlbedo) {
    BurleyMomentWeights w = burleyMomentWeights(NoV, perceptualRoughness);
    vec3 sum = w.irradiance * m.irradiance + w.horizon * m.horizon + w.moment * m.moment +
               w.horizonMoment * m.horizonMoment +
               w.horizonSecond * horizonSecondShape(NoV) * m.horizon;
    return max(sum, vec3(0.0f)) * (lutAlbedo / burleyMomentAlbedo(w, NoV));
}

// The HK subsurface lobe per unit albedo: its NoL profile as 1 + g NoL (subsurfaceProfileSlope),
// normalised to the LUT albedo as burleyDiffuseRadiance.
vec3 subsurfaceDiffuseRadiance(DiffuseMoments m, float NoV, float perceptualRoughness,
                               float lutAlbedo) {
    float g = subsurfaceProfileSlope(NoV, perceptualRoughness);
    return max(m.irradiance + g * m.normalMoment, vec3(0.0f)) *
           (lutAlbedo / (1.0f + (2.0f / 3.0f) * g));
}

// The sheen lobe (evalSheen, (1 - LoH)^5 NoL) per unit albedo: three prefiltered reads along the
// far horizon (sheenReads, shared/diffuse_moments.glsl, fitted to the lobe alone). The one read
// it replaces, a GGX lobe of roughness 0.52 - 1.96 (|c| - 0.867) about 0.75 c_n N + c_t T for the
// NoL-weighted centroid c (c_n, c_t), left velvet 2-4% dark on every studio NoV ring below 0.9:
// a round lobe cannot hold the crescent, and its mass below the horizon reads light the sheen
// never sees. Brute force (1024 directions of the hemisphere per pixel, weighted by the lobe, at
// level 1) gave relMAE studio/outdoor 0.0151/0.0105, what any read of the sheen can reach; the
// one read 0.0360/0.0217, two reads at +-azimuth (the same fit) 0.0276/0.0173, the three here
// 0.0250/0.0152 (furnace 0.0021 in every case: the chain's uniform environment gives 1). With
// the 8192-spp references; the sheen alone (baseColor 0, sheenTint 0, specular 0, which keeps
// Schlick's grazing part B) against a 4096-spp trace 0.2544 -> 0.1494; velvet under sunset, which
// no fit saw, against a 4096-spp trace 0.0257 -> 0.0175. Only velvet has sheen (PBR_NO_SHEEN
// drops this for every other preset); its 720p frame pays +2-13% CPU for the two extra reads
// (bench raster against the parent's shaders, three runs).
vec3 sheenRadiance(vec3 N, vec3 T, vec3 V, float NoV) {
    SheenReads s = sheenReads(NoV);
    vec3 away = -towardView(N, T, V, NoV);
    vec3 centre = cos(s.elevation) * away + sin(s.elevation) * N;
    vec3 along = cos(s.elevation) * cos(s.azimuth) * away + sin(s.elevation) * N;
    vec3 across = cos(s.elevation) * sin(s.azimuth) * cross(N, away);
    vec3 sides = prefilteredRadiance(along + across, s.roughness) +
                 prefilteredRadiance(along - across, s.roughness);
    return mix(0.5f * sides, prefilteredRadiance(centre, s.roughness), s.centreWeight);
}

// Texture coordinates of the LUTs' layout (lut_integrands.glsl): NoV at texel centres, rows at
// y = j / (N - 1), so y = 0 and 1 land on the first and last row's centres.
vec2 lutCoord(float NoV, float y) {
    float n = float(textureSize(uDfgLut, 0).y);
    return vec2(NoV, (saturate(y) * (n - 1.0f) + 0.5f) / n);
}

// The horizon cuts the grazing part of a lobe about R off, so the lobe's mass lies nearer N
// than R: at perceptual roughness 0.35 and NoV 0.1 (R 84.3 degrees from N) the F0 A part's
// NoL-weighted mean direction is 60 degrees from N and the B part's 76.5 (quadrature of the
// shared GGX; at 0.15, 77.2 and 81.5). The axis is moved toward N by the shift of the mean of a
// Gaussian in angle, deviation sigma = kHorizonShiftScale alpha, about R and cut at the horizon:
// sigma phi(z) / Phi(z), z = (pi / 2 - theta_R) / sigma (the inverse Mills ratio; Phi as the
// logistic 1 / (1 + exp(-1.702 z)), within 0.01 of the normal's). It changes only the views
// within a few sigma of grazing. Table relMAE studio/outdoor by kHorizonShiftScale (0: none):
// rough_aluminium 0.154/0.089 at 0, 0.142/0.076 at 1.1, 0.141/0.068 at 1.25, 0.145/0.057 at
// 1.4, 0.162/0.042 at 1.7, 0.189/0.060 at 2; car_paint 0.134/0.055, 0.130/0.053, 0.128/0.053,
// 0.126/0.052, 0.122/0.052, 0.120/0.052; skin 0.032/0.021, 0.033/0.021, 0.034/0.022,
// 0.035/0.022, 0.038/0.022, 0.041/0.023; red_plastic 0.047/0.027, 0.047/0.025, 0.047/0.025,
// 0.047/0.025, 0.049/0.028, 0.052/0.031; table total 1.8433, 1.8060, 1.7933, 1.7828, 1.7843,
// 1.8370. 1.25 raises no cell by more than 0.002 (skin studio +0.0018).
const float kHorizonShiftScale = 1.25f;
vec3 horizonShiftedAxis(vec3 N, vec3 R, float alpha) {
    float sigma = max(kHorizonShiftScale * alpha, 1e-4f);
    float cosR = clamp(dot(N, R), -1.0f, 1.0f);
    float theta = acos(cosR);
    float z = (0.5f * PI - theta) / sigma;
    float density = 0.39894228f * exp(-0.5f * z * z);  // the unit normal's, 1 / sqrt(2 pi)
    float above = 1.0f / (1.0f + exp(-1.702f * z));  // Phi(z): the share above the horizon
    float shift = min(sigma * density / max(above, 1e-4f), theta);
    vec3 u = R - N * cosR;
    float len2 = dot(u, u);
    if (len2 <= 1e-10f || shift <= 0.0f) return R;
    return cos(theta - shift) * N + sin(theta - shift) * (u * inversesqrt(len2));
}

// The GGX lobe reflected about the normal distribution, seen in L ([3],
// dOmega_h / dOmega_o = 1 / (4 |VoH|)): slopes along the plane of incidence map to L angles
// 2 dx, slopes across it to 2 NoV dy, so the lobe in L is an ellipse, NoV times narrower across
// the plane of incidence; the V = N prefilter is round, and its peak NoV times too low at a small
// bright light. With slope covariance diag(alphaX^2, alphaY^2) in (T, B) (anisotropic GGX),
// the L-lobe's covariance C = J S J^T, J = diag(1, NoV) in (in-plane, across). It is read as the
// prefiltered level of C's minor axis, at taps along the major axis whose spread adds the rest
// of the major variance (kLobeTapSpread: against the tracer on studio, 0.2/0.45/0.6/1.0 gave
// brushed_steel + copper + polished_gold relMAE sums 1.23/0.87/0.81/1.68 at 128 spp).
// dRdx, dRdy: R's change over the fragment (dFdx, dFdy), whose box footprint joins C.
const float kLobeTapSpread = 0.6f;
// The trilinear read between prefiltered levels k and k + 1 blends their lobes by the fraction
// f of lod, a mix whose shape matches the lobe between them differently in each interval: the
// levels' alphas (k / 5)^4 are 0.0016, 0.026, 0.13, 0.41, so level 2 is 16x wider than level 1
// and a linear f lets it blur a polished lobe's lights (polished_gold, alpha 0.0225, minor alpha
// in [1, 2)), while in [3, 4) the sharper level 3 keeps too much of a rough lobe's peak. f is
// read as f + b f (1 - f), b by interval: (lod < 2, [2, 3), >= 3). Table relMAE studio/outdoor
// (from total 1.5681: polished_gold 0.1323/0.0665, copper 0.1975/0.0476, red_plastic
// 0.0433/0.0247, rough_aluminium 0.1228/0.0684, car_paint 0.1276/0.0525). First as f^p, the
// same p in every interval: 0.6 1.6929 (from 1.5766), 0.8 1.5990, 1.25 1.6020, 1.6 1.6795; p by
// interval: (1.25, 1, 1) 1.5322, gold 0.1068/0.0562; (1.5, 1, 1) 1.5067, gold 0.0871/0.0502;
// (1.75, 1, 0.8) 1.4828, gold 0.0733/0.0477; (2, 1, 0.8) 1.4866; (2.25, 1, 0.8) 1.5008; (3, 1,
// 0.8) 1.5524; (1.5, 1, 0.8) 1.4989, rough_aluminium 0.1191/0.0680, car_paint 0.1247/0.0518;
// (2, 1, 0.6) 1.4934, rough_aluminium 0.1256/0.0699; [2, 3) at (2, p, 0.8): 0.8 1.4918 (1.5
// first), copper 0.1891/0.0519, red_plastic 0.0427/0.0260; 0.9 1.4786, copper outdoor 0.0488;
// 0.95 1.4817; 1.1 1.5004, copper 0.2065/0.0497; (1.75, 0.95, 0.8) 1.4779. The pow cost the
// red_plastic 720p frame 1.0-1.4% of CPU (3 runs), so the same bend as a quadratic: b (-0.6,
// 0.07, 0.3) 1.4915, (-0.8, 0.07, 0.3) 1.4800, (-0.9, 0.07, 0.3) 1.4797, gold 0.0721/0.0473,
// (-1, 0.07, 0.3) 1.4849, (-0.8, 0, 0.3) 1.4849, (-0.8, 0.07, 0.4) 1.4821, (-0.9, 0.07, 0.2)
// 1.4790, rough_aluminium 0.1194/0.0682, (-0.9, 0.12, 0.3) 1.4769, copper 0.1924/0.0483,
// red_plastic 0.0427/0.0247; (-0.9, 0.12, 0.2) 1.4763, no cell up by more than 0.001.
// Re-scanned in [2, 3) with the taps' lod spread and the across offset 0.25 below (red_plastic
// studio from 0.0365 at 0.12): .y -0.6 0.0454 (copper studio 0.2269), -0.3 0.0402 (copper
// 0.1944), 0.25 0.0362 (copper studio/outdoor 0.1671/0.0492), 0.4 0.0371 (0.1775/0.0532).
const vec3 kLevelBlendBend = vec3(-0.9f, 0.25f, 0.2f);
// What the isotropic lobe's error is (copper studio, relMAE 0.1924, 0.115 of it on the NoV
// 0.6-0.8 rings of the key light's highlight; `pbr_reference rings`, and the signed difference
// of raster and reference around the highlight): the raster's highlight is 15-40% too bright at
// its peak, 20-50% too dark on a ring around it, and its skirt toward the rim is 0.3-0.6x the
// reference's. The lobe's axis and its stretch are right: the stretch switched off (one round
// read at the minor alpha) 0.3173, the taps across the plane of incidence instead of along it
// 0.3734, the horizon shift is 0 there (z > 6 deviations), the blend's bend switched off 0.1975.
// What is wrong is the shape of the read: a 0.063 lobe (copper's minor alpha at NoV 0.7) is a
// trilinear mix of levels 2 and 3 (alpha 0.026 and 0.13, 5x apart), a sharp peak over a wide
// skirt with the middle missing, and the taps spread it along the major axis only. Measured
// ceilings (copper / polished_gold studio, experiments, not shipped): the same ellipse read by
// 128 equirect taps (GGX-distributed radii x 16 azimuths, each at its share's footprint) 0.100 /
// 0.044, i.e. half of copper's error is this two-level read; 256 visible-normal samples of the
// shared GGX (the tracer's lobe, exact, not the small-slope ellipse) 0.049 / 0.024, the rest
// (the ellipse model; its rim, NoV < 0.3, stays 0.5-0.67x dark with the 128 taps and is 1.07-1.22x
// with the exact lobe). What the frame's budget allows is to fill part of the middle with the
// taps it already makes: inside an interval of levels, by b 4 f (1 - f) (f the minor alpha's lod
// fraction, so that the change is 0 at every level and the image stays continuous), the taps
// move off the major axis by +-kAcrossBump 2 minorAlpha in turn (the sharper level then widens
// across as well; the last tap of an odd count stays on the axis, so their mean is R), and
// their spread grows by kTapSpreadBump. Both by interval (lod < 2, [2, 3), >= 3), as the bend.
// Relative MAE (copper, red_plastic, car_paint, polished_gold, rough_aluminium studio/outdoor;
// sum of the 10 cells from 0.7916): across b (0, 0.2, 0) 0.7790 (copper 0.1791/0.0485,
// car_paint outdoor 0.0531), (0, 0.3, 0) 0.7798 (copper 0.1759/0.0499), (0, 0.4, 0) 0.8011,
// (0.2, 0, 0) 0.7912, (0, 0, 0.2) 0.7971 (rough_aluminium 0.1235/0.0695); a constant offset
// over the interval instead of the bump, 0.15: copper 0.1840/0.0482, car_paint outdoor 0.0527;
// spread b at across (0, 0.15, 0): (0, 0, 0) 0.7832, (0.07, 0, 0) 0.7776, (0.1, 0, 0) 0.7769,
// (0.15, 0, 0) 0.7786, (0.2, 0, 0) 0.7840 (polished_gold 0.0746/0.0466), (0, 0, +-0.1)
// 0.7904/0.7896 (rough_aluminium 0.1302/0.0648, 0.1180/0.0758), (0.1, -0.05, 0) at across 0.2
// 0.7800; across (0.1, 0.15, 0) 0.7772, (0, 0.2, 0) with spread (0.1, 0, 0) 0.7725 (car_paint
// outdoor +0.0010). Reading the two levels at separate integer lods with the wider one's taps
// 1.5x / 2x as spread: copper 0.1853 / 0.1854 (two cube reads per tap); a core of equirect taps
// under a level-(k + 1) skirt weighted to GGX's tail: 0.23-0.36; a lod and blend weight from the
// lobe's area (alpha^2-linear between the levels): 0.19-0.35. As set (the whole table, from
// total 1.4763): copper 0.1924/0.0483 -> 0.1834/0.0478 (0.1753/0.0485 with the metals' offset
// below), polished_gold 0.0721/0.0473 -> 0.0687/0.0451, red_plastic 0.0427/0.0247 ->
// 0.0416/0.0255, car_paint 0.1244/0.0521 -> 0.1246/0.0527, every other cell within 0.0001,
// furnace unchanged; total 1.4617 (1.4543 with the metals' offset). Cost: the red_plastic
// 1280x720 frame's CPU time against main's shaders in one process (bench raster --frames-only
// --sphere-only --baseline-shaders), 6 runs of 30 frames, ratio 0.994-1.010, median 1.003
// (identical shaders measured 0.980-1.026 the same way); copper's frame (its metal variant,
// 58-73 ms of CPU at load 6-7) against red_plastic's in the same process 1.002/1.021/1.025
// before, 1.026/1.009/0.995 after (3 runs each). Two rows of
// taps (each tap read at +-offset, twice the reads) measured copper 0.1625/0.0480 at across
// 0.25, but the copper frame already costs 1-3% more CPU than red_plastic's (its sharp taps on
// the rim, more taps), so no metal variant has reads to spare for it.
const vec3 kTapSpreadBump = vec3(0.1f, 0.0f, 0.0f);
// Metals had taken a wider offset than the rest (0.25 against 0.15; the only metal preset in
// [2, 3) is copper: across .y 0.15/0.2/0.25/0.3/0.35 copper studio/outdoor 0.1834/0.0478,
// 0.1786/0.0480, 0.1753/0.0485, 0.1754/0.0494, 0.1793/0.0508, furnace 0.0008 throughout), held
// at 0.15 by red_plastic's and car_paint's outdoor cells. With the taps' lod spread
// (kTapLodSpread) every material takes 0.25: .y 0.05/0.15/0.25/0.35/0.45 red_plastic
// studio/outdoor 0.0387/0.0245, 0.0377/0.0245, 0.0365/0.0248, 0.0363/0.0255, 0.0409/0.0270
// (car_paint outdoor +0.0013 at 0.35, +0.0036 at 0.45).
const vec3 kAcrossBump = vec3(0.0f, 0.25f, 0.0f);
// The taps' lods spread about the bent lod inside [2, 3): tap i at x_i in [-1, 1] along the
// major axis reads lod + kTapLodSpread 4 f (1 - f) (x_i^2 - mean x^2), so the central taps
// read more of the sharp level and the outer ones more of the wide level, with the mean mix
// (and the furnace) unchanged; |x^2 - mean x^2| <= 2/3 keeps every tap inside the interval
// while kTapLodSpread <= 3/8.
// It puts the two-level read's sharp peak where the lobe's core is and its skirt where its
// tail is. red_plastic studio/outdoor, copper studio/outdoor by kTapLodSpread (across 0.15,
// from 0.0416/0.0255, 0.1753/0.0485): -0.6 (outer taps sharper) 0.0536/0.0293, 0.2251/0.0575;
// -0.3 0.0468/0.0271, 0.1983/0.0523; 0.3 0.0397/0.0245, 0.1682/0.0467; 0.6 0.0405/0.0244,
// 0.1834/0.0472 (car_paint studio +0.0030); 1 0.0444/0.0258, 0.2113/0.0505; with
// irradianceSize 32 (red_plastic studio from 0.0396): 0.2 0.0381, 0.3 0.0377, 0.4 0.0376
// (copper 0.1673/0.0471, 0.1682/0.0467, 0.1711/0.0466). In the other intervals, +-0.3:
// below 2 polished_gold studio +0.0013 / +0.0084, from 3 rough_aluminium outdoor +0.0012 /
// studio +0.0148, so they keep one lod.
const float kTapLodSpread = 0.3f;
const int kMaxLobeTaps = 8;
const float kLevelTaps = 5.0f;
// lean: the lobe's axis is normalize(mix(N, R, lean)) (specularLean; 1 reads about R).
vec3 reflectedLobeRadiance(vec3 N, vec3 T, vec3 B, vec3 V, float NoV, float alphaX, float alphaY,
                           vec3 dRdx, vec3 dRdy, float lean) {
    vec3 R = normalize(mix(N, reflect(-V, N), lean));
    R = horizonShiftedAxis(N, R, sqrt(alphaX * alphaY));
    vec3 along = towardView(N, T, V, NoV);
    vec3 across = cross(N, along);
    vec2 a = vec2(dot(along, T), dot(along, B));
    vec2 c = vec2(dot(across, T), dot(across, B));
    vec2 s2 = vec2(alphaX * alphaX, alphaY * alphaY);
    float cdd = dot(a * a, s2);
    // The small-slope picture fails for wide lobes (horizon, off-specular peak): against the
    // tracer, rough_aluminium (alpha 0.36) lost accuracy with the full NoV, so the narrowing
    // fades out between perceptual roughness 0.3 and 0.9. Measured on the exact sphere with
    // the major axis below (table total of the 36 cells; the fade 0.3-0.5 had been chosen
    // while that axis was rounding noise for isotropic lobes): 0.3-0.5 2.1601, 0.4-0.6
    // 2.1204, 0.3-0.7 2.0849, 0.4-0.8 2.0643, 0.2-0.9 2.0683, 0.35-0.9 2.0655, 0.4-1 2.0825,
    // 0.3-1 2.0669, 0.5-0.9 2.1014 (rough_aluminium studio 0.212 over its budget), no fade
    // 2.2021; 0.3-0.9 2.0616: rough_aluminium studio/outdoor 0.194/0.141 -> 0.165/0.118,
    // car_paint 0.140/0.070 -> 0.134/0.055, brushed_steel 0.396/0.090 -> 0.391/0.085, skin
    // 0.040/0.027 -> 0.035/0.021, red_plastic 0.048/0.031 -> 0.047/0.027 against 0.3-0.5.
    float q = mix(NoV, 1.0f,
                  smoothstep(kNarrowingFade.x, kNarrowingFade.y, sqrt(sqrt(alphaX * alphaY))));
    float cpp = dot(c * c, s2) * q * q;
    float cdp = dot(a * c, s2) * q;
    // The pixel's footprint: the tracer box-filters each pixel, so R sweeps dRdx, dRdy over it;
    // a box of width |d| has variance |d|^2 / 12 in L, i.e. |d|^2 / 24 in alpha^2 units of the
    // half-angle slopes (alpha^2 = 2 slope variance, L = 2 slope).
    vec3 inPlane0 = normalize(cross(across, R));
    vec2 px = vec2(dot(dRdx, inPlane0), dot(dRdx, across));
    vec2 py = vec2(dot(dRdy, inPlane0), dot(dRdy, across));
    cdd += kPixelFootprint * (px.x * px.x + py.x * py.x) / 24.0f;
    cpp += kPixelFootprint * (px.y * px.y + py.y * py.y) / 24.0f;
    cdp += kPixelFootprint * (px.x * px.y + py.x * py.y) / 24.0f;
    float halfTrace = 0.5f * (cdd + cpp);
    float root = sqrt(max(halfTrace * halfTrace - (cdd * cpp - cdp * cdp), 0.0f));
    float major = halfTrace + root, minor = max(halfTrace - root, 0.0f);
    // Major eigenvector in (in-plane, across) coordinates, from the row of C - major I that
    // does not cancel: (major - cpp, cdp) when cdd >= cpp, else (cdp, major - cdd). The
    // other row, (cdp, major - cdd) whatever the order, is two rounding residues for an
    // isotropic lobe (cdp ~ 0, major ~ cdd), so its taps went along a random axis unless the
    // pixel's footprint made cdp large enough; the mesh's normal noise did, the exact sphere
    // does not (relMAE studio/outdoor: car_paint 0.171/0.080 -> 0.139/0.074, copper
    // 0.190/0.050 -> 0.213/0.051, red_plastic 0.046/0.032 -> 0.048/0.031, polished_gold
    // 0.1313 -> 0.1321 studio; the other cells within 0.0001).
    vec2 e = cdd >= cpp ? vec2(major - cpp, cdp) : vec2(cdp, major - cdd);
    float eLen2 = dot(e, e);
    e = eLen2 > 1e-20f ? e * inversesqrt(eLen2)
                       : (cdd >= cpp ? vec2(1.0f, 0.0f) : vec2(0.0f, 1.0f));
    vec3 inPlane = normalize(cross(across, R));
    vec3 axis = e.x * inPlane + e.y * across;
    float minorAlpha = sqrt(minor);
    float minorLod = prefilteredLod(sqrt(minorAlpha));
    // Scaled by the material's share of the minor variance: where the pixel's footprint is most
    // of the lobe (chrome, glass at one sample per pixel) its box is not GGX's shape to fill
    // (relMAE of `pbrview render` 128x128 without supersampling: chrome studio/outdoor
    // 0.133/0.106 -> 0.152/0.125 unscaled).
    float bump = 4.0f * fract(minorLod) * (1.0f - fract(minorLod)) *
                 saturate(alphaX * alphaY * q * q / max(minor, 1e-12f));
    bool lowInterval = minorLod < 2.0f, midInterval = minorLod < 3.0f;
    float spreadBump =
        lowInterval ? kTapSpreadBump.x : (midInterval ? kTapSpreadBump.y : kTapSpreadBump.z);
    float acrossBump = lowInterval ? kAcrossBump.x : (midInterval ? kAcrossBump.y : kAcrossBump.z);
    float spread = (kLobeTapSpread + bump * spreadBump) * 2.0f *
                   sqrt(max(major - minor, 0.0f));  // L angle, radians
    // Taps evenly over [-w, w] with the variance of two taps at +-spread (w^2 (n + 1) / (3 (n -
    // 1)) = spread^2), n enough that neighbours lie within one width (2 alpha) of the sharpest
    // lobe a tap reads, so an elongated lobe over a small light is a streak, not a row of dots.
    // A prefiltered tap at minorAlpha blends the two levels about it, and the lower one (alpha_k
    // = (k / maxLod)^4) is the sharper: red_plastic's minorAlpha 0.08 at NoV 0.65 reads 35% of
    // level 2 (alpha 0.026, width 0.05 rad), which 3 taps 0.136 rad apart showed as dots on the
    // lights (n 3 from minorAlpha, 7 from level 2's alpha). Table relMAE studio/outdoor, n from
    // minorAlpha -> from the
    // lower level's alpha: red_plastic 0.0469/0.0250 -> 0.0432/0.0246, skin 0.0342/0.0215 ->
    // 0.0335/0.0214, copper 0.2126/0.0492 -> 0.1975/0.0474, rough_aluminium 0.1414/0.0677 ->
    // 0.1229/0.0683, table total 1.7933 -> 1.7498, no cell up by more than 0.0006. Against that
    // (with kGrazingFade 0.4-0.5, total 1.7486): the alpha floored at 0.5 minorAlpha 1.7496;
    // 2 taps per width instead of 1.5 1.7464 (rough_aluminium studio -0.0009, the rest <=
    // 0.0004); kMaxLobeTaps 12 1.7447 (brushed_steel studio -0.0032 only); kLobeTapSpread 0.5 /
    // 0.7 1.8181 / 1.8003; the narrowing's fade 0.2-0.9 / 0.3-0.7 1.7462 (red_plastic outdoor
    // +0.0031) / 1.7620. Cost: the taps the lower level adds are capped at kLevelTaps (the count
    // from minorAlpha keeps kMaxLobeTaps): 1280x720 red_plastic frame of `bench raster`, CPU ms,
    // the same binary with three shader sets alternated (load ~5): before 109.1/116.5/117.0,
    // uncapped 123.4/131.4/130.8 (+12%), cap 5 114.3/122.6/129.8 (+5%). Table total uncapped
    // 1.7486, cap 5 1.7513 (brushed_steel outdoor +0.0008, the rest <= 0.0001), cap 4 1.7539;
    // a global kMaxLobeTaps of 6 / 5 1.7582 / 1.7757 (brushed_steel studio 0.3946 / 0.4094).
    float t = smoothstep(kSharpAlpha.x, kSharpAlpha.y, minorAlpha);
    float lod = minorLod;
    float lodFraction = fract(lod);
    lod += lodFraction * (1.0f - lodFraction) *
           (lod < 2.0f ? kLevelBlendBend.x : (lod < 3.0f ? kLevelBlendBend.y : kLevelBlendBend.z));
    lodFraction = fract(lod);
    float levelAlpha = mix(minorAlpha, prefilterLevelAlpha(floor(lod)), t);
    float minorTaps = ceil(1.5f * spread / max(minorAlpha, 1e-4f));
    float levelTaps = min(ceil(1.5f * spread / max(levelAlpha, 1e-4f)), kLevelTaps);
    int n = int(clamp(max(minorTaps, levelTaps), 2.0f, float(kMaxLobeTaps)));
    float fn = float(n);
    // At most 1.4 (tan 5.8): a tap at |x| >= pi / 2 would wrap round to the lobe's far side
    // (only nearly one-dimensional lobes of alpha ~ 1 reach this).
    float w = min(spread * sqrt(3.0f * (fn - 1.0f) / (fn + 1.0f)), 1.4f);
    // The taps' source (t) is chosen once per fragment: one loop in the common case.
    // Tap i is along R + tan(-w + i step) axis; the tangents by the addition formula
    // tan(x + step) = (tan x + tan step) / (1 - tan x tan step): two tan() per fragment instead
    // of one per tap (-3.6% of the 720p sphere frame's CPU time on llvmpipe; the reference
    // table unchanged to 1e-4).
    float tanStep = tan(2.0f * w / (fn - 1.0f));
    // The taps in the map's frame: the rotation is linear, so R and the axis are turned once,
    // not every tap (rotateY's cos and sin per tap were 8-10% of the red_plastic 720p frame's
    // CPU time; the same directions to rounding).
    vec3 envR = envDirection(R), envAxis = envDirection(axis);
    vec3 sharp = vec3(0.0f), wide = vec3(0.0f);
#ifndef PBR_NO_SHARP_LOBE
    if (t < 1.0f) {
        float tanX = -tan(w);
        for (int i = 0; i < n; ++i) {
            sharp += equirectFootprintRadianceAt(normalize(envR + tanX * envAxis),
                                                 kFootprintScale * minorAlpha);
            tanX = (tanX + tanStep) / (1.0f - tanX * tanStep);
        }
    }
#endif
    if (t > 0.0f) {
        float tanX = -tan(w);
        vec3 offAxis = envDirection(across) * (bump * acrossBump * 2.0f * minorAlpha);
        int paired = n - (n & 1);
        float lodStep = (midInterval && !lowInterval ? kTapLodSpread : 0.0f) * 4.0f * lodFraction *
                        (1.0f - lodFraction);
        // Tap i at x = -1 + i dx; mean of x^2 over the taps (n + 1) / (3 (n - 1)).
        float dx = 2.0f / (fn - 1.0f), x = -1.0f;
        float lodCentre = lod - lodStep * (fn + 1.0f) / (3.0f * (fn - 1.0f));
        for (int i = 0; i < n; ++i) {
            wide += textureLod(uPrefiltered,
                               envR + tanX * envAxis + (i < paired ? offAxis : vec3(0.0f)),
                               lodCentre + lodStep * x * x)
                        .rgb;
            x += dx;
            tanX = (tanX + tanStep) / (1.0f - tanX * tanStep);
            offAxis = -offAxis;
        }
    }
    return mix(sharp, wide, t) / fn;
}

// A round lobe of GGX alpha about d, widened by the footprint of d over the fragment (ddx, ddy;
// the same variance convention as reflectedLobeRadiance), from the source equirect or the
// prefiltered chain as reflectedLobeRadiance chooses.
vec3 footprintLobeRadiance(vec3 d, float alpha, vec3 ddx, vec3 ddy) {
    float a = sqrt(alpha * alpha + kPixelFootprint * (dot(ddx, ddx) + dot(ddy, ddy)) / 48.0f);
    float t = smoothstep(kSharpAlpha.x, kSharpAlpha.y, a);
#ifdef PBR_NO_SHARP_LOBE
    vec3 sharp = vec3(0.0f);
#else
    vec3 sharp = t < 1.0f ? equirectFootprintRadiance(d, kFootprintScale * a) : vec3(0.0f);
#endif
    vec3 wide = t > 0.0f ? prefilteredRadiance(d, sqrt(a)) : vec3(0.0f);
    return mix(sharp, wide, t);
}

#ifdef PBR_ANISOTROPIC
// The anisotropic GGX lobe (PBR_ANISOTROPIC: the renderer's variant for alphaX != alphaY) read as
// its own distribution of reflected directions: visible normals (Heitz 2018, shared warp.glsl)
// reflected about the view, at kAnisoLobeTaps points of the VNDF's unit disk on the line through
// its centre along the stretched T axis (the lobe's long axis), at the Gauss nodes of the disk's
// chord-length marginal with their weights (kAnisoNode, anisotropicWeight; until the comment below,
// the centres of n strips of equal disk area, equally weighted), so that the taps follow the
// lobe's heavy GGX tail. Each tap reads a round lobe of the solid angle its share covers
// (Colbert & Krivanek 2007, GPU Gems 3 ch. 20, filtered importance sampling): 4 pi alpha^2 =
// kAnisoTapScale^2 w / pdf(L) (w = 1 / n for the strips), pdf(L) = G1(V) D(m) / (4 NoV), plus
// the pixel's footprint as footprintLobeRadiance. The elliptical read of reflectedLobeRadiance
// (taps evenly spread over the major axis of the small-slope covariance) made the key light of
// studio a round spot where the tracer draws a streak along T: brushed_steel relMAE
// studio/outdoor 0.3883/0.0821. Equal-area strips measured (studio/outdoor, furnace unchanged
// at 0.0057; taps n / scale): 4 / 1.2 0.399/0.083, 6 / 1 0.278/0.061, 8 / 0.9 0.246/0.057,
// 8 / 1 0.241/0.055, 8 / 1.1 0.242/0.056, 8 / 1.4 0.280/0.069, 12 / 1.2 0.208/0.053, 16 / 1.4
// 0.202/0.054; 16 taps on a 16 x 2 grid 0.197/0.042, 256 on 8 x 32 (radius x azimuth)
// 0.135/0.039, a 2 x 8 polar grid 0.380/0.093.
// Weighting each tap by G2 / G1 (the VNDF estimator's weight) measured 0.243/0.058: the split
// sum's DFG already holds the masking. kAnisoProjectedWeight re-measured with this read: 0.15
// 0.242/0.057 (furnace 0.0072), 0.5 0.241/0.054 (0.0087). Cost (1280x720 `bench raster` frame
// with the brushed_steel alphas forced into the default sphere's shaders, CPU ms, against the
// unchanged red_plastic frame in the same process): the elliptical read 93 / 82, 8 taps 109 / 82,
// 12 taps 142 / 87.
const int kAnisoLobeTaps = 8;
const float kAnisoTapScale = 1.0f;
// The line of taps is the lobe's shape only where it is long: a round lobe (copper) read on one
// line measured 0.198 -> 0.319 studio. The read mixes the elliptical one and this one by the
// elongation e = 1 - alphaY / alphaX, smoothstep(kAnisoLineFade, e) of this one, so that e -> 0
// gives the isotropic read. brushed_steel studio relMAE at anisotropic 0.05/0.2/0.4/0.6/0.8
// (e 0.045/0.18/0.36/0.54/0.72; 0.05-0.6 against 1024-spp traces of the variant, 0.8 the
// committed reference), and outdoor at 0.8: elliptical read alone 0.191/0.209/0.250/0.312/0.388,
// 0.082; the line alone 0.336/0.302/0.266/0.238/0.241, 0.055; fade 0.3-0.6 0.191/0.209/0.236/
// 0.228/0.241; 0.1-0.7 0.191/0.204/0.216/0.224/0.241; 0-0.6 0.190/0.199/0.219/0.235/0.241;
// 0-0.7 0.190/0.199/0.215/0.226/0.241, 0.055; 0-0.8 0.191/0.200/0.215/0.223/0.238, 0.054; 0-0.9
// 0.191/0.201/0.218/0.223/0.233, 0.051; 0-1 0.191/0.202/0.221/0.228/0.231, 0.049. Inside the
// fade both reads run: 0-1 put brushed_steel (line 0.81) at 178-180 ms of CPU in the frame
// measured below, against 109 for the line alone, for -0.010/-0.007; 0-0.7 keeps it at the
// line alone.
const vec2 kAnisoLineFade = vec2(0.0f, 0.7f);
// Where the line's error lies (brushed_steel, studio; the shared VNDF read by brute force in
// this function, against the committed reference): the full 2D disk, K x K taps on a polar
// grid, each reading the source equirect at its share's footprint (x 1.4), measured
// 0.213 (64 taps) / 0.115 (256) / 0.046 (1024) / 0.034 (4096): the VNDF geometry, the tangent
// frame and the split sum's DFG weight (all taps weighted 1) are right, and the error is how
// few round kernels rebuild a lobe 3.6 times longer than wide. Two errors of the line stand out
// in a 4x4-binned luminance map of raster and reference:
// - The far tail: the equal-area strips put the outermost tap at |p| 0.773 of the disk, so the
//   strip [0.64, 1] (grazing normals, L far along T) lands there; the reference's bright patch
//   near the top of the sphere (a light seen through that tail) was missing. The taps are now
//   the Gauss-Chebyshev (second kind) nodes of the disk's chord-length marginal sqrt(1 - x^2):
//   x_k = cos(k pi / (n + 1)), weights 2 / (n + 1) sin^2(k pi / (n + 1)) (Abramowitz & Stegun
//   25.4.40), reaching 0.940 with weight 0.026; each tap's footprint share is its weight:
//   4 pi alpha^2 = w_k / pdf(L). studio/outdoor 0.2411/0.0554 -> 0.2365/0.0539; node spread x
//   0.9 / 0.95 (weights sin^2) 0.261/0.057, 0.248/0.053; weights sin^1.5 / sin^2.5 at x 1:
//   0.254/0.061, 0.253/0.056; n 6 / 12 (with the sharpening below) 0.293/0.049, 0.204/0.052.
// - Across the streak: a line of round kernels gives, across it, each kernel's marginal along
//   the line: for GGX, (1 + y^2 / 2a^2)^-3/2, tails y^-3, where the lobe's cross-section at
//   its centre is (1 + y^2 / 2 sigma^2)^-2, tails y^-4 (the bivariate Student t of GGX, nu = 2):
//   1.5x too heavy at 3 sigma, 2.2x at 5. The map showed it: the rows 3-4 bins below the key
//   light's streak 2.5-3x too bright (36/17 against 14/5). Wider kernels across (each tap's
//   alpha from its chord's image) made it worse (0.251/0.050 at half the chord's spread), and 2
//   rows across per node too (8 x 2: 0.247/0.047). What helped is a lighter-tailed kernel, each
//   tap's read sharpened by the next level's, (1 + c) L(lod) - c L(lod + kAnisoSharpenLod),
//   kAnisoSharpen c (a uniform environment reads the same at both levels, so the furnace is
//   unchanged). Scan (studio/outdoor; c, lod step; a read per tap, all 8): 0.1, 0.7:
//   0.2246/0.0488; 0.1, 1.3: 0.2182/0.0453; 0.12, 0.8 / 1 / 1.2: 0.2210/0.0473, 0.2184/0.0458,
//   0.2172/0.0456; 0.15, 1:
//   0.2167/0.0460; 0.15, 2: 0.2280/0.0592; 0.18, 0.8 / 1 / 1.2: 0.2176/0.0470, 0.2161/0.0470,
//   0.2171/0.0496; 0.2, 0.7: 0.2191/0.0478; 0.3, 1: 0.2268/0.0591; 0.3, 2: 0.2715/0.1055.
//   A fifth of each tap from the source equirect's box-filtered footprint (no tails) on top of
//   it measured 0.2037/0.0484, for a third read per tap; not taken. The sharpening read costs,
//   so each pair of taps +-x_k takes one, about the pair's weighted mean direction at the mean
//   lod + kAnisoSharpenLod (the level 4x wider in alpha covers both): 0.2080/0.0432, better than
//   a read per tap, which 1280x720 frames of `bench raster --material brushed_steel
//   --sphere-only` (CPU ms against the previous shaders in the same process, 20 frames a run,
//   load 4-9) put at 167/125, 169/131 for all 8 taps, 141/112, 142/114 for the central 4 only
//   (0.2206/0.0486), 142/120, 137/116 for the central 2 (0.2274/0.0521). One read per pair:
//   128/111, 132/113, 120/106 (+13-17%; the red_plastic frame 54-58 in the same runs); per pair
//   of the central 4 / 2 taps only: 0.2161/0.0467 / 0.2266/0.0518 at 121/107, 123/104. With a
//   read per central tap (4), c, lod step 0.2, 1: 0.2201/0.0502; 0.2, 1.3: 0.2235/0.0532; 0.25,
//   1: 0.2227/0.0534; 0.25, 1.3: 0.2307/0.0597; kAnisoTapScale 0.9 / 1.1 with the new nodes:
//   0.2260/0.0517, 0.2237/0.0484 (1: 0.2206/0.0486). One read per pair (as here), c, lod step:
//   0.1, 1: 0.2143/0.0441; 0.2, 1: 0.2059/0.0458; 0.15, 0.8 / 1.3: 0.2107/0.0438, 0.2100/0.0462.
const float kAnisoSharpen = 0.15f;
const float kAnisoSharpenLod = 1.0f;
// The nodes x_k >= 0; the weights follow from them, w = 2 / (n + 1) (1 - x^2) (sin^2 = 1 - cos^2),
// and sum to 1 over the 2 x 4 taps.
const float kAnisoNode[4] = float[4](0.17365f, 0.5f, 0.76604f, 0.93969f);
// Tap i at node i / 2, on the side i & 1.
float anisotropicNode(int i) { return (i & 1) == 0 ? -kAnisoNode[i / 2] : kAnisoNode[i / 2]; }
float anisotropicWeight(float x) { return 2.0f / float(kAnisoLobeTaps + 1) * (1.0f - x * x); }
// The reflected direction (world) and round-lobe alpha of the tap at node x, weight w; alpha 0
// where it falls below the horizon.
vec4 anisotropicTap(GgxVndfFrame frame, vec2 along, float x, float w, vec3 wo, vec3 N, vec3 T,
                    vec3 B, float alphaX, float alphaY, float alphaScale2, float pixel2) {
    vec3 m = ggxVndfNormalFromDisk(frame, x * along.x, x * along.y, alphaX, alphaY);
    vec3 l = reflect(-wo, m);
    if (l.z <= 0.0f) return vec4(0.0f);
    float alpha =
        sqrt(w * alphaScale2 / max(D_GGX_Aniso(m, alphaX, alphaY), 1e-6f) + pixel2);
    return vec4(l.x * T + l.y * B + l.z * N, alpha);
}
vec3 anisotropicLobeRadiance(vec3 N, vec3 T, vec3 B, vec3 V, float alphaX, float alphaY, vec3 dRdx,
                             vec3 dRdy) {
    vec3 wo = vec3(dot(V, T), dot(V, B), max(dot(V, N), 1e-4f));
    GgxVndfFrame frame = makeGgxVndfFrame(wo, alphaX, alphaY);
    vec2 along = normalize(vec2(frame.t1.x, frame.t2.x));  // the local x axis in the disk
    float g1 = G1_SmithGGX(wo, alphaX, alphaY);
    // alpha^2 = w alphaScale2 / D(m): w / (4 pi pdf(L)) with pdf(L) = G1 D / (4 wo.z).
    float alphaScale2 = kAnisoTapScale * kAnisoTapScale * wo.z / (g1 * PI);
    float pixel2 = kPixelFootprint * (dot(dRdx, dRdx) + dot(dRdy, dRdy)) / 48.0f;
    // D <= 1 / (pi alphaX alphaY), G1 <= 1 and the outer taps' w bound every tap's alpha from
    // below: when that bound is above kSharpAlpha.y no tap reads the source equirect, and its
    // loop is skipped (a branch inside the one loop cost llvmpipe 40% of the frame: it runs both
    // sides).
    bool sharp = anisotropicWeight(kAnisoNode[3]) * alphaScale2 * PI * alphaX * alphaY + pixel2 <
                 kSharpAlpha.y * kSharpAlpha.y;
    vec3 wide = vec3(0.0f), fine = vec3(0.0f);
    float weights = 0.0f;
    // The taps by pairs +-x_k, each pair sharpened by one wider read (kAnisoSharpen).
    for (int k = 0; k < kAnisoLobeTaps / 2; ++k) {
        float x = kAnisoNode[k], w = anisotropicWeight(x);
        vec4 tapA = anisotropicTap(frame, along, -x, w, wo, N, T, B, alphaX, alphaY, alphaScale2,
                                   pixel2);
        vec4 tapB = anisotropicTap(frame, along, x, w, wo, N, T, B, alphaX, alphaY, alphaScale2,
                                   pixel2);
        // A tap below the horizon (alpha 0) has weight 0 and direction 0.
        float wA = tapA.w > 0.0f ? w : 0.0f, wB = tapB.w > 0.0f ? w : 0.0f;
        float tA = wA * smoothstep(kSharpAlpha.x, kSharpAlpha.y, tapA.w);
        float tB = wB * smoothstep(kSharpAlpha.x, kSharpAlpha.y, tapB.w);
        vec3 eA = envDirection(tapA.xyz), eB = envDirection(tapB.xyz);
        float lodA = prefilteredLod(sqrt(tapA.w)), lodB = prefilteredLod(sqrt(tapB.w));
        vec3 pair = tA * textureLod(uPrefiltered, eA, lodA).rgb +
                    tB * textureLod(uPrefiltered, eB, lodB).rgb;
        // Both below the horizon: any direction will do, its weight is 0.
        vec3 between = tA + tB > 0.0f ? tA * eA + tB * eB : envDirection(N);
        vec3 wider =
            textureLod(uPrefiltered, between, 0.5f * (lodA + lodB) + kAnisoSharpenLod).rgb;
        wide += max((1.0f + kAnisoSharpen) * pair - (kAnisoSharpen * (tA + tB)) * wider,
                    vec3(0.0f));
        weights += wA + wB;
    }
    if (sharp) {
        for (int i = 0; i < kAnisoLobeTaps; ++i) {
            float x = anisotropicNode(i), w = anisotropicWeight(x);
            vec4 tap = anisotropicTap(frame, along, x, w, wo, N, T, B, alphaX, alphaY,
                                      alphaScale2, pixel2);
            if (tap.w <= 0.0f) continue;
            float t = smoothstep(kSharpAlpha.x, kSharpAlpha.y, tap.w);
            fine += (w * (1.0f - t)) * equirectFootprintRadiance(tap.xyz, kFootprintScale * tap.w);
        }
    }
    return (wide + fine) / max(weights, 1e-6f);
}
#endif

// The clearcoat's GTR1 lobe (Burley 2012 eq. 4, D ~ 1 / (alpha^2 cos^2 + sin^2)) as GGX lobes:
// with t = tan(theta_h), 1 / (alpha^2 + t^2) = integral over a > alpha of 2 a / (a^2 + t^2)^2,
// so D_GTR1 = 2 pi c cos^2(theta_h) * integral D_GGX(a) da / a: GGX lobes spread uniformly in
// log a from alpha up (the cos^2 cuts them off toward a ~ 1). Half of a gloss-0.95 coat's light
// lies beyond 11 degrees of R, which one sharp lookup misses and one round lookup at alpha
// blurs into the peak. The log-a range is split at the midpoints between the sharp lobe
// (the source equirect) and the prefiltered levels above it (alpha_k = (k/max)^4).
// kCoatTopLogAlpha: where the log-a range ends, measured (car_paint relMAE studio/outdoor; on
// the UV mesh: 0.157/0.096 at log a = -0.7, 0.157/0.088 at -1.5, 0.164/0.083 at -2.5, one round
// lookup at alpha 0.187/0.096; on the exact sphere with the footprint constants above:
// 0.1384/0.0744 at -1.5, 0.1401/0.0699 at -2, 0.1455/0.0665 at -2.5, table totals
// 2.1629/2.1601/2.1621; at the earlier scale 2 / pixel 1, 0.1383/0.0852 at -0.7 and
// 0.1366/0.0781 at -1.2).
const float kCoatTopLogAlpha = -2.0f;
vec3 coatLobeRadiance(vec3 R, float alpha, vec3 dRdx, vec3 dRdy) {
    float logAlpha = log(alpha);
    float top = kCoatTopLogAlpha;
    float span = max(top - logAlpha, 1e-3f);
    float previous = logAlpha;  // log alpha of the last node
    float lower = logAlpha;     // where the last node's band starts
    vec3 sum = vec3(0.0f);
    // First node: the sharp lobe, one round read of the source over the lobe and the pixel's
    // mean footprint variance (kPixelFootprint (|dRdx|^2 + |dRdy|^2) / 2 / 24, as in
    // reflectedLobeRadiance).
    float sharpAlpha =
        sqrt(alpha * alpha + kPixelFootprint * (dot(dRdx, dRdx) + dot(dRdy, dRdy)) / 48.0f);
    vec3 radiancePrevious = equirectFootprintRadiance(R, kFootprintScale * sharpAlpha);
    int levels = int(uPrefilteredMaxLod + 0.5f);
    vec3 envR = envDirection(R);  // once, not per level (reflectedLobeRadiance's taps)
    for (int k = 1; k <= levels; ++k) {
        float levelAlpha = prefilterLevelAlpha(float(k));
        float node = log(levelAlpha);
        if (node <= previous + 0.5f) continue;
        float mid = min(0.5f * (previous + node), top);
        sum += radiancePrevious * max(mid - lower, 0.0f);
        lower = mid;
        if (lower >= top) break;  // the rest of the range is empty: no more reads
        previous = node;
        radiancePrevious = textureLod(uPrefiltered, envR, float(k)).rgb;
    }
    sum += radiancePrevious * max(top - lower, 0.0f);
    return sum / span;
}

// The perceptual roughness at which the isotropic DFG table gives anisotropic GGX's directional
// albedo. Anisotropic GGX (alphaX, alphaY) reflects less than isotropic GGX at their geometric
// mean (msRoughness), and how much less depends on V's azimuth phi to T. Against the shared
// single-scattering albedo (F = 1, 64k VNDF samples; brushed_steel alphas 0.232/0.065, geometric
// mean 0.122), E(NoV = 0.5) is 0.903/0.921/0.952 at phi = 0/45/90 degrees, isotropic E at the
// geometric mean 0.954 and at the rms alpha 0.919; the projected alpha along V (cos^2 alphaX^2 +
// sin^2 alphaY^2, Heitz 2014 sec. 5.2) swings too far. alpha^2 is read between the rms alpha^2
// and the projected one, kAnisoProjectedWeight of the way (brushed_steel furnace relMAE
// 0.0130/0.0101/0.0090/0.0106/0.0142 at 0/0.15/0.3/0.5/0.7; 0.0335 at the geometric mean;
// studio/outdoor 0.405/0.091 -> 0.397/0.093). Isotropic lobes give their own roughness.
const float kAnisoProjectedWeight = 0.3f;
float anisotropicAlbedoRoughness(vec3 T, vec3 B, vec3 V, float alphaX, float alphaY) {
    vec2 azimuth = vec2(dot(V, T), dot(V, B));
    float len2 = dot(azimuth, azimuth);
    vec2 c2 = len2 > 1e-8f ? azimuth * azimuth / len2 : vec2(0.5f);
    float projected2 = c2.x * alphaX * alphaX + c2.y * alphaY * alphaY;
    float rms2 = 0.5f * (alphaX * alphaX + alphaY * alphaY);
    return sqrt(sqrt(mix(rms2, projected2, kAnisoProjectedWeight)));
}

// A rough GGX lobe, cut by the horizon and masked toward it, leans from R toward N: Frostbite's
// fitted dominant direction [5, listing 22], lean = (1 - a)(sqrt(1 - a) + a) for GGX alpha a,
// faded in from perceptual roughness 0.5 (the sharper lobes, read as ellipses, lost accuracy
// with it; to 0.7 before the view weight below, now to 0.6). It is the direction of the F0 A
// part of the split sum alone: Schlick's grazing B part is read apart (grazingLobeRadiance), so
// the lean is taken the whole way.
// Earlier, with one read for both parts, the lean was weighted by (F0 A / (F0 A + B))^2 and
// taken half way (strength 1 / 0.75 / 0.5 then: rough_aluminium 0.181/0.112, 0.186/0.127,
// 0.194/0.142; rubber 0.091/0.049, 0.086/0.053, 0.085/0.065; unweighted at every roughness,
// copper 0.212/0.056 -> 0.240/0.067 and polished_gold 0.136/0.070 -> 0.166/0.078). With B
// apart (relMAE studio/outdoor, was rough_aluminium 0.165/0.118, rubber 0.064/0.059, velvet
// 0.039/0.023): unweighted strength 0.5 rubber 0.054/0.049; 0.75 0.052/0.027; 1 rough_aluminium
// 0.152/0.089, rubber 0.052/0.018, velvet 0.044/0.022; 1.25 rough_aluminium 0.149, rubber
// studio 0.061, velvet studio 0.047.
// The horizon's cut and the masking that the lean stands for grow toward grazing, and at V = N
// the lobe is symmetric about R = N: the lean is weighted by 1 - NoV^2.5 (a fit, below), with
// the fade's end at 0.6 so that the lean at grazing is the whole of Frostbite's. Of the presets
// only rough_aluminium (0.6) reads its F0 A part through this lean inside the changed range
// (skin, 0.5, has none; rubber, velvet and matte_white read it from the diffuse moments): table
// relMAE studio/outdoor, was 0.1194/0.0682 (the fade 0.5-0.7, no view weight), with the weight
// a (1 - NoV^k) at full strength: no view weight 0.1536/0.0475; a 1, k 1 / 1.5 / 2 / 2.5 / 3:
// 0.1097/0.0832, 0.1115/0.0721, 0.1142/0.0638, 0.1173/0.0579, 0.1203/0.0540; a 0.9, k 2.5
// 0.1141/0.0630; a 1.1, k 2 0.1174/0.0592; a 1.2, k 2 0.1214/0.0557; a 1.1, k 2 with
// kHorizonShiftScale 1.15 / 1.35 0.1142/0.0640, 0.1221/0.0546; kLevelBlendBend.z 0 / 0.1 / 0.3
// at a 1, k 2.5: 0.1209/0.0558, 0.1182/0.0567, 0.1183/0.0595. Under sunset, which no fit saw
// (1024-spp trace, `pbrview compare`): 0.0999 -> 0.0852. Studio and outdoor pull apart along
// every such family. A brute-force read of the lobe (1024 visible normals of the shared GGX on
// a polar grid, weighted by G2 / G1 and the parts' Fresnel weights, each read at prefiltered
// level 2; an experiment, 0.2218/0.0200 with 256) measured 0.0616/0.0123 for both parts,
// 0.0622/0.0132 for the F0 A part alone (B as here) and 0.1188/0.0689 for B alone (the old
// lean): what is left is the shape of the F0 A part's two-level read. Cheaper reads of the same
// visible normals, each at the prefiltered level of its share's solid angle (filtered importance
// sampling, as anisotropicLobeRadiance), did not come close: 8 / 16 / 32 / 64 taps 0.358/0.157,
// 0.228/0.073, 0.208/0.057, 0.165/0.039.
float specularLean(float alpha, float perceptualRoughness, float NoV) {
    float lean = (1.0f - alpha) * (sqrt(1.0f - alpha) + alpha);
    float atView = NoV * NoV * sqrt(NoV);  // NoV^2.5
    return mix(1.0f, lean, smoothstep(0.5f, 0.6f, perceptualRoughness) * (1.0f - atView));
}

// The radiance of Schlick's grazing part B = int f_GGX(F = 1) (1 - VoH)^5 NoL of a rough lobe.
// Its NoL-weighted mean direction lies 67-70 degrees from N away from V, 0.87-0.97 long, at
// every roughness from 0.5 to 1 and every NoV (quadrature of the shared GGX, height-correlated
// G: at roughness 0.9 and NoV 0.5 it is 68 degrees, R 60, the F0 A part 8), beyond R toward the
// far horizon, like the sheen (sheenRadiance): it is read there, as a prefiltered lobe
// kGrazingAngle from N (at roughness 0.45 in these scans; kGrazingRoughness below), faded in
// over kGrazingFade (below it B lies about R and keeps the GGX lobe's read). Against a 2048-spp
// trace of the B part alone (specular 0, baseColor 0, sheen 0; studio), velvet/rubber relMAE
// 1.021/1.203 with B read in the GGX lobe (2x bright at the rim); angle/roughness 62/0.45
// 0.540/0.508, 68/0.45 0.380/0.324, 74/0.35 0.495/0.451, 74/0.45 0.302/0.257, 74/0.55
// 0.282/0.299, 80/0.45 0.375/0.361; the whole table's total, 74/0.45 1.8762, 74/0.5 1.8817, the
// sheen's own read 1.9148. Fade 0.4-0.6 (table total 1.8762; 0.3-0.5 1.8792, red_plastic outdoor
// 0.027 -> 0.030; 0.2-0.5 1.8999; 0.5-0.7 1.8758, skin studio 0.032 -> 0.035). Re-measured with
// the tap count from the lower level (table total 1.7498 at 0.4-0.6): 0.4-0.5 1.7486, skin
// studio/outdoor 0.0335/0.0214 -> 0.0314/0.0223 (skin, roughness 0.5, is the only preset inside
// 0.4-0.6; 0.45-0.55 leaves its weight at 0.5 and the table unchanged).
// The read's roughness grows with the material's: a lobe of roughness 0.5 has a narrower B than
// one of 1 (skin's B alone against a 2048-spp trace (specular 0, baseColor 0), studio relMAE at
// a fixed kGrazingRoughness 0.3/0.35/0.45/0.55/0.65: 0.290/0.281/0.524/0.809/1.072, 1.46-1.59x
// bright at NoV < 0.2 and 0.73-0.85x dark at NoV 0.6-0.9 at 0.45; the whole table at a fixed
// 0.35/0.4/0.45/0.5: skin studio 0.0287/0.0298/0.0314/0.0335, rubber (0.9) 0.0300/0.0249/0.0238/
// 0.0262, velvet (1) 0.0407/0.0393/0.0381/0.0371). So it is linear in the material's roughness,
// kGrazingRoughness.x at 0.5 (and below, inside kGrazingFade) to .y at 1. Table relMAE studio/
// outdoor (was total 1.5766, skin 0.0314/0.0223, rubber 0.0238/0.0183, velvet 0.0381/0.0212) by
// (x, y): (0.25, 0.45) 1.5733, (0.25, 0.5) 1.5724, (0.28, 0.45) 1.5708, (0.3, 0.45) 1.5699, skin
// 0.0285/0.0186; (0.3, 0.5) 1.5700, rubber 0.0241/0.0186, velvet 0.0371/0.0215; (0.3, 0.55)
// 1.5743, rubber 0.0262/0.0211; (0.32, 0.45) 1.5697, skin 0.0285/0.0184; (0.35, 0.45) 1.5708;
// (0.35, 0.55) 1.5766; (0.3, 0.475) 1.5694: skin 0.0285/0.0186, rubber 0.0237/0.0180, velvet
// 0.0376/0.0214, no cell up by more than 0.0002 (rough_aluminium outdoor).
// The chain's uniform environment gives 1: the furnace is unchanged.
const float kGrazingAngle = 1.2915f;  // 74 degrees
const vec2 kGrazingRoughness = vec2(0.3f, 0.475f);
vec3 grazingLobeRadiance(vec3 N, vec3 T, vec3 V, float NoV, float perceptualRoughness,
                         vec3 lobe) {
    float w = smoothstep(kGrazingFade.x, kGrazingFade.y, perceptualRoughness);
    if (w <= 0.0f) return lobe;
    vec3 toward = towardView(N, T, V, NoV);
    vec3 d = cos(kGrazingAngle) * N - sin(kGrazingAngle) * toward;
    float roughness = mix(kGrazingRoughness.x, kGrazingRoughness.y,
                          saturate(2.0f * perceptualRoughness - 1.0f));
    return mix(lobe, prefilteredRadiance(d, roughness), w);
}

// The F0 A part of the roughest GGX lobes, int f_GGX(F = 1) (1 - (1 - VoH)^5) NoL, is near
// diffuse and wider than a cosine: its NoL-weighted mean direction is 0.57-0.67 long (a cosine
// lobe's is 2/3, the widest lobe of the prefiltered chain), within 17 degrees of N (quadrature of
// the shared GGX: at roughness 0.9 and NoV 0.5 (0.629 n, -0.087 t), t the unit tangent toward
// V; at roughness 1 (0.611 n, 0.005 t)). It is read as the lobe (a + b (1 - NoL)^5 + c (t.l))
// NoL, whose zeroth and first moments are those, through the diffuse moments [6]: with
// int NoL = pi, int NoL (1 - NoL)^5 = pi / 21, their n-moments 2 pi / 3 and pi / 84 and int NoL
// (t.l)^2 = pi / 4, per pi and unit albedo (12 m_n - 3) / 5 E0 + (168 - 252 m_n) / 5 E_F +
// 4 m_t t.M0 (1 under a uniform environment). m_n is a fit over roughness 0.8-1 and NoV
// (0.557 + 0.26 (1 - roughness) + 0.0775 NoV, within 0.01 of the quadrature); m_t's fit would
// be -0.8 (1 - roughness), and the read takes kRoughLobeTangent times it, leaning as the sheen's
// read does past its centroid (rubber relMAE studio/outdoor with m_t = -k (1 - roughness), k 0.6
// / 0.8 / 1.0 / 1.2 / 1.4 / 1.7: 0.031/0.023, 0.027/0.021, 0.024/0.019, 0.024/0.018,
// 0.028/0.018, 0.035/0.018; 0.046/0.030 without the t term). Faded in over kRoughLobeFade
// (0.8-1: rubber 0.034/0.019; 0.9-1 leaves it at 0.050/0.017); velvet 0.043/0.022 ->
// 0.038/0.021, matte_white studio 0.011 -> 0.010. Metals read no moments and keep the
// prefiltered lobe.
const float kRoughLobeTangent = 1.5f;
vec3 roughLobeRadiance(DiffuseMoments m, float NoV, float perceptualRoughness) {
    float smoothness = 1.0f - perceptualRoughness;
    float mn = 0.557f + 0.26f * smoothness + 0.0775f * NoV;
    float mt = -0.8f * kRoughLobeTangent * smoothness;
    vec3 tangentMoment =
        (m.moment - NoV * m.normalMoment) * inversesqrt(max(1.0f - NoV * NoV, 1e-6f));
    return max(((12.0f * mn - 3.0f) / 5.0f) * m.irradiance +
                   ((168.0f - 252.0f * mn) / 5.0f) * m.horizon + 4.0f * mt * tangentMoment,
               vec3(0.0f));
}

#ifdef PBR_REFINE
#include "refined_specular.glsl"
#endif

// N, T, B: world-space shading frame (T along alphaX); V: unit direction toward the eye;
// clearcoatGloss: the material's, the coat LUT's y axis.
vec3 shadeIbl(BsdfParams p, vec3 N, vec3 T, vec3 B, vec3 V, float clearcoatGloss) {
    float NoV = clamp(dot(N, V), 1e-4f, 1.0f);
    if (p.model == MATERIAL_MODEL_LAMBERT) return p.diffuseColor * diffuseIrradiance(N);

    vec3 R = reflect(-V, N);
    // PBR_ISOTROPIC: the renderer's variant for alphaX == alphaY with msRoughness the perceptual
    // roughness (to 1e-6, a 3e-5 texel shift in the LUT's rows): one LUT read serves the specular
    // and the diffuse albedos, and the anisotropic roughness (a select: both sides ran) is gone.
#ifdef PBR_ISOTROPIC
    float albedoRoughness = p.msRoughness;
#else
    float albedoRoughness = p.alphaX == p.alphaY
                                ? p.msRoughness
                                : anisotropicAlbedoRoughness(T, B, V, p.alphaX, p.alphaY);
#endif
    vec4 dfg = texture(uDfgLut, lutCoord(NoV, albedoRoughness));
    // x: sheen albedo (the same in every row), w: the Burley albedo's Fw-weighted part.
    vec4 coatLut = texture(uCoatLut, lutCoord(NoV, p.perceptualRoughness));

    // Diffuse: Burley's and the HK lobe from the moments [6]; sheen as its albedo x three
    // prefiltered reads along the far horizon.
#ifdef PBR_ISOTROPIC
    vec4 dfgDiffuse = dfg;
#else
    vec4 dfgDiffuse = texture(uDfgLut, lutCoord(NoV, p.perceptualRoughness));
#endif
    // The near-diffuse lobes under a clearcoat: Burley/HK diffuse, sheen and multiple scattering.
    // Metals have no diffuse lobe: PBR_NO_DIFFUSE (surface_shading.glsl) makes this test a
    // constant and drops the three moment reads.
    vec3 broad = vec3(0.0f);
    DiffuseMoments moments;
    if (maxComponent(p.diffuseColor) > 0.0f) {
        moments = readDiffuseMoments(N, V);
        vec3 diffuse = burleyDiffuseRadiance(moments, NoV, p.perceptualRoughness, dfgDiffuse.z);
        if (p.subsurface > 0.0f)
            diffuse = mix(
                diffuse,
                subsurfaceDiffuseRadiance(moments, NoV, p.perceptualRoughness, dfgDiffuse.w),
                p.subsurface);
        broad = p.diffuseColor * diffuse;
    }
    if (maxComponent(p.sheenColor) > 0.0f)
        broad += p.sheenColor * coatLut.x * sheenRadiance(N, T, V, NoV);

    // GGX specular [1] and its multiple-scattering lobe [2].
    vec3 dRdx = dFdx(R), dRdy = dFdy(R);
    // The GGX lobe's radiance, also the transmissive dielectric's reflection (same alphas).
#ifdef PBR_ANISOTROPIC
    float lineWeight = smoothstep(kAnisoLineFade.x, kAnisoLineFade.y,
                                  1.0f - min(p.alphaX, p.alphaY) / max(p.alphaX, p.alphaY));
    vec3 lobe = vec3(0.0f);
    if (lineWeight < 1.0f) {
        float lean = specularLean(sqrt(p.alphaX * p.alphaY), p.perceptualRoughness, NoV);
        lobe = (1.0f - lineWeight) *
               reflectedLobeRadiance(N, T, B, V, NoV, p.alphaX, p.alphaY, dRdx, dRdy, lean);
    }
    if (lineWeight > 0.0f)
        lobe += lineWeight * anisotropicLobeRadiance(N, T, B, V, p.alphaX, p.alphaY, dRdx, dRdy);
#else
    float lean = specularLean(sqrt(p.alphaX * p.alphaY), p.perceptualRoughness, NoV);
    vec3 lobe = reflectedLobeRadiance(N, T, B, V, NoV, p.alphaX, p.alphaY, dRdx, dRdy, lean);
#endif
    // Schlick's grazing part B lies beyond R toward the far horizon on rough lobes.
    // PBR_NO_GRAZING_LOBE, PBR_NO_ROUGH_LOBE: the renderer's variants for a roughness at or
    // below the fade's start (lobe_fades.glsl), where the weight is 0.
#ifdef PBR_NO_GRAZING_LOBE
    vec3 grazing = lobe;
#else
    vec3 grazing = grazingLobeRadiance(N, T, V, NoV, p.perceptualRoughness, lobe);
#endif
    // The F0 A part of the roughest lobes from the diffuse moments (their maps are read anyway);
    // the dielectric's reflection below keeps the GGX read (its Fresnel is the exact one, not
    // the split F0 A + B this lobe was fitted for).
    vec3 specularLobe = lobe;
#if !defined(PBR_NO_DIFFUSE) && !defined(PBR_NO_ROUGH_LOBE)
    if (maxComponent(p.diffuseColor) > 0.0f)
        specularLobe = mix(lobe, roughLobeRadiance(moments, NoV, p.perceptualRoughness),
                           smoothstep(kRoughLobeFade.x, kRoughLobeFade.y, p.perceptualRoughness));
#endif
#ifdef PBR_REFINE
    // The refinement's passes: the exact lobe, sampled (refined_specular.glsl), with what a
    // clearcoat over it lets through (clearcoat 0: all of it).
    RefineSampling refine = refineSampling(N, T, B, V);
    vec3 specular = refinedSpecular(refine, p, N, T, B, p.clearcoat);
#else
    vec3 specular = specularLobe * p.specularF0 * dfg.x + grazing * dfg.y;
#endif
    // The multiple-scattering lobe is near-diffuse (its shape (1 - E(mu_i)) is close to
    // uniform), so it takes the cosine-weighted irradiance around N. Its albedo's 1 - E(NoV):
    // isotropic lobes take the split sum's own E = A + B (the LUT read above, at msRoughness),
    // so that a uniform environment sums F0 A + B + F_ms (1 - A - B) with F0 = 1 to exactly 1,
    // instead of four texel reads of the tracer's table (an estimate of the same integral;
    // furnace relMAE copper 0.0012 -> 0.0008, polished_gold 0.0007 -> 0.0004; red_plastic 3% of
    // its frame's CPU time). Anisotropic ones read the table at msRoughness (the LUT was read at
    // anisotropicAlbedoRoughness: brushed_steel furnace 0.0057 -> 0.0185 with A + B).
#ifdef PBR_ISOTROPIC
    float energyLoss = max(1.0f - dfg.x - dfg.y, 0.0f);
#else
    float energyLoss = ggxEnergyLoss(NoV, p.msRoughness);
#endif
    if (p.energyCompensation)
        broad += p.specularWeight * p.msFresnel * energyLoss * diffuseIrradiance(N);
    vec3 dielectric = vec3(0.0f);

    // Transmission: the dielectric's reflection (the GGX read above, with the exact Fresnel) and
    // the refracted lookups along a sphere's chords [4].
#ifndef PBR_NO_TRANSMISSION
    if (p.transmissionWeight > 0.0f) {
        // The exact Fresnel of lobe_dielectric (as the transmitted weights below, so that a
        // uniform environment gives F + (1 - F) exactly); it ignores roughness, which only
        // matters for rough glass (the Schlick split sum measured 0.240/0.058 here vs 0.208/0.056
        // studio/outdoor).
        float F = F_Dielectric(NoV, p.eta);
        // The exit geometry of a sphere [4]: for a convex surface that is locally a sphere
        // centred along -N, the chord from the entry point along r leaves where the normal is
        // N - 2 (N.r) r (independent of the radius), at the same cosine as it entered, so the
        // exit never totally reflects and its Fresnel factor equals the entry's. The internal
        // reflections leave by the next chords likewise: weights (1 - F)^2 F^k for k = 0, 1,
        // and the rest of the series, (1 - F) F^2, on the third exit, so the paths sum to 1 - F.
        // Misses: thickness-dependent blur of rough glass, non-spherical exits, anything behind
        // the model but the environment. Each crossing tints by transmissionColor; the internal
        // reflections do not (bsdf.glsl).
        vec3 r = refract(-V, N, 1.0f / p.eta);
        vec3 exit1 = N - 2.0f * dot(N, r) * r;
        vec3 t1 = refract(r, -exit1, p.eta);
        vec3 r2 = reflect(r, exit1);
        vec3 exit2 = exit1 - 2.0f * dot(exit1, r2) * r2;
        vec3 t2 = refract(r2, -exit2, p.eta);
        vec3 r3 = reflect(r2, exit2);
        vec3 exit3 = exit2 - 2.0f * dot(exit2, r3) * r3;
        vec3 t3 = refract(r3, -exit3, p.eta);
        float alpha = sqrt(p.alphaX * p.alphaY);
        vec3 transmitted =
            sqr(1.0f - F) * footprintLobeRadiance(t1, alpha, dFdx(t1), dFdy(t1)) +
            sqr(1.0f - F) * F * footprintLobeRadiance(t2, alpha, dFdx(t2), dFdy(t2)) +
            (1.0f - F) * F * F * footprintLobeRadiance(t3, alpha, dFdx(t3), dFdy(t3));
        transmitted *= p.transmissionColor * p.transmissionColor;
        dielectric = p.transmissionWeight * (lobe * F + transmitted);
    }

#endif

    vec3 base = broad + p.specularWeight * specular + dielectric;
#ifndef PBR_NO_CLEARCOAT
    if (p.clearcoat <= 0.0f) return base;
    // Clearcoat: GTR1 read as a spread of GGX lobes (coatLobeRadiance), its albedo from the
    // LUT.
    vec2 coatAlbedo = texture(uCoatLut, lutCoord(NoV, clearcoatGloss)).xy;
#ifdef PBR_REFINE
    vec3 coat = p.clearcoat * refinedClearcoat(refine, N, T, B, p.clearcoatAlpha);
#else
    vec3 coat = p.clearcoat * coatAlbedo.y *
                coatLobeRadiance(R, p.clearcoatAlpha, dRdx, dRdy);
#endif
    // The base under it keeps 1 - clearcoat F_coat(LoH) per direction pair (bsdf.glsl), whose
    // average over each lobe the coat LUT's Fw-weighted albedos give (integrateCoatAttenuation):
    // with F_coat = F0c + (1 - F0c) Fw, the GGX lobe keeps (1 - c F0c)(F0 A + B) - c (1 - F0c)
    // (F0 (B - x) + x), the broad lobes the Burley lobe's fraction. The view's F_coat(NoV) that
    // this replaces left car_paint's grazing ring 17% dark under the furnace (car_paint relMAE
    // studio/outdoor/furnace 0.158/0.088/0.027 -> 0.142/0.080/0.008). The dielectric keeps
    // F_coat(NoV) (no preset has both).
    float keep = 1.0f - p.clearcoat * CLEARCOAT_F0;
    float lose = p.clearcoat * (1.0f - CLEARCOAT_F0);
    float coatSpecular = texture(uCoatLut, lutCoord(NoV, albedoRoughness)).z;
    // The F0 parts in the GGX lobe's read, the rest (Fw-weighted, grazing) in B's.
#ifdef PBR_REFINE
    vec3 specularKept = specular;
#else
    vec3 specularKept =
        specularLobe * (p.specularF0 * (keep * dfg.x - lose * (dfg.y - coatSpecular))) +
        grazing * (keep * dfg.y - lose * coatSpecular);
#endif
    float broadKept = keep - lose * coatLut.w / max(dfgDiffuse.z, 1e-6f);
    return coat + broadKept * broad + p.specularWeight * specularKept +
           (1.0f - p.clearcoat * F_Schlick(CLEARCOAT_F0, NoV)) * dielectric;
#else
    return base;
#endif
}

#endif  // PBR_RASTER_IBL_SHADING_GLSL
