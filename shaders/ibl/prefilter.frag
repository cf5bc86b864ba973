// prefilter.frag — one face and mip of the prefiltered specular cube of the split-sum
// approximation (Karis 2013, "Real Shading in Unreal Engine 4", eq. 4 and listing 2): with the
// view, normal and reflection taken equal (V = N = R), the radiance is averaged over GGX
// half-vectors drawn with the shared NDF sampler (shared/warp.glsl), weighted by NoL.
// Filtered importance sampling (Krivanek & Colbert 2008, eq. 13): each sample reads the source
// mip whose texel solid angle matches the sample's share 1 / (N pdf) of the sphere, so a few dozen
// samples give a smooth result without fireflies from small bright sources.
#include "../shared/bridge.glsl"
#include "../shared/microfacet.glsl"
#include "../shared/warp.glsl"
#include "cube_face.glsl"

uniform samplerCube uEnvCube;
uniform int uFace;
uniform float uSize;            // this mip's face size
uniform float uSourceSize;      // uEnvCube's base face size
uniform float uSourceMaxLod;    // uEnvCube's last mip
uniform float uPerceptualRoughness;
uniform int uSampleCount;
// > 0: integrate exactly over every texel of mip uExactSourceLevel (face size uExactSourceSize)
// instead of sampling: rough lobes are wide enough for a low mip, and the sum cannot miss or
// over-blur a small bright light (Monte Carlo with FIS was 40% off on a studio map's dark side).
uniform int uExactSourceSize;
uniform int uExactSourceLevel;
uniform float uLodBias;

out vec4 fragColor;

void main() {
    vec3 N = cubeFaceDirection(uFace, gl_FragCoord.xy / uSize);
    if (uPerceptualRoughness <= 0.0f) {
        // The mirror level: the source mip of this level's texel size, no integral.
        fragColor = vec4(textureLod(uEnvCube, N, log2(uSourceSize / uSize)).rgb, 1.0f);
        return;
    }
    float alpha = max(uPerceptualRoughness * uPerceptualRoughness, GGX_ALPHA_MIN);
    if (uExactSourceSize > 0) {
        // The same weights as the sampled estimate: D(h) NoL per solid angle (V = N).
        vec3 total = vec3(0.0f);
        float totalWeight = 0.0f;
        float lod = float(uExactSourceLevel);
        for (int face = 0; face < 6; ++face) {
            for (int j = 0; j < uExactSourceSize; ++j) {
                for (int i = 0; i < uExactSourceSize; ++i) {
                    vec2 st = (vec2(float(i), float(j)) + 0.5f) / float(uExactSourceSize);
                    vec3 L = cubeFaceDirection(face, st);
                    float NoL = dot(N, L);
                    if (NoL <= 0.0f) continue;
                    float NoH = dot(N, normalize(N + L));
                    float w = D_GGX(NoH, alpha) * NoL * texelSolidAngle(i, j, uExactSourceSize);
                    total += textureLod(uEnvCube, L, lod).rgb * w;
                    totalWeight += w;
                }
            }
        }
        fragColor = vec4(total / max(totalWeight, 1e-30f), 1.0f);
        return;
    }
    vec3 T = orthonormalTangent(N);
    vec3 B = cross(N, T);
    float sourceTexel = cubeTexelSolidAngle(uSourceSize);
    // FIS gives a tail sample (low pdf) a coarse mip that spans a whole face, which smears a
    // bright light into the dark parts of the lobe's support (measured: 130% too bright on the
    // studio map's dark side at roughness 0.16). Tail samples read at most 2 mips above the
    // lobe peak's: more variance, far less bias.
    float peakSolidAngle = 1.0f / (float(uSampleCount) * D_GGX(1.0f, alpha) * 0.25f);
    float maxLod = 0.5f * log2(peakSolidAngle / sourceTexel) + uLodBias + 2.0f;
    vec3 sum = vec3(0.0f);
    float weight = 0.0f;
    for (int i = 0; i < uSampleCount; ++i) {
        vec3 m = sampleGgxNdf(hammersley(uint(i), uint(uSampleCount)), alpha, alpha);
        vec3 H = m.x * T + m.y * B + m.z * N;
        vec3 L = 2.0f * dot(N, H) * H - N;
        float NoL = dot(N, L);
        if (NoL <= 0.0f) continue;
        // pdf of L for NDF sampling with V = N (so VoH = NoH): D NoH / (4 VoH) = D / 4.
        float pdf = D_GGX(m.z, alpha) * 0.25f;
        float sampleSolidAngle = 1.0f / (float(uSampleCount) * pdf);
        // Krivanek & Colbert 2008 eq. 13, with their +1 bias for the mip chain's box filter.
        float lod = clamp(0.5f * log2(sampleSolidAngle / sourceTexel) + uLodBias, 0.0f,
                          clamp(maxLod, 0.0f, uSourceMaxLod));
        sum += textureLod(uEnvCube, L, lod).rgb * NoL;
        weight += NoL;
    }
    fragColor = vec4(weight > 0.0f ? sum / weight : textureLod(uEnvCube, N, 0.0f).rgb, 1.0f);
}
