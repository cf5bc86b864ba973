// flip_color.cpp — colour transforms of FLIP (see flip_color.h for the equations).
#include "diff/flip_color.h"

#include <cmath>

namespace pbr::diff {

namespace {

// sRGB -> XYZ in its exact rational form (IEC 61966-2-1 primaries and D65 white), column-major as
// GLM stores it: column c holds the XYZ of primary c.
glm::dmat3 rgbToXyzMatrix() {
    return glm::dmat3(10135552.0 / 24577794.0, 2613072.0 / 12288897.0, 1425312.0 / 73733382.0,
                      8788810.0 / 24577794.0, 8788810.0 / 12288897.0, 8788810.0 / 73733382.0,
                      4435075.0 / 24577794.0, 887015.0 / 12288897.0, 70074185.0 / 73733382.0);
}

struct ColorConstants {
    glm::mat3 rgbToXyz;
    glm::mat3 xyzToRgb;
    glm::vec3 white;     // XYZ of linear RGB (1, 1, 1): D65 with Y_n = 1
    glm::vec3 invWhite;  // 1 / white
};

const ColorConstants& constants() {
    static const ColorConstants c = [] {
        glm::dmat3 m = rgbToXyzMatrix();
        glm::dvec3 white = m * glm::dvec3(1.0);
        ColorConstants k;
        k.rgbToXyz = glm::mat3(m);
        k.xyzToRgb = glm::mat3(glm::inverse(m));  // inverted in double, then rounded once
        k.white = glm::vec3(white);
        k.invWhite = glm::vec3(1.0 / white);
        return k;
    }();
    return c;
}

}  // namespace

glm::vec3 linearRgbToXyz(glm::vec3 rgb) {
    return constants().rgbToXyz * rgb;
}

glm::vec3 xyzToLinearRgb(glm::vec3 xyz) {
    return constants().xyzToRgb * xyz;
}

glm::vec3 xyzToYcxcz(glm::vec3 xyz) {
    glm::vec3 n = xyz * constants().invWhite;
    return glm::vec3(116.0f * n.y - 16.0f, 500.0f * (n.x - n.y), 200.0f * (n.y - n.z));
}

glm::vec3 ycxczToXyz(glm::vec3 ycxcz) {
    float y = (ycxcz.x + 16.0f) / 116.0f;
    glm::vec3 n(y + ycxcz.y / 500.0f, y, y - ycxcz.z / 200.0f);
    return n * constants().white;
}

glm::vec3 xyzToLab(glm::vec3 xyz) {
    // CIE 1976: f(t) = t^(1/3) above (6/29)^3, else the linear segment t / (3 (6/29)^2) + 4/29.
    const float delta = 6.0f / 29.0f;
    const float deltaCube = delta * delta * delta;
    const float linearSlope = 1.0f / (3.0f * delta * delta);
    glm::vec3 n = xyz * constants().invWhite;
    glm::vec3 f;
    for (int c = 0; c < 3; ++c)
        f[c] = n[c] > deltaCube ? std::cbrt(n[c]) : linearSlope * n[c] + 4.0f / 29.0f;
    return glm::vec3(116.0f * f.y - 16.0f, 500.0f * (f.x - f.y), 200.0f * (f.y - f.z));
}

glm::vec3 huntAdjust(glm::vec3 lab) {
    float scale = 0.01f * lab.x;
    return glm::vec3(lab.x, scale * lab.y, scale * lab.z);
}

float hyab(glm::vec3 labA, glm::vec3 labB) {
    glm::vec3 d = labA - labB;
    return std::abs(d.x) + std::sqrt(d.y * d.y + d.z * d.z);
}

float flipMaxHyab() {
    static const float cmax = hyab(huntAdjust(xyzToLab(linearRgbToXyz(glm::vec3(0, 1, 0)))),
                                   huntAdjust(xyzToLab(linearRgbToXyz(glm::vec3(0, 0, 1)))));
    return cmax;
}

}  // namespace pbr::diff
