// equirect.glsl — the one mapping between directions and equirectangular (latitude-longitude)
// texture coordinates, used by the skybox, the IBL precompute and the path tracer.
//
// World is right-handed with +Y up. u in [0,1) runs with the azimuth phi = atan2(x, -z): the
// image centre (u = 0.5) is the -Z direction, u = 0.75 is +X. v = theta / pi with v = 0 at +Y
// (top row of the image) and v = 1 at -Y.
#ifndef PBR_SHARED_EQUIRECT_GLSL
#define PBR_SHARED_EQUIRECT_GLSL

#include "math.glsl"

// atan(t) for t in [0, 1]: t P(t^2), P the degree-7 least-squares fit of atan(t) / t at 400
// Chebyshev nodes (in long double). Max error in float over [0, 1]: 1.4e-7 rad (about 2 ulp of
// atan(1)), measured on 2e6 points.
FN float atanUnitInterval(float t) {
    float s = t * t;
    float p = -0.00407330925f;
    p = p * s + 0.0219466109f;
    p = p * s - 0.0560631752f;
    p = p * s + 0.0965625644f;
    p = p * s - 0.139158025f;
    p = p * s + 0.199485093f;
    p = p * s - 0.333301067f;
    p = p * s + 0.999999464f;
    return t * p;
}

// atan2(y, x) in (-pi, pi] from atanUnitInterval by octant folding; 0 at the origin. About 20
// float operations instead of libm's atan2f (~125 instructions on the path tracer's hot path),
// and the same operations on the GPU. The folds are blends by 0 or 1 (mix(a, b, 0) = a and
// mix(a, b, 1) = b exactly for finite a, b), not selects: a path tracer's escape directions make
// the comparisons random, and GCC compiled the selects into branches that mispredicted once or
// twice per escape (cachegrind's branch simulation).
FN float equirectAtan2(float y, float x) {
    float ax = abs(x);
    float ay = abs(y);
    float swap = float(ay > ax);
    float big = mix(ax, ay, swap);
    float t = big > 0.0f ? mix(ay, ax, swap) / big : 0.0f;
    float a = atanUnitInterval(t);
    a = mix(a, 0.5f * PI - a, swap);
    a = mix(a, PI - a, float(x < 0.0f));
    return a * (1.0f - 2.0f * float(y < 0.0f));
}

// theta = atan2(sqrt(x^2 + z^2), y) rather than acos(y): well conditioned at the poles, where a
// float y has lost the angle's low bits, and valid for any length of d. Both angles through
// equirectAtan2, so GLSL and C++ run the same arithmetic instead of two libraries' atan and acos
// (GLSL bounds neither: llvmpipe's acos was 4.9e-5 off in v). Error against the true uv
// (tests/trace/equirect_mapping_test.cpp): u 7.8e-8, v 1.1e-7; libm's atan2/acos form had
// u 9.2e-8, v 1.4e-5.
FN vec2 equirectUvFromDirection(vec3 d) {
    float u = 0.5f + equirectAtan2(d.x, -d.z) / TWO_PI;
    float v = equirectAtan2(sqrt(d.x * d.x + d.z * d.z), d.y) / PI;
    return vec2(u, v);
}

// The direction at polar angle theta (from +Y) and azimuth phi, from their sines and cosines
// (a caller that has them without sin/cos: the tracer's environment sampler).
FN vec3 equirectDirectionFromAngles(float sinTheta, float cosTheta, float sinPhi, float cosPhi) {
    return vec3(sinTheta * sinPhi, cosTheta, -sinTheta * cosPhi);
}

FN vec3 equirectDirectionFromUv(vec2 uv) {
    float phi = (uv.x - 0.5f) * TWO_PI;
    float theta = uv.y * PI;
    return equirectDirectionFromAngles(sin(theta), cos(theta), sin(phi), cos(phi));
}

// Solid angle per unit uv area at row v: dOmega = 2 pi^2 sin(theta) du dv.
FN float equirectSolidAngleDensity(float v) { return 2.0f * PI * PI * sin(v * PI); }
// The same from sin(theta) where a caller has it (sqrt(x^2 + z^2) of a unit direction).
FN float equirectSolidAngleDensityFromSin(float sinTheta) { return 2.0f * PI * PI * sinTheta; }

// Environment rotation, shared by the rasterizer and the path tracer: a scene's
// environmentRotation of +angle turns the map by +angle about +Y (right-handed), so a world
// direction d is looked up at equirectUvFromDirection(rotateY(d, -angle)).
FN vec3 rotateY(vec3 d, float angleRadians) {
    float c = cos(angleRadians);
    float s = sin(angleRadians);
    return vec3(c * d.x + s * d.z, d.y, c * d.z - s * d.x);
}

#endif  // PBR_SHARED_EQUIRECT_GLSL
