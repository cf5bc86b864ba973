// texel_table.glsl — reading the table of texel_table.frag: entry k of a cube mip of face size
// n (k = (face * n + j) * n + i) is texel (k % n, k / n) of both textures.
#ifndef PBR_IBL_TEXEL_TABLE_GLSL
#define PBR_IBL_TEXEL_TABLE_GLSL

uniform sampler2D uTexelDirections;  // (L, solid angle)
uniform sampler2D uTexelRadiance;    // (radiance, 1)
uniform sampler2D uTexelRunCones;    // texel_table.frag's outRunCone
uniform int uTableSize;              // n; the table holds 6 n^2 entries

// Texels per run of a row that share one bounding cone.
#define TEXEL_RUN 8

// One past the last texel of the run starting at column x0 that a sum around N must visit:
// x0 when the whole run is below N's horizon (dot(N, L) <= 0 for every texel, which the sums
// skip anyway), so that llvmpipe leaves the run's loop at once when all its lanes agree.
int texelRunEnd(vec3 N, int x0, int y) {
    vec4 cone = texelFetch(uTexelRunCones, ivec2(x0, y), 0);
    // The cone lies below the horizon when angle(N, axis) >= 90 degrees + beta.
    return dot(N, cone.xyz) <= -cone.w ? x0 : min(x0 + TEXEL_RUN, uTableSize);
}

#endif  // PBR_IBL_TEXEL_TABLE_GLSL
