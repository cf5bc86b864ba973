// irradiance.frag — the diffuse irradiance cube (all six faces in one draw, face_atlas.glsl),
// stored as E(n) / pi (the cosine-weighted mean radiance, so that a Lambertian albedo times the
// lookup is the outgoing radiance). Irradiance is smooth (the clamped cosine is a low-pass filter,
// Ramamoorthi & Hanrahan 2001), so it is integrated exactly, texel by texel, over a low mip of the
// environment cube (every texel of all six faces, with its exact solid angle; texel_table.frag)
// instead of by Monte Carlo: a studio map's small, bright lights then cannot be missed or
// over-counted.
#include "../shared/bridge.glsl"
#include "../shared/math.glsl"
#include "cube_face.glsl"
#include "face_atlas.glsl"
#include "texel_table.glsl"

uniform float uSize;

out vec4 fragColor;

void main() {
    AtlasTexel atlas = atlasTexel(ivec2(gl_FragCoord.xy), int(uSize));
    if (atlas.face < 0) discard;
    vec3 N = cubeFaceDirection(atlas.face, atlasFaceCoords(atlas, uSize));
    vec3 sum = vec3(0.0f);
    for (int y = 0; y < 6 * uTableSize; ++y) {
        ivec2 row = tableRow(y);
        for (int x0 = 0; x0 < uTableSize; x0 += TEXEL_RUN) {
          int x1 = texelRunEnd(N, x0, y);
          for (int x = x0; x < x1; ++x) {
            vec4 texel = tableDirection(row.x, row.y + x);
            float NoL = dot(N, texel.xyz);
            if (NoL <= 0.0f) continue;
            sum += tableRadiance(row.x, row.y + x) * (NoL * texel.w);
          }
        }
    }
    fragColor = vec4(sum * INV_PI, 1.0f);
}
