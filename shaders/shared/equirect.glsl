// equirect.glsl — the one mapping between directions and equirectangular (latitude-longitude)
// texture coordinates, used by the skybox, the IBL precompute and the path tracer.
//
// World is right-handed with +Y up. u in [0,1) runs with the azimuth phi = atan2(x, -z): the
// image centre (u = 0.5) is the -Z direction, u = 0.75 is +X. v = theta / pi with v = 0 at +Y
// (top row of the image) and v = 1 at -Y.
#ifndef PBR_SHARED_EQUIRECT_GLSL
#define PBR_SHARED_EQUIRECT_GLSL

#include "math.glsl"

FN vec2 equirectUvFromDirection(vec3 d) {
    float u = 0.5f + atan(d.x, -d.z) / TWO_PI;
    float v = acos(clamp(d.y, -1.0f, 1.0f)) / PI;
    return vec2(u, v);
}

FN vec3 equirectDirectionFromUv(vec2 uv) {
    float phi = (uv.x - 0.5f) * TWO_PI;
    float theta = uv.y * PI;
    float sinTheta = sin(theta);
    return vec3(sinTheta * sin(phi), cos(theta), -sinTheta * cos(phi));
}

// Solid angle per unit uv area at row v: dOmega = 2 pi^2 sin(theta) du dv.
FN float equirectSolidAngleDensity(float v) { return 2.0f * PI * PI * sin(v * PI); }

// Environment rotation, shared by the rasterizer and the path tracer: a scene's
// environmentRotation of +angle turns the map by +angle about +Y (right-handed), so a world
// direction d is looked up at equirectUvFromDirection(rotateY(d, -angle)).
FN vec3 rotateY(vec3 d, float angleRadians) {
    float c = cos(angleRadians);
    float s = sin(angleRadians);
    return vec3(c * d.x + s * d.z, d.y, c * d.z - s * d.x);
}

#endif  // PBR_SHARED_EQUIRECT_GLSL
