#include "ibl/irradiance_sh.h"

#include "core/shading.h"

namespace pbr::ibl {

namespace {

// Real SH basis functions Y_lm (R&H 2001 eq. 3) in the order of ShCoefficients.
std::array<float, 9> shBasis(glm::vec3 n) {
    return {0.282095f,
            0.488603f * n.y,
            0.488603f * n.z,
            0.488603f * n.x,
            1.092548f * n.x * n.y,
            1.092548f * n.y * n.z,
            0.315392f * (3.0f * n.z * n.z - 1.0f),
            1.092548f * n.x * n.z,
            0.546274f * (n.x * n.x - n.y * n.y)};
}

}  // namespace

ShCoefficients computeIrradianceSh(const Image& equirect) {
    // Radiance projection L_lm = sum L(w) Y_lm(w) dOmega over texel centres, in double: a 2k map
    // has 2M terms of very different size.
    std::array<glm::dvec3, 9> sum{};
    const double du = 1.0 / equirect.width, dv = 1.0 / equirect.height;
    for (int y = 0; y < equirect.height; ++y) {
        float v = (static_cast<float>(y) + 0.5f) / static_cast<float>(equirect.height);
        double dOmega = static_cast<double>(shading::equirectSolidAngleDensity(v)) * du * dv;
        for (int x = 0; x < equirect.width; ++x) {
            float u = (static_cast<float>(x) + 0.5f) / static_cast<float>(equirect.width);
            glm::vec3 d = shading::equirectDirectionFromUv(glm::vec2(u, v));
            std::array<float, 9> basis = shBasis(d);
            glm::dvec3 radiance(glm::vec3(equirect.at(x, y)));
            for (int k = 0; k < 9; ++k)
                sum[static_cast<size_t>(k)] +=
                    radiance * (static_cast<double>(basis[static_cast<size_t>(k)]) * dOmega);
        }
    }
    // R&H eq. 8 band factors A_l, and the 1 / pi of E / pi.
    const double band[3] = {1.0, 2.0 / 3.0, 1.0 / 4.0};
    ShCoefficients sh{};
    for (int k = 0; k < 9; ++k) {
        int l = k == 0 ? 0 : (k < 4 ? 1 : 2);
        sh[static_cast<size_t>(k)] = glm::vec3(sum[static_cast<size_t>(k)] * band[l]);
    }
    return sh;
}

glm::vec3 irradianceFromSh(const ShCoefficients& sh, glm::vec3 n) {
    std::array<float, 9> basis = shBasis(n);
    glm::vec3 e(0.0f);
    for (size_t k = 0; k < 9; ++k) e += sh[k] * basis[k];
    return e;
}

}  // namespace pbr::ibl
