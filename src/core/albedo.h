// albedo.h — Monte Carlo directional albedo of the shared BSDF, with its standard error.
// Used by `pbrview brdf`, the energy tests and the GUI's albedo plot.
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

#include "core/shading.h"

namespace pbr {

struct AlbedoEstimate {
    glm::vec3 mean{0.0f};
    glm::vec3 standardError{0.0f};
};

// integral of f(wo, wi) |cos theta_i| dwi over the sphere (reflection and transmission), by
// sampleBsdf importance sampling: mean of f |cos| / pdf over `sampleCount` stratified samples.
AlbedoEstimate directionalAlbedo(const shading::BsdfParams& params, glm::vec3 wo, int sampleCount,
                                 uint64_t seed);

// The local-frame direction at polar angle thetaDeg from +z in the x-z plane (azimuth 0).
glm::vec3 directionFromTheta(float thetaDeg);

}  // namespace pbr
