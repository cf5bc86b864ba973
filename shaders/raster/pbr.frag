// pbr.frag — the forward shading pass: the previewed material through the shared
// makeBsdfParams, lit by split-sum IBL (ibl_shading.glsl). Writes linear radiance and alpha 1
// (coverage; the MSAA resolve turns it into the covered fraction of each pixel).
#include "../shared/bridge.glsl"
// energy.glsl's host hook: the CPU's pbr::msTable() numbers, uploaded unchanged.
uniform sampler2D uMsTable;
vec2 msTableTexel(int ix, int iy) { return texelFetch(uMsTable, ivec2(ix, iy), 0).xy; }
#include "../shared/bsdf.glsl"
#include "../shared/equirect.glsl"
#include "ibl_shading.glsl"

uniform Material uMaterial;
uniform bool uEnergyCompensation;
uniform vec3 uEye;

in vec3 vPosition;
in vec3 vNormal;
in vec2 vUv;
in vec4 vTangent;

layout(location = 0) out vec4 fragColor;

void main() {
    BsdfParams params = makeBsdfParams(uMaterial, uEnergyCompensation);
    vec3 V = normalize(uEye - vPosition);
    vec3 N = normalize(vNormal);
    // Two-sided: open meshes show their back faces shaded as the side facing the eye.
    if (!gl_FrontFacing) N = -N;
    vec3 T = vTangent.xyz - N * dot(N, vTangent.xyz);
    T = dot(T, T) > 1e-12f ? normalize(T) : orthonormalTangent(N);
    vec3 B = cross(N, T) * (vTangent.w < 0.0f ? -1.0f : 1.0f);
    fragColor = vec4(shadeIbl(params, N, T, B, V, uMaterial.clearcoatGloss), 1.0f);
}
