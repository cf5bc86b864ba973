// pbr.frag — the forward shading pass of triangle meshes (surface_shading.glsl): the
// interpolated normal and tangent frame. Writes linear radiance and alpha 1.
#include "surface_shading.glsl"

in vec3 vPosition;
in vec3 vNormal;
in vec2 vUv;
in vec4 vTangent;

void main() {
    vec3 V = normalize(uEye - vPosition);
    vec3 N = normalize(vNormal);
    // Two-sided: open meshes show their back faces shaded as the side facing the eye.
    if (!gl_FrontFacing) N = -N;
    vec3 T = vTangent.xyz - N * dot(N, vTangent.xyz);
    T = dot(T, T) > 1e-12f ? normalize(T) : orthonormalTangent(N);
    vec3 B = cross(N, T) * (vTangent.w < 0.0f ? -1.0f : 1.0f);
    fragColor = shadeSurface(N, T, B, V);
}
