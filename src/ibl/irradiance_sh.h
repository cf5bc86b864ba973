// irradiance_sh.h — diffuse irradiance of an equirectangular environment as 9 spherical-harmonic
// coefficients (bands 0..2), on the CPU: Ramamoorthi & Hanrahan 2001, "An Efficient
// Representation for Irradiance Environment Maps". Exported by `pbrview ibl` for engines that
// want SH9 instead of the irradiance cube the renderer uses.
#pragma once

#include <array>

#include <glm/glm.hpp>

#include "image/image.h"

namespace pbr::ibl {

// Real SH basis order: (l, m) = (0,0), (1,-1), (1,0), (1,1), (2,-2), (2,-1), (2,0), (2,1), (2,2)
// in pbrview's world frame (+Y up). The coefficients are those of E(n) / pi (the cosine-weighted
// mean radiance), so a Lambertian surface's outgoing radiance is albedo * irradianceFromSh(n).
using ShCoefficients = std::array<glm::vec3, 9>;

// The cosine-lobe convolution of the environment's radiance projection (R&H eq. 7-8: A0 = pi,
// A1 = 2 pi / 3, A2 = pi / 4), divided by pi.
ShCoefficients computeIrradianceSh(const Image& equirect);

// sum_k c_k Y_k(n) for a unit world direction n.
glm::vec3 irradianceFromSh(const ShCoefficients& sh, glm::vec3 n);

}  // namespace pbr::ibl
