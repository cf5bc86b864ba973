// texel_table.glsl — reading the table of texel_table.frag: entry k of a cube mip of face size
// n (k = (face * n + j) * n + i) is texel (k % n, k / n) of both textures.
#ifndef PBR_IBL_TEXEL_TABLE_GLSL
#define PBR_IBL_TEXEL_TABLE_GLSL

uniform sampler2D uTexelDirections;  // (L, solid angle)
uniform sampler2D uTexelRadiance;    // (radiance, 1)
uniform int uTableSize;              // n; the table holds 6 n^2 entries

#endif  // PBR_IBL_TEXEL_TABLE_GLSL
