// lut.frag — the split-sum lookup tables, one texel per fragment (shared integrands in
// lut_integrands.glsl; the CPU computes the same in src/ibl/lut_cpu.cpp):
//   attachment 0 (dfg):  R = DFG scale A, G = DFG bias B, B = Burley diffuse albedo,
//                        A = subsurface (HK) albedo; x = NoV, y = perceptual roughness.
//   attachment 1 (coat): R = sheen albedo (x = NoV), G = clearcoat albedo (x = NoV,
//                        y = clearcoatGloss), B, A = the Fw-weighted GGX and Burley albedos
//                        under a clearcoat (integrateCoatAttenuation; y = perceptual roughness).
#include "../shared/bridge.glsl"
// energy.glsl's host hook (the LUT integrands never read the table; the hook must exist).
uniform sampler2D uMsTable;
vec2 msTableTexel(int ix, int iy) { return texelFetch(uMsTable, ivec2(ix, iy), 0).xy; }
#include "lut_integrands.glsl"

uniform int uSize;
uniform int uSampleCount;

layout(location = 0) out vec4 outDfg;
layout(location = 1) out vec4 outCoat;

void main() {
    ivec2 texel = ivec2(gl_FragCoord.xy);
    vec2 xy = vec2(lutNoV(texel.x, uSize), lutRoughness(texel.y, uSize));
    vec2 dfg = integrateDfg(xy.x, xy.y, uSampleCount);
    vec3 diffuse = integrateDiffuseAlbedos(xy.x, xy.y, uSampleCount);
    outDfg = vec4(dfg, diffuse.x, diffuse.y);
    outCoat = vec4(diffuse.z, integrateClearcoatAlbedo(xy.x, xy.y, uSampleCount),
                   integrateCoatAttenuation(xy.x, xy.y, uSampleCount));
}
