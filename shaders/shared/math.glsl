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
