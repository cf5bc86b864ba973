// pbr.frag — the forward shading pass: the previewed material's BsdfParams (the shared
// makeBsdfParams, evaluated once per draw on the host: src/raster/renderer.cpp), lit by split-sum
// IBL (ibl_shading.glsl). Writes linear radiance and alpha 1 (coverage; the MSAA resolve turns it
// into the covered fraction of each pixel).
#include "../shared/bridge.glsl"
// energy.glsl's host hook: the CPU's pbr::msTable() numbers, uploaded unchanged.
uniform sampler2D uMsTable;
vec2 msTableTexel(int ix, int iy) { return texelFetch(uMsTable, ivec2(ix, iy), 0).xy; }
#include "../shared/bsdf.glsl"
#include "../shared/equirect.glsl"
#include "ibl_shading.glsl"

uniform BsdfParams uParams;
uniform float uClearcoatGloss;  // the coat LUT's y axis
uniform vec3 uEye;

in vec3 vPosition;
in vec3 vNormal;
in vec2 vUv;
in vec4 vTangent;

layout(location = 0) out vec4 fragColor;

// The renderer compiles one variant per set of lobes the material uses, defining PBR_NO_<lobe>
// only where that lobe's weight is exactly 0 already: writing the same 0 as a constant changes no
// value, but lets the compiler drop the lobe's code (llvmpipe otherwise runs it masked).
BsdfParams specializedParams(BsdfParams p) {
#ifdef PBR_LAMBERT
    p.model = MATERIAL_MODEL_LAMBERT;
#else
    p.model = MATERIAL_MODEL_DISNEY;
#endif
#ifdef PBR_NO_TRANSMISSION
    p.transmissionWeight = 0.0f;
#endif
#ifdef PBR_NO_CLEARCOAT
    p.clearcoat = 0.0f;
#endif
#ifdef PBR_NO_DIFFUSE
    p.diffuseColor = vec3(0.0f);
#endif
#ifdef PBR_NO_SHEEN
    p.sheenColor = vec3(0.0f);
#endif
#ifdef PBR_NO_SUBSURFACE
    p.subsurface = 0.0f;
#endif
#ifdef PBR_NO_ENERGY_COMPENSATION
    p.energyCompensation = false;
#else
    p.energyCompensation = true;
#endif
    return p;
}

void main() {
    vec3 V = normalize(uEye - vPosition);
    vec3 N = normalize(vNormal);
    // Two-sided: open meshes show their back faces shaded as the side facing the eye.
    if (!gl_FrontFacing) N = -N;
    vec3 T = vTangent.xyz - N * dot(N, vTangent.xyz);
    T = dot(T, T) > 1e-12f ? normalize(T) : orthonormalTangent(N);
    vec3 B = cross(N, T) * (vTangent.w < 0.0f ? -1.0f : 1.0f);
    fragColor = vec4(shadeIbl(specializedParams(uParams), N, T, B, V, uClearcoatGloss), 1.0f);
}
