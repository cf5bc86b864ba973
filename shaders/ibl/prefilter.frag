// prefilter.frag — one mip (all six faces in one draw, face_atlas.glsl) of the prefiltered
// specular cube of the split-sum approximation (Karis 2013, "Real Shading in Unreal Engine 4",
// eq. 4 and listing 2): with the view, normal and reflection taken equal (V = N = R), the radiance
// is averaged over GGX the lobe D(h) NoL with the shared GGX term (shared/microfacet.glsl). Both
// paths below are deterministic quadratures rather than importance sampling, so small bright
// lights neither sparkle nor leak.
#include "../shared/bridge.glsl"
#include "../shared/microfacet.glsl"
#include "../shared/warp.glsl"
#include "cube_face.glsl"
#include "face_atlas.glsl"
#include "texel_table.glsl"

uniform samplerCube uEnvCube;
uniform float uSize;            // this mip's face size
uniform float uSourceSize;      // uEnvCube's base face size
uniform float uSourceMaxLod;    // uEnvCube's last mip
uniform float uPerceptualRoughness;
uniform int uGridSize;
uniform float uGridWarp;  // the grid's spacing at its centre over the uniform one (1: uniform)
// 1: add the lobe's tail outside the window from every texel of the texel table; 2: the same
// hierarchically (hierarchicalTail).
uniform int uTail;
// The tail's coarse texels whose children may lie within this half-width (tangent-plane units,
// at least the window's) of N are summed child by child (hierarchicalTail).
uniform float uRefineWidth;
// 1: integrate exactly over every texel of the texel table's mip (texel_table.glsl) instead of
// sampling: rough lobes are wide enough for a low mip, and the sum cannot miss or over-blur a
// small bright light (Monte Carlo with FIS was 40% off on a studio map's dark side).
uniform int uExact;

out vec4 fragColor;

// NoH of h = normalize(N + L) for unit N and L, from NoL alone: |N + L|^2 = 2 (1 + NoL), so
// NoH = (1 + NoL) / |N + L| = sqrt((1 + NoL) / 2). The texel sums then need no normalize per
// texel (D_GGX reads only NoH^2).
float halfVectorNoH(float NoL) { return sqrt(0.5f + 0.5f * NoL); }

// D(h) NoL, the weight per solid angle of both paths below.
float lobeWeight(float NoL, float alpha) { return D_GGX(halfVectorNoH(NoL), alpha) * NoL; }

// The real column range [lo, hi] (empty: lo > hi) of the row d0 + x dx, x in [0, n), where
// |d.T| <= h N.d + c and |d.B| <= h N.d + c: each of the four is a half-line in x, as the dot
// products are linear in it.
vec2 windowRange(vec3 d0, vec3 dx, vec3 N, vec3 T, vec3 B, float h, float c, int n) {
    float N0 = dot(N, d0), Nx = dot(N, dx);
    float T0 = dot(T, d0), Tx = dot(T, dx);
    float B0 = dot(B, d0), Bx = dot(B, dx);
    // Inside: a + b x <= 0 for all four rows of (a, b).
    vec4 a = vec4(T0, -T0, B0, -B0) - h * N0 - c;
    vec4 b = vec4(Tx, -Tx, Bx, -Bx) - h * Nx;
    float lo = -2.0f, hi = float(n) + 2.0f;
    bool empty = false;
    for (int k = 0; k < 4; ++k) {
        float bound = clamp(-a[k] / b[k], -2.0f, float(n) + 2.0f);
        if (b[k] > 0.0f) hi = min(hi, bound);
        else if (b[k] < 0.0f) lo = max(lo, bound);
        else empty = empty || a[k] > 0.0f;
    }
    return empty ? vec2(1.0f, 0.0f) : vec2(lo, hi);
}

// The columns [x, y) of `row` that lie inside the square window, shrunk by one column at each
// end against rounding: the tail steps over them instead of visiting and rejecting them (the
// window crosses about 14 of the 192 rows, and holds ~290 of their ~3000 texels above the
// horizon).
ivec2 windowColumns(TableRow row, vec3 N, vec3 T, vec3 B, float h) {
    vec2 range = windowRange(row.d0, row.dx, N, T, B, h, 0.0f, uTableSize);
    int first = int(ceil(range.x)) + 1, end = int(floor(range.y));
    return first >= end ? ivec2(-1) : ivec2(first, end);
}

