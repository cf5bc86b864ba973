// parity.frag — the shared sources evaluated on the GPU, one input set per fragment, for
// parity_test.cpp (which evaluates the same functions in C++ on the same inputs).
#include "../../shaders/shared/bridge.glsl"
uniform sampler2D uMsTable;
vec2 msTableTexel(int ix, int iy) { return texelFetch(uMsTable, ivec2(ix, iy), 0).xy; }
#include "../../shaders/shared/bsdf.glsl"
#include "../../shaders/shared/equirect.glsl"
#include "../../shaders/shared/tonemap.glsl"
#include "../../shaders/ibl/lut_integrands.glsl"

uniform sampler2D uInput[6];

layout(location = 0) out vec4 outBsdf;
layout(location = 1) out vec4 outAces;
layout(location = 2) out vec4 outNeutral;
layout(location = 3) out vec4 outMisc;

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    vec4 a = texelFetch(uInput[0], p, 0);
    vec4 b = texelFetch(uInput[1], p, 0);
    vec4 c = texelFetch(uInput[2], p, 0);
    vec4 d = texelFetch(uInput[3], p, 0);
    vec4 e = texelFetch(uInput[4], p, 0);
    vec4 f = texelFetch(uInput[5], p, 0);
    Material m = makeDefaultMaterial();
    m.roughness = a.w;
    m.metallic = b.w;
    m.baseColor = c.xyz;
    m.subsurface = c.w;
    m.sheen = d.x;
    m.clearcoat = d.y;
    m.clearcoatGloss = d.z;
    m.anisotropic = d.w;
    m.specular = e.x;
    m.specularTint = e.y;
    m.transmission = e.z;
    m.ior = e.w;
    BsdfParams params = makeBsdfParams(m, true);
    vec3 wo = a.xyz;
    vec3 wi = b.xyz;
    outBsdf = vec4(evalBsdf(params, wo, wi), pdfBsdf(params, wo, wi));
    vec2 uv = equirectUvFromDirection(wo);
    outAces = vec4(tonemapAcesFitted(f.xyz), uv.x);
    outNeutral = vec4(tonemapPbrNeutral(f.xyz), uv.y);
    vec2 dfg = integrateDfg(abs(wo.z), a.w, 8);
    outMisc = vec4(dfg.x, dfg.y, srgbEncode(saturate(f.w)), ggxEss(abs(wo.z), a.w));
}
