// texel_table.frag — one mip of the environment cube as a flat table, one texel of the table per
// cube texel (row face * n + j, column i): (its radiance, its exact solid angle). The exact sums
// over every texel of a mip (irradiance.frag, prefilter.frag) loop over this table (copied into
// uniform blocks, texel_table.glsl), so that each term is one block load instead of a cube-map
// lookup and four atan recomputed for every output texel (llvmpipe spent most of the precompute
// there); the texel's direction they step along its row themselves.
#include "../shared/bridge.glsl"
#include "../shared/math.glsl"
#include "cube_face.glsl"

uniform samplerCube uEnvCube;
uniform int uSourceLevel;  // the mip of uEnvCube tabulated
uniform int uSourceSize;   // its face size n
// 1: the coarse table of prefilter.frag's hierarchical tail: the radiance is the solid-angle-
// weighted mean of the texel's four children in mip uSourceLevel - 1 (what their terms sum to;
// the box-filtered mip is off by their solid angles' spread, up to 9% between neighbours at a
// face's edge), and outCentroid their luminance-weighted centroid direction.
uniform int uChildSums;

layout(location = 0) out vec4 outRadiance;
layout(location = 1) out vec4 outCentroid;

void main() {
    ivec2 texel = ivec2(gl_FragCoord.xy);
    int face = texel.y / uSourceSize;
    int i = texel.x;
    int j = texel.y - face * uSourceSize;
    vec2 st = (vec2(float(i), float(j)) + 0.5f) / float(uSourceSize);
    vec3 L = cubeFaceDirection(face, st);
    // At a texel centre the filtered lookup returns that texel alone.
    outRadiance =
        vec4(textureLod(uEnvCube, L, float(uSourceLevel)).rgb, texelSolidAngle(i, j, uSourceSize));
    outCentroid = vec4(L, 0.0f);
    if (uChildSums != 0 && uSourceLevel > 0) {
        vec3 flux = vec3(0.0f);
        vec3 lumCentroid = vec3(0.0f);
        float solidAngle = 0.0f;
        int m = 2 * uSourceSize;
        for (int k = 0; k < 4; ++k) {
            int ci = 2 * i + (k & 1);
            int cj = 2 * j + (k >> 1);
            vec3 child = cubeFaceDirection(face, (vec2(float(ci), float(cj)) + 0.5f) / float(m));
            float childOmega = texelSolidAngle(ci, cj, m);
            vec3 radiance = textureLod(uEnvCube, child, float(uSourceLevel - 1)).rgb;
            flux += radiance * childOmega;
            lumCentroid += child * (luminance(radiance) * childOmega);
            solidAngle += childOmega;
        }
        outRadiance = vec4(flux / solidAngle, solidAngle);
        // A black texel has no centroid: its weight multiplies zero radiance anyway.
        float len = length(lumCentroid);
        outCentroid = vec4(len > 0.0f ? lumCentroid / len : L, 0.0f);
    }
}
