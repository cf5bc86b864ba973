// math.glsl — constants and scalar helpers used by every shared file.
#ifndef PBR_SHARED_MATH_GLSL
#define PBR_SHARED_MATH_GLSL

const float PI = 3.14159265358979f;
const float TWO_PI = 6.28318530717959f;
const float INV_PI = 0.318309886183791f;

FN float saturate(float x) { return clamp(x, 0.0f, 1.0f); }
FN float sqr(float x) { return x * x; }
FN float pow5(float x) {
    float x2 = x * x;
    return x2 * x2 * x;
}
// sqrt of a value that is mathematically >= 0 but may round slightly below.
FN float safeSqrt(float x) { return sqrt(max(x, 0.0f)); }
FN float maxComponent(vec3 v) { return max(v.x, max(v.y, v.z)); }

// (cos 2 pi u, sin 2 pi u): the azimuth of every warp's sample (warp.glsl). 2 pi u = q pi / 2 +
// r pi / 2 with q the nearest quarter turn and |r| <= 1/2; the Taylor polynomials of sin and cos
// (r pi / 2), to degree 9 and 10, then the quarter turn by swapping and negating. Max error over
// u in [0, 1): 9e-8 in each component, where cos / sin of the rounded float 2 pi u were 4e-7 off
// (2^24 points against double). ~40 instructions where libm's sincosf call took ~78 on the path
// tracer's hot path (callgrind).
FN vec2 cosSinTwoPi(float u) {
    float q = floor(4.0f * u + 0.5f);
    float r = 4.0f * u - q;
    float r2 = r * r;
    float s = r * (1.57079633f +
                   r2 * (-0.645964098f +
                         r2 * (0.0796926262f + r2 * (-0.00468175414f + r2 * 0.000160441185f))));
    float c = 1.0f +
              r2 * (-1.23370055f +
                    r2 * (0.253669508f +
                          r2 * (-0.0208634808f + r2 * (0.000919260275f + r2 * -2.52020424e-05f))));
    // The quarter turn as blends by 0 or 1 and signs of +-1 (exact), not selects: u is random,
    // and GCC compiled the selects into branches that mispredicted once per call (cachegrind's
    // branch simulation).
    int quadrant = int(q) & 3;
    float odd = float(quadrant & 1);
    float x = mix(c, s, odd);
    float y = mix(s, c, odd);
    return vec2((1.0f - 2.0f * float(((quadrant + 1) >> 1) & 1)) * x,
                (1.0f - 2.0f * float(quadrant >> 1)) * y);
}

// Rec. 709 / sRGB primaries luminance (ITU-R BT.709, linear light).
FN float luminance(vec3 linearRgb) { return dot(linearRgb, vec3(0.2126f, 0.7152f, 0.0722f)); }

// Orthonormal basis around a unit vector n, without branches on the sign of n.z beyond one
// copysign: Duff et al. 2017, "Building an Orthonormal Basis, Revisited", listing 3.
// Returns the tangent; the bitangent is cross(n, tangent).
FN vec3 orthonormalTangent(vec3 n) {
    float s = n.z >= 0.0f ? 1.0f : -1.0f;
    float a = -1.0f / (s + n.z);
    float b = n.x * n.y * a;
    return vec3(1.0f + s * n.x * n.x * a, s * b, -s * n.x);
}

#endif  // PBR_SHARED_MATH_GLSL
