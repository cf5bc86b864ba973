// sphere_parity.frag — shared/sphere.glsl on the GPU, one ray per fragment, for
// sphere_parity_test.cpp (which evaluates the same functions in C++ on the same rays).
#include "../../shaders/shared/bridge.glsl"
#include "../../shaders/shared/math.glsl"
#include "../../shaders/shared/sphere.glsl"

uniform sampler2D uOrigin;
uniform sampler2D uDirection;

layout(location = 0) out vec4 outHit;     // t, sphereHit, discriminant, 0
layout(location = 1) out vec4 outNormal;  // normal, position.x
layout(location = 2) out vec4 outTangent;
layout(location = 3) out vec4 outBitangent;

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    vec3 o = texelFetch(uOrigin, p, 0).xyz;
    vec3 d = texelFetch(uDirection, p, 0).xyz;
    float t = sphereIntersect(o, d);
    outHit = vec4(t, sphereHit(o, d) ? 1.0f : 0.0f, sphereDiscriminant(o, d), 0.0f);
    SphereFrame f = sphereFrame(o, d, t > 0.0f ? t : 1.0f);
    outNormal = vec4(f.normal, f.position.x);
    outTangent = vec4(f.tangent, 0.0f);
    outBitangent = vec4(f.bitangent, 0.0f);
}
