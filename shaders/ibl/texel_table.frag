// texel_table.frag — one mip of the environment cube as a flat table, one texel of the table per
// cube texel (row face * n + j, column i): attachment 0 = (direction L of the texel centre, its
// exact solid angle), attachment 1 = its radiance. The exact sums over every texel of a mip
// (irradiance.frag, prefilter.frag) loop over this table (copied into uniform blocks,
// texel_table.glsl), so that each term is two block loads instead of a cube-map lookup and four
// atan recomputed for every output texel (llvmpipe spent most of the precompute there).
#include "../shared/bridge.glsl"
#include "../shared/math.glsl"
#include "cube_face.glsl"
#include "texel_table.glsl"

uniform samplerCube uEnvCube;
uniform int uSourceLevel;  // the mip of uEnvCube tabulated
uniform int uSourceSize;   // its face size n

layout(location = 0) out vec4 outDirection;
layout(location = 1) out vec4 outRadiance;
// Every texel: the bounding cone (axis, sine of its half-angle) of its run of TEXEL_RUN texels
// of the row, so that a sum can skip a run that lies wholly below its horizon.
layout(location = 2) out vec4 outRunCone;

void main() {
    ivec2 texel = ivec2(gl_FragCoord.xy);
    int face = texel.y / uSourceSize;
    int i = texel.x;
    int j = texel.y - face * uSourceSize;
    vec2 st = (vec2(float(i), float(j)) + 0.5f) / float(uSourceSize);
    vec3 L = cubeFaceDirection(face, st);
    outDirection = vec4(L, texelSolidAngle(i, j, uSourceSize));
    // At a texel centre the filtered lookup returns that texel alone.
    outRadiance = vec4(textureLod(uEnvCube, L, float(uSourceLevel)).rgb, 1.0f);
    // The run is a rectangle on the face plane; the directions whose angle to the axis is at
    // most beta form a convex cone, so the rectangle lies inside it when its four corners do.
    int run = min(TEXEL_RUN, uSourceSize);
    int i0 = (i / run) * run;
    float n = float(uSourceSize);
    vec3 c00 = cubeFaceDirection(face, vec2(float(i0), float(j)) / n);
    vec3 c10 = cubeFaceDirection(face, vec2(float(i0 + run), float(j)) / n);
    vec3 c01 = cubeFaceDirection(face, vec2(float(i0), float(j + 1)) / n);
    vec3 c11 = cubeFaceDirection(face, vec2(float(i0 + run), float(j + 1)) / n);
    vec3 axis = normalize(c00 + c10 + c01 + c11);
    float cosBeta = min(min(dot(axis, c00), dot(axis, c10)), min(dot(axis, c01), dot(axis, c11)));
    // Widened by 1e-4 against rounding: a run is skipped only when it is surely below.
    outRunCone = vec4(axis, sqrt(max(1.0f - cosBeta * cosBeta, 0.0f)) + 1e-4f);
}
