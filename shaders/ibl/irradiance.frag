// irradiance.frag — the diffuse irradiance cube (all six faces in one draw, face_atlas.glsl),
// stored as E(n) / pi (the cosine-weighted mean radiance, so that a Lambertian albedo times the
// lookup is the outgoing radiance), and in the same sum the moments that give Burley's diffuse
// lobe exactly (shared/diffuse_moments.glsl), per pi, of the radiance's luminance (the raster
// gives them E0's colour): attachment 1 = (M0(n) = int L NoL l, a world vector; E_F(n) =
// int L NoL F_L, F_L = (1 - NoL)^5), 2 = (M_F(n) = int L NoL F_L l, 1). E_F in colour measured
// no better (relMAE within 0.0005 on every diffuse preset), so it shares M0's texel.
// Irradiance is smooth (the clamped cosine is a low-pass filter, Ramamoorthi & Hanrahan 2001),
// and so are the moments (their kernels are the cosine times smooth factors), so they are
// integrated exactly, texel by texel, over a low mip of the environment cube (every texel of all
// six faces, with its exact solid angle; texel_table.frag) instead of by Monte Carlo: a studio
// map's small, bright lights then cannot be missed or over-counted.
#include "../shared/bridge.glsl"
#include "../shared/math.glsl"
#include "cube_face.glsl"
#include "face_atlas.glsl"
#include "texel_table.glsl"

uniform float uSize;

layout(location = 0) out vec4 outIrradiance;
layout(location = 1) out vec4 outIrradianceMoment;
layout(location = 2) out vec4 outHorizonMoment;

void main() {
    AtlasTexel atlas = atlasTexel(ivec2(gl_FragCoord.xy), int(uSize));
    if (atlas.face < 0) discard;
    vec3 N = cubeFaceDirection(atlas.face, atlasFaceCoords(atlas, uSize));
    vec3 sum = vec3(0.0f), moment = vec3(0.0f), horizonMoment = vec3(0.0f);
    float horizon = 0.0f;
    for (int face = 0; face < 6; ++face) {
      TableFace tf = tableFace(face);
      for (int j = 0; j < uTableSize; ++j) {
        TableRow row = tableRow(tf, j);
        ivec2 span = aboveHorizon(N, row);
        for (int x = span.x; x < span.y; ++x) {
            vec3 d = row.d0 + float(x) * row.dx;
            vec3 L = d * inversesqrt(dot(d, d));
            float NoL = dot(N, L);
            if (NoL <= 0.0f) continue;
            vec4 texel = tableEntry(row.block, row.start + x);
            vec3 radiance = texel.rgb * (NoL * texel.w);
            float horizonWeight = pow5(1.0f - NoL);
            float lum = luminance(radiance);
            sum += radiance;
            horizon += lum * horizonWeight;
            moment += lum * L;
            horizonMoment += (lum * horizonWeight) * L;
        }
      }
    }
    outIrradiance = vec4(sum * INV_PI, 1.0f);
    outIrradianceMoment = vec4(moment * INV_PI, horizon * INV_PI);
    outHorizonMoment = vec4(horizonMoment * INV_PI, 1.0f);
}