// Texel d of table block b, entry k as a tail term (radiance w, w): 0 below the horizon or inside
// the window (its point on the tangent plane, (DoT, DoB) / NoD, has both coordinates within
// halfWidth; NoD > 0, so no division is needed).
vec4 tailTerm(vec3 N, vec3 T, vec3 B, float halfWidth, float alpha, vec3 d, int b, int k) {
    float NoD = dot(N, d);
    if (NoD <= 0.0f || max(abs(dot(d, T)), abs(dot(d, B))) <= halfWidth * NoD) return vec4(0.0f);
    vec4 texel = tableEntry(b, k);
    float w = lobeWeight(NoD * inversesqrt(dot(d, d)), alpha) * texel.w;
    return vec4(texel.rgb * w, w);
}

// The tail over the texel table, hierarchically, row by row of the coarse table (16^2: each
// texel the sum of its 2x2 children in the texel table, texel_table.frag's uChildSums): the
// coarse texels that may hold a child within the window widened to uRefineWidth form one run
// of columns per row (the window is convex; a child lies within the chord rho <= 0.045 of its
// coarse centre G, so |LoX - GoX| <= rho for every unit X, and |d| <= sqrt(3) on the face
// plane), and their children are summed as the full sum does; every other coarse texel above
// the horizon is one term, its radiance weighted at its children's luminance centroid (a light
// within one child is weighted exactly where the texel table puts it) and its solid angle at G
// (its children's weights to second order). A coarse texel across the horizon counts whole,
// weighted by max(NoL, 0) (its children there weigh below D(45 degrees) 2 rho, ~1e-5 of the
// lobe). Runs, not a test per coarse texel: llvmpipe runs both sides of an if and skips only a
// loop that no lane enters. Level 2 against the full sum: environment_maps.h.
const float kCoarseChord = 0.045f;  // 0.0442: half a coarse texel's diagonal at a face's centre

vec4 hierarchicalTail(vec3 N, vec3 T, vec3 B, float halfWidth, float alpha) {
    vec4 tail = vec4(0.0f);
    float reach = kCoarseChord * (1.0f + uRefineWidth) * sqrt(3.0f);
    for (int face = 0; face < 6; ++face) {
      TableFace tf = tableFace(face);
      for (int j = 0; j < COARSE_SIZE; ++j) {
        TableRow row = coarseRow(tf, j);
        vec3 d0 = row.d0, dx = row.dx;
        // Above the horizon, widened by one column (a coarse texel's children reach a quarter
        // of a column past its centre).
        ivec2 span = aboveHorizonOf(N, row, COARSE_SIZE);
        vec2 range = windowRange(d0, dx, N, T, B, uRefineWidth, reach, COARSE_SIZE);
        ivec2 refine = range.x > range.y ? ivec2(-1)
                                         : ivec2(max(int(ceil(range.x)) - 1, 0),
                                                 min(int(floor(range.y)) + 2, COARSE_SIZE));
        if (refine.x >= refine.y) refine = ivec2(-1);
        int entry = row.start;
        int start = span.x >= refine.x && span.x < refine.y ? refine.y : span.x;
        for (int x = start; x < span.y; x = x + 1 == refine.x ? refine.y : x + 1) {
            vec3 d = d0 + float(x) * dx;
            float invLength = inversesqrt(dot(d, d));
            vec4 coarse = uCoarse.radiance[entry + x];
            vec3 lumCentroid = uCoarse.centroids[entry + x].xyz;
            float NoC = max(dot(N, lumCentroid), 0.0f);
            float NoG = max(dot(N, d) * invLength, 0.0f);
            tail += vec4(coarse.rgb * (lobeWeight(NoC, alpha) * coarse.w),
                         lobeWeight(NoG, alpha) * coarse.w);
        }
        // The refined coarse texels' children: fine rows 2j and 2j + 1, columns 2 refine.x on.
        TableRow row0 = tableRow(tf, 2 * j);
        int children = refine.x < 0 ? 0 : 4 * (refine.y - refine.x);
        for (int k = 0; k < children; ++k) {
            int x = 2 * refine.x + (k >> 1);
            int r = k & 1;
            vec3 d = row0.d0 + float(r) * (2.0f / float(uTableSize)) * tf.dv + float(x) * row0.dx;
            tail += tailTerm(N, T, B, halfWidth, alpha, d, row0.block,
                             row0.start + r * uTableSize + x);
        }
      }
    }
    return tail;
}

