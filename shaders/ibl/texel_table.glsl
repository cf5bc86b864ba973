// texel_table.glsl — reading the table of texel_table.frag. The sums read the directions and
// radiance from uniform blocks (the baker copies the table there): llvmpipe loads a uniform block
// at a dynamically uniform index once for all lanes, where a texelFetch gathers lane by lane,
// which made the sums about twice as slow. Block b holds faces 2b and 2b + 1 (2 n^2 entries,
// n <= 32 so that a block fits the 64 KiB GL_MAX_UNIFORM_BLOCK_SIZE of llvmpipe and desktop
// drivers; the baker checks it); row y of the table (face * n + j) starts at entry
// (y - 2 b n) n of block b = y / (2 n).
#ifndef PBR_IBL_TEXEL_TABLE_GLSL
#define PBR_IBL_TEXEL_TABLE_GLSL

#define TABLE_BLOCK_ENTRIES 2048
layout(std140, binding = 0) uniform TexelTableBlock {
    vec4 directions[TABLE_BLOCK_ENTRIES];  // (L, solid angle)
    vec4 radiance[TABLE_BLOCK_ENTRIES];    // (radiance, 1)
} uTable[3];
uniform sampler2D uTexelRunCones;  // texel_table.frag's outRunCone (read once per run)
uniform int uTableSize;            // n; the table holds 6 n^2 entries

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

// Where row y starts: (block, first entry).
ivec2 tableRow(int y) {
    int block = y / (2 * uTableSize);
    return ivec2(block, (y - 2 * block * uTableSize) * uTableSize);
}
// Entry k of block b (b dynamically uniform, as GLSL 4.00 requires for block arrays).
vec4 tableDirection(int b, int k) { return uTable[b].directions[k]; }
vec3 tableRadiance(int b, int k) { return uTable[b].radiance[k].rgb; }

#endif  // PBR_IBL_TEXEL_TABLE_GLSL
