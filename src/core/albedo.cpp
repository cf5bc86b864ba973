#include "core/albedo.h"

#include <cmath>

#include "core/rng.h"

namespace pbr {

AlbedoEstimate directionalAlbedo(const shading::BsdfParams& params, glm::vec3 wo, int sampleCount,
                                 uint64_t seed) {
    Pcg32 rng(seed);
    // Stratify the direction dimensions on a sqrt(N) x sqrt(N) grid; the lobe choice stays random.
    int strata = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(sampleCount))));
    int count = strata * strata;
    glm::dvec3 sum(0.0), sumSquares(0.0);
    for (int i = 0; i < count; ++i) {
        float ux = (static_cast<float>(i % strata) + rng.nextFloat()) / static_cast<float>(strata);
        float uy = (static_cast<float>(i / strata) + rng.nextFloat()) / static_cast<float>(strata);
        glm::vec3 u(rng.nextFloat(), std::min(ux, 0.99999994f), std::min(uy, 0.99999994f));
        shading::BsdfSample s = shading::sampleBsdf(params, wo, u);
        glm::dvec3 value(0.0);
        if (s.pdf > 0.0f)
            value = glm::dvec3(s.f) * std::abs(static_cast<double>(s.wi.z)) /
                    static_cast<double>(s.pdf);
        sum += value;
        sumSquares += value * value;
    }
    double n = static_cast<double>(count);
    glm::dvec3 mean = sum / n;
    glm::dvec3 variance = glm::max(sumSquares / n - mean * mean, glm::dvec3(0.0));
    AlbedoEstimate estimate;
    estimate.mean = glm::vec3(mean);
    // Stratification only lowers the variance; the i.i.d. formula is a conservative error bar.
    estimate.standardError = glm::vec3(glm::sqrt(variance / n));
    return estimate;
}

glm::vec3 directionFromTheta(float thetaDeg) {
    float theta = glm::radians(thetaDeg);
    return glm::vec3(std::sin(theta), 0.0f, std::cos(theta));
}

}  // namespace pbr
