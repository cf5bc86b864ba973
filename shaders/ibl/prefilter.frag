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
uniform int uTail;  // 1: add the lobe's tail outside the window from the texel table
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

// The columns [x, y) of `row` that lie inside the square window (each of |DoT|, |DoB| <= h NoD
// is two half-lines in the column, as N.d is linear in it), shrunk by one column at each end
// against rounding: the tail steps over them instead of visiting and rejecting them (the window
// crosses about 14 of the 192 rows, and holds ~290 of their ~3000 texels above the horizon).
ivec2 windowColumns(TableRow row, vec3 N, vec3 T, vec3 B, float h) {
    float N0 = dot(N, row.d0), Nx = dot(N, row.dx);
    float T0 = dot(T, row.d0), Tx = dot(T, row.dx);
    float B0 = dot(B, row.d0), Bx = dot(B, row.dx);
    // Inside: a + b x <= 0 for all four rows of (a, b).
    vec4 a = vec4(T0, -T0, B0, -B0) - h * N0;
    vec4 b = vec4(Tx, -Tx, Bx, -Bx) - h * Nx;
    float lo = -2.0f, hi = float(uTableSize) + 2.0f;
    bool empty = false;
    for (int k = 0; k < 4; ++k) {
        float bound = clamp(-a[k] / b[k], -2.0f, float(uTableSize) + 2.0f);
        if (b[k] > 0.0f) hi = min(hi, bound);
        else if (b[k] < 0.0f) lo = max(lo, bound);
        else empty = empty || a[k] > 0.0f;
    }
    int first = int(ceil(lo)) + 1, end = int(floor(hi));
    return empty || first >= end ? ivec2(-1) : ivec2(first, end);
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
    if (uTail != 0) {
        for (int face = 0; face < 6; ++face) {
          TableFace tf = tableFace(face);
          for (int j = 0; j < uTableSize; ++j) {
            TableRow row = tableRow(tf, j);
            ivec2 span = aboveHorizon(N, row);
            ivec2 skip = windowColumns(row, N, T, B, halfWidth);
            int start = span.x >= skip.x && span.x < skip.y ? skip.y : span.x;
            for (int x = start; x < span.y; x = x + 1 == skip.x ? skip.y : x + 1) {
                vec3 d = row.d0 + float(x) * row.dx;
                float NoD = dot(N, d);
                if (NoD <= 0.0f) continue;
                // Inside the window: its point on the tangent plane, (DoT, DoB) / NoD, has both
                // coordinates within halfWidth (NoD > 0, so no division is needed).
                if (max(abs(dot(d, T)), abs(dot(d, B))) <= halfWidth * NoD) continue;
                vec4 texel = tableEntry(row.block, row.start + x);
                float w = lobeWeight(NoD * inversesqrt(dot(d, d)), alpha) * texel.w;
                sum += texel.rgb * w;
                weight += w;
            }
          }
        }
    }
    fragColor = vec4(sum / max(weight, 1e-30f), 1.0f);
}
