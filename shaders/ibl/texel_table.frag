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

layout(location = 0) out vec4 outRadiance;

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
}