void main() {
    AtlasTexel atlas = atlasTexel(ivec2(gl_FragCoord.xy), int(uSize));
    if (atlas.face < 0) discard;
    vec3 N = cubeFaceDirection(atlas.face, atlasFaceCoords(atlas, uSize));
    if (uPerceptualRoughness <= 0.0f) {
        // The mirror level: the source mip of this level's texel size, no integral.
        fragColor = vec4(textureLod(uEnvCube, N, log2(uSourceSize / uSize)).rgb, 1.0f);
        return;
    }
    float alpha = max(uPerceptualRoughness * uPerceptualRoughness, GGX_ALPHA_MIN);
    if (uExact != 0) {
        // The same weights as the sampled estimate: D(h) NoL per solid angle (V = N).
        vec3 total = vec3(0.0f);
        float totalWeight = 0.0f;
        for (int face = 0; face < 6; ++face) {
          TableFace tf = tableFace(face);
          for (int j = 0; j < uTableSize; ++j) {
            TableRow row = tableRow(tf, j);
            ivec2 span = aboveHorizon(N, row);
            for (int x = span.x; x < span.y; ++x) {
                vec3 d = row.d0 + float(x) * row.dx;
                float NoD = dot(N, d);
                if (NoD <= 0.0f) continue;
                vec4 texel = tableEntry(row.block, row.start + x);
                float w = lobeWeight(NoD * inversesqrt(dot(d, d)), alpha) * texel.w;
                total += texel.rgb * w;
                totalWeight += w;
            }
          }
        }
        fragColor = vec4(total / max(totalWeight, 1e-30f), 1.0f);
        return;
    }
    // Narrow lobes: a deterministic quadrature on the tangent plane at N over the lobe's support,
    // L = normalize(N + x T + y B) over |x|, |y| <= tan(2 atan(8 alpha)) (the half-vector cone
    // tan(theta_h) <= 8 alpha holds 98.5% of the GGX NDF's projected mass), dOmega = dx dy /
    // (1 + x^2 + y^2)^(3/2). The uGridSize^2 points are a midpoint grid in (u, v) in [-1, 1]^2
    // mapped by x = halfWidth u (c + (1 - c) |u|), c = uGridWarp: 1 is the uniform grid; below
    // 1 its spacing is c halfWidth du at the lobe's core (|x| < 2 alpha, an eighth of the
    // window) and (2 - c) halfWidth du at the edge (the baker's choice per level). Each point
    // reads the mip whose texel matches its wider spacing. Importance sampling with FIS was
    // measured 74-130% off on dark texels beside the studio map's small lights (tail samples
    // read whole-face mips).
    vec3 T = orthonormalTangent(N);
    vec3 B = cross(N, T);
    float halfWidth = min(tan(2.0f * atan(8.0f * alpha)), 4.0f);
    float du = 2.0f / float(uGridSize);
    float c = uGridWarp;
    float sourceTexel = 2.0f / uSourceSize;  // a base-level texel's width on the unit-distance face
    vec3 sum = vec3(0.0f);
    float weight = 0.0f;
    for (int j = 0; j < uGridSize; ++j) {
        float v = -1.0f + (float(j) + 0.5f) * du;
        float y = halfWidth * v * (c + (1.0f - c) * abs(v));
        float dy = halfWidth * (c + 2.0f * (1.0f - c) * abs(v)) * du;
        for (int i = 0; i < uGridSize; ++i) {
            float u = -1.0f + (float(i) + 0.5f) * du;
            float x = halfWidth * u * (c + (1.0f - c) * abs(u));
            float dx = halfWidth * (c + 2.0f * (1.0f - c) * abs(u)) * du;
            float r2 = 1.0f + x * x + y * y;
            float NoL = inversesqrt(r2);
            float w = D_GGX(halfVectorNoH(NoL), alpha) * NoL * dx * dy / (r2 * sqrt(r2));
            float lod = clamp(log2(max(dx, dy) / sourceTexel), 0.0f, uSourceMaxLod);
            // A cube lookup projects its direction onto the major axis: no normalize needed.
            sum += textureLod(uEnvCube, N + x * T + y * B, lod).rgb * w;
            weight += w;
        }
    }
    // The GGX tail outside the window (1.5% of the NDF's mass, but it reaches lights far
    // brighter than the surroundings): summed over every texel of the coarse mip, as the exact
    // path does, skipping the window's texels.
    if (uTail == 1) {
        for (int face = 0; face < 6; ++face) {
          TableFace tf = tableFace(face);
          for (int j = 0; j < uTableSize; ++j) {
            TableRow row = tableRow(tf, j);
            ivec2 span = aboveHorizon(N, row);
            ivec2 skip = windowColumns(row, N, T, B, halfWidth);
            int start = span.x >= skip.x && span.x < skip.y ? skip.y : span.x;
            for (int x = start; x < span.y; x = x + 1 == skip.x ? skip.y : x + 1) {
                vec4 term = tailTerm(N, T, B, halfWidth, alpha, row.d0 + float(x) * row.dx,
                                     row.block, row.start + x);
                sum += term.rgb;
                weight += term.w;
            }
          }
        }
    } else if (uTail == 2) {
        vec4 term = hierarchicalTail(N, T, B, halfWidth, alpha);
        sum += term.rgb;
        weight += term.w;
    }
    fragColor = vec4(sum / max(weight, 1e-30f), 1.0f);
}
