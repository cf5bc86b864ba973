// texel_table.glsl — reading the table of texel_table.frag (include cube_face.glsl first). The
// sums read the radiance from uniform blocks (the baker copies the table there): llvmpipe loads a
// uniform block at a dynamically uniform index once for all lanes, where a texelFetch gathers
// lane by lane, which made the sums about twice as slow. Block b holds faces 2b and 2b + 1
// (2 n^2 entries, n <= 32, 32 KiB: within the 64 KiB GL_MAX_UNIFORM_BLOCK_SIZE of llvmpipe and
// desktop drivers; the baker checks it).
#ifndef PBR_IBL_TEXEL_TABLE_GLSL
#define PBR_IBL_TEXEL_TABLE_GLSL

#define TABLE_BLOCK_ENTRIES 2048
layout(std140, binding = 0) uniform TexelTableBlock {
    vec4 radiance[TABLE_BLOCK_ENTRIES];  // (radiance, solid angle)
} uTable[3];
uniform int uTableSize;            // n; the table holds 6 n^2 entries

// Face `face` of the table: cube_face.glsl's point through face coordinates (a, b) is
// centre + a du + b dv (du, dv unit axes, so the sum is exact), found once per face: llvmpipe
// runs every branch of cubeFacePoint's face selection, which cost as much per row as a texel.
struct TableFace {
    int face;
    vec3 centre;
    vec3 du;
    vec3 dv;
};
TableFace tableFace(int face) {
    TableFace f;
    f.face = face;
    f.centre = cubeFacePoint(face, vec2(0.0f));
    f.du = cubeFacePoint(face, vec2(1.0f, 0.0f)) - f.centre;
    f.dv = cubeFacePoint(face, vec2(0.0f, 1.0f)) - f.centre;
    return f;
}

// Row j of a face of the table: texel i's direction is normalize(d0 + i dx), so that a sum steps
// along the row without loading directions, and block `block` holds its entries from `start` on
// (radiance, solid angle).
struct TableRow {
    vec3 d0;
    vec3 dx;
    int block;
    int start;
};
TableRow tableRow(TableFace f, int j) {
    float n = float(uTableSize);
    TableRow row;
    row.d0 = f.centre + (1.0f / n - 1.0f) * f.du + ((2.0f * float(j) + 1.0f) / n - 1.0f) * f.dv;
    row.dx = (2.0f / n) * f.du;
    row.block = f.face / 2;
    row.start = ((f.face - 2 * row.block) * uTableSize + j) * uTableSize;
    return row;
}

// The columns [x, y) of `row` whose directions lie above the horizon of N (N.d linear in the
// column), widened by one column on the open side against rounding (the sums test each texel
// again). One loop per row over these columns replaced per-run bounding cones (four loops of
// eight texels per row, each read from a texture): llvmpipe pays for every loop it enters about
// as much as for four texels it visits, and leaves a loop only when all its lanes have.
// n: the row's length (uTableSize, or COARSE_SIZE for a coarse row).
ivec2 aboveHorizonOf(vec3 N, TableRow row, int n) {
    float N0 = dot(N, row.d0);
    float Nx = dot(N, row.dx);
    if (Nx == 0.0f) return N0 > 0.0f ? ivec2(0, n) : ivec2(0);
    float crossing = clamp(-N0 / Nx, -1.0f, float(n) + 1.0f);
    return Nx > 0.0f ? ivec2(max(int(floor(crossing)), 0), n)
                     : ivec2(0, min(int(floor(crossing)) + 2, n));
}
ivec2 aboveHorizon(vec3 N, TableRow row) { return aboveHorizonOf(N, row, uTableSize); }

// Entry k of block b (b dynamically uniform, as GLSL 4.00 requires for block arrays).
vec4 tableEntry(int b, int k) { return uTable[b].radiance[k]; }

// The coarse table (environment_maps.cpp, makeCoarseTable): 16^2 per face, each texel the sum of
// its 2x2 children in the 32^2 texel table (texel_table.frag's uChildSums), for the sums that
// take a far texel as one term (prefilter.frag's hierarchicalTail, irradiance.frag).
#define COARSE_SIZE 16
layout(std140, binding = 3) uniform CoarseTableBlock {
    vec4 radiance[6 * COARSE_SIZE * COARSE_SIZE];   // (children's mean radiance, solid angle)
    vec4 centroids[6 * COARSE_SIZE * COARSE_SIZE];  // (children's luminance centroid, 0)
} uCoarse;

// Coarse row j of face f: texel i's centre direction is d0 + i dx (unnormalised, as TableRow).
TableRow coarseRow(TableFace f, int j) {
    float m = float(COARSE_SIZE);
    TableRow row;
    row.d0 = f.centre + (1.0f / m - 1.0f) * f.du + ((2.0f * float(j) + 1.0f) / m - 1.0f) * f.dv;
    row.dx = (2.0f / m) * f.du;
    row.block = 0;
    row.start = (f.face * COARSE_SIZE + j) * COARSE_SIZE;
    return row;
}

#endif  // PBR_IBL_TEXEL_TABLE_GLSL
