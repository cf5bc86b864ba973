// irradiance.frag — one face of the diffuse irradiance cube, stored as E(n) / pi (the
// cosine-weighted mean radiance, so that a Lambertian albedo times the lookup is the outgoing
// radiance). Irradiance is smooth (the clamped cosine is a low-pass filter, Ramamoorthi &
// Hanrahan 2001), so it is integrated exactly, texel by texel, over a low mip of the environment
// cube (every texel of all six faces, with its exact solid angle) instead of by Monte Carlo:
// a studio map's small, bright lights then cannot be missed or over-counted by a sample set.
#include "../shared/bridge.glsl"
#include "../shared/math.glsl"
#include "cube_face.glsl"

uniform samplerCube uEnvCube;
uniform int uFace;
uniform float uSize;
uniform int uSourceLevel;  // the mip of uEnvCube that is summed
uniform int uSourceSize;   // its face size

out vec4 fragColor;

void main() {
    vec3 N = cubeFaceDirection(uFace, gl_FragCoord.xy / uSize);
    vec3 sum = vec3(0.0f);
    float lod = float(uSourceLevel);
    for (int face = 0; face < 6; ++face) {
        for (int j = 0; j < uSourceSize; ++j) {
            for (int i = 0; i < uSourceSize; ++i) {
                vec2 st = (vec2(float(i), float(j)) + 0.5f) / float(uSourceSize);
                vec3 L = cubeFaceDirection(face, st);
                float NoL = dot(N, L);
                if (NoL <= 0.0f) continue;
                sum += textureLod(uEnvCube, L, lod).rgb * (NoL * texelSolidAngle(i, j, uSourceSize));
            }
        }
    }
    fragColor = vec4(sum * INV_PI, 1.0f);
}
