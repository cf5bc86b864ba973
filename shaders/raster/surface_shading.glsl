// surface_shading.glsl — what the shading passes share (raster/pbr.frag for meshes,
// raster/sphere.frag for the ray-cast sphere): the previewed material's BsdfParams (the shared
// makeBsdfParams, evaluated once per draw on the host: src/raster/renderer.cpp), lit by split-sum
// IBL (ibl_shading.glsl). Only the surface (N, T, B, V) differs between the two passes.
#ifndef PBR_RASTER_SURFACE_SHADING_GLSL
#define PBR_RASTER_SURFACE_SHADING_GLSL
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

// The surface's radiance toward V; alpha 1 (coverage: the MSAA resolve, or the sphere impostor's
// own sample count, turns it into the covered fraction of each pixel).
vec4 shadeSurface(vec3 N, vec3 T, vec3 B, vec3 V) {
    return vec4(shadeIbl(specializedParams(uParams), N, T, B, V, uClearcoatGloss), 1.0f);
}

#endif  // PBR_RASTER_SURFACE_SHADING_GLSL
