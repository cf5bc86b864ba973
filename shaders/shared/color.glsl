// color.glsl — colour-space transfer functions. Inside pbrview everything is linear Rec.709;
// sRGB encoding happens only when writing 8-bit images (and decoding when reading them).
#ifndef PBR_SHARED_COLOR_GLSL
#define PBR_SHARED_COLOR_GLSL

#include "math.glsl"

// IEC 61966-2-1 sRGB opto-electronic transfer function, per channel.
FN float srgbEncode(float linear) {
    float c = saturate(linear);
    return c <= 0.0031308f ? 12.92f * c : 1.055f * pow(c, 1.0f / 2.4f) - 0.055f;
}

FN float srgbDecode(float encoded) {
    float c = saturate(encoded);
    return c <= 0.04045f ? c / 12.92f : pow((c + 0.055f) / 1.055f, 2.4f);
}

FN vec3 srgbEncode(vec3 linear) {
    return vec3(srgbEncode(linear.x), srgbEncode(linear.y), srgbEncode(linear.z));
}

FN vec3 srgbDecode(vec3 encoded) {
    return vec3(srgbDecode(encoded.x), srgbDecode(encoded.y), srgbDecode(encoded.z));
}

#endif  // PBR_SHARED_COLOR_GLSL
