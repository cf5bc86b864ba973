// irradiance.frag — the diffuse irradiance cube (all six faces in one draw, face_atlas.glsl),
// stored as E(n) / pi (the cosine-weighted mean radiance, so that a Lambertian albedo times the
// lookup is the outgoing radiance), and in the same sum the moments that give Burley's diffuse
// lobe exactly (shared/diffuse_moments.glsl), per pi, of the radiance's luminance (the raster
// gives them E0's colour): attachment 1 = (M0(n) = int L NoL l, a world vector; E_F(n) =
// int L NoL F_L, F_L = (1 - NoL)^5), 2 = (M_F(n) = int L NoL F_L l, 1). E_F in colour measured
// no better (relMAE within 0.0005 on every diffuse preset), so it shares M0's texel.
// Irradiance is smooth (the clamped cosine is a low-pass filter, Ramamoorthi & Hanrahan 2001),
// and so are the moments (their kernels are the cosine times smooth factors), so they are
// integrated exactly, texel by texel, over a low mip of the environment cube (every texel of all
// six faces, with its exact solid angle; texel_table.frag) instead of by Monte Carlo: a studio
// map's small, bright lights then cannot be missed or over-counted.
#include "../shared/bridge.glsl"
#include "../shared/math.glsl"
#include "cube_face.glsl"
#include "face_atlas.glsl"
#include "texel_table.glsl"

uniform float uSize;
// 1: the sum over the coarse table (texel_table.glsl), its texels across the horizon (and one
// on either side) replaced by their children; 0: every texel of the texel table.
uniform int uCoarseSum;

layout(location = 0) out vec4 outIrradiance;
layout(location = 1) out vec4 outIrradianceMoment;
layout(location = 2) out vec4 outHorizonMoment;

struct Sums {
    vec3 irradiance, moment, horizonMoment;
    float horizon;
};

// One texel's terms: unit direction L, mean radiance rgb, solid angle omega.
void addTexel(inout Sums s, vec3 N, vec3 L, vec3 rgb, float omega) {
    float NoL = dot(N, L);
    if (NoL <= 0.0f) return;
    vec3 radiance = rgb * (NoL * omega);
    float horizonWeight = pow5(1.0f - NoL);
    float lum = luminance(radiance);
    s.irradiance += radiance;
    s.horizon += lum * horizonWeight;
    s.moment += lum * L;
    s.horizonMoment += (lum * horizonWeight) * L;
}

// faces: 6, or 0 to skip (main).
void addFullSum(inout Sums s, vec3 N, int faces) {
    for (int face = 0; face < faces; ++face) {
      TableFace tf = tableFace(face);
      for (int j = 0; j < uTableSize; ++j) {
        TableRow row = tableRow(tf, j);
        ivec2 span = aboveHorizon(N, row);
        for (int x = span.x; x < span.y; ++x) {
            vec3 d = row.d0 + float(x) * row.dx;
            vec4 texel = tableEntry(row.block, row.start + x);
            addTexel(s, N, d * inversesqrt(dot(d, d)), texel.rgb, texel.w);
        }
      }
    }
}

// The sum with a coarse texel (2x2 children) as one term at its children's luminance centroid
// wherever it lies wholly above the horizon: the irradiance's kernel, NoL, is linear in L, so
// such a term gives its children's luminance sum exactly (their colours at the centroid), and
// the moments' smooth factors ((1 - NoL)^5, L) only to second order in the children's spread
// (2.8 degrees). The texels the horizon crosses, where max(NoL, 0) has its kink, and one on
// either side, take their children, as the full sum does. A quarter of the terms: the 32^2
// irradiance faces cost what the 16^2 ones did with the full sum (environment_maps.h).
void addCoarseSum(inout Sums s, vec3 N, int faces) {
    float m = float(COARSE_SIZE);
    for (int face = 0; face < faces; ++face) {
      TableFace tf = tableFace(face);
      for (int j = 0; j < COARSE_SIZE; ++j) {
        TableRow row = coarseRow(tf, j);
        ivec2 span = aboveHorizonOf(N, row, COARSE_SIZE);
        // The columns where the horizon crosses the row's height (N.d is linear on the face
        // plane, so between its crossings of the row's top and bottom edges), widened by one.
        float Nx = dot(N, row.dx);
        float nTop = dot(N, row.d0 - tf.dv / m), nBottom = dot(N, row.d0 + tf.dv / m);
        ivec2 refine = ivec2(-1);
        if (abs(Nx) > 1e-7f) {
            float c0 = clamp(-nTop / Nx, -4.0f, m + 4.0f);
            float c1 = clamp(-nBottom / Nx, -4.0f, m + 4.0f);
            int first = max(int(floor(min(c0, c1) + 0.5f)) - 1, 0);
            int end = min(int(floor(max(c0, c1) + 0.5f)) + 2, COARSE_SIZE);
            if (first < end) refine = ivec2(first, end);
        } else if ((nTop > 0.0f) != (nBottom > 0.0f)) {
            refine = ivec2(0, COARSE_SIZE);
        }
        int start = span.x >= refine.x && span.x < refine.y ? refine.y : span.x;
        for (int x = start; x < span.y; x = x + 1 == refine.x ? refine.y : x + 1) {
            vec4 coarse = uCoarse.radiance[row.start + x];
            addTexel(s, N, uCoarse.centroids[row.start + x].xyz, coarse.rgb, coarse.w);
        }
        // The refined texels' children: fine rows 2j and 2j + 1, columns 2 refine.x on.
        TableRow row0 = tableRow(tf, 2 * j);
        int children = refine.x < 0 ? 0 : 4 * (refine.y - refine.x);
        for (int k = 0; k < children; ++k) {
            int x = 2 * refine.x + (k >> 1);
            int r = k & 1;
            vec3 d = row0.d0 + float(r) * (2.0f / float(uTableSize)) * tf.dv + float(x) * row0.dx;
            vec4 texel = tableEntry(row0.block, row0.start + r * uTableSize + x);
            addTexel(s, N, d * inversesqrt(dot(d, d)), texel.rgb, texel.w);
        }
      }
    }
}

void main() {
    AtlasTexel atlas = atlasTexel(ivec2(gl_FragCoord.xy), int(uSize));
    if (atlas.face < 0) discard;
    vec3 N = cubeFaceDirection(atlas.face, atlasFaceCoords(atlas, uSize));
    // Both calls, one with no faces: llvmpipe runs both sides of an if, but skips a loop that no
    // lane enters.
    Sums s = Sums(vec3(0.0f), vec3(0.0f), vec3(0.0f), 0.0f);
    addCoarseSum(s, N, uCoarseSum != 0 ? 6 : 0);
    addFullSum(s, N, uCoarseSum != 0 ? 0 : 6);
    outIrradiance = vec4(s.irradiance * INV_PI, 1.0f);
    outIrradianceMoment = vec4(s.moment * INV_PI, s.horizon * INV_PI);
    outHorizonMoment = vec4(s.horizonMoment * INV_PI, 1.0f);
}
