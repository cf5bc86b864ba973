// irradiance.frag — one face of the diffuse irradiance cube, stored as E(n) / pi (the
// cosine-weighted mean radiance, so that a Lambertian albedo times the lookup is the outgoing
// radiance). Cosine-hemisphere samples from the shared warp, with filtered importance sampling
// (Krivanek & Colbert 2008 eq. 13) from the environment's mip chain.
#include "../shared/bridge.glsl"
#include "../shared/warp.glsl"
#include "cube_face.glsl"

uniform samplerCube uEnvCube;
uniform int uFace;
uniform float uSize;
uniform float uSourceSize;
uniform float uSourceMaxLod;
uniform int uSampleCount;

out vec4 fragColor;

void main() {
    vec3 N = cubeFaceDirection(uFace, gl_FragCoord.xy / uSize);
    vec3 T = orthonormalTangent(N);
    vec3 B = cross(N, T);
    float sourceTexel = cubeTexelSolidAngle(uSourceSize);
    vec3 sum = vec3(0.0f);
    for (int i = 0; i < uSampleCount; ++i) {
        vec3 l = sampleCosineHemisphere(hammersley(uint(i), uint(uSampleCount)));
        vec3 L = l.x * T + l.y * B + l.z * N;
        // pdf = cos / pi; the estimator of (1/pi) int L cos is then the plain sample mean.
        float pdf = max(pdfCosineHemisphere(l), 1e-4f);
        float sampleSolidAngle = 1.0f / (float(uSampleCount) * pdf);
        float lod = clamp(0.5f * log2(sampleSolidAngle / sourceTexel) + 1.0f, 0.0f, uSourceMaxLod);
        sum += textureLod(uEnvCube, L, lod).rgb;
    }
    fragColor = vec4(sum / float(uSampleCount), 1.0f);
}
