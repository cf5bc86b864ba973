// bsdf_test_util.h — shared machinery of the BSDF tests: random inputs, quadrature over the
// sphere, and the chi-square goodness-of-fit test of pbrt-v4 / Mitsuba.
#pragma once

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/rng.h"
#include "core/shading.h"

namespace pbr::test {

using shading::Material;

// Uniform direction on the unit sphere.
inline glm::vec3 randomDirection(Pcg32& rng) {
    float z = 1.0f - 2.0f * rng.nextFloat();
    float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
    float phi = 2.0f * shading::PI * rng.nextFloat();
    return glm::vec3(r * std::cos(phi), r * std::sin(phi), z);
}

// Every parameter uniform in its range (ior in [1, 3]), Disney model.
inline Material randomMaterial(Pcg32& rng) {
    Material m = shading::makeDefaultMaterial();
    m.baseColor = glm::vec3(rng.nextFloat(), rng.nextFloat(), rng.nextFloat());
    m.metallic = rng.nextFloat();
    m.roughness = rng.nextFloat();
    m.specular = rng.nextFloat();
    m.specularTint = rng.nextFloat();
    m.anisotropic = rng.nextFloat();
    m.sheen = rng.nextFloat();
    m.sheenTint = rng.nextFloat();
    m.clearcoat = rng.nextFloat();
    m.clearcoatGloss = rng.nextFloat();
    m.subsurface = rng.nextFloat();
    m.transmission = rng.nextFloat();
    m.ior = 1.0f + 2.0f * rng.nextFloat();
    return m;
}

inline glm::vec3 directionFromAngles(double theta, double phi) {
    return glm::vec3(static_cast<float>(std::sin(theta) * std::cos(phi)),
                     static_cast<float>(std::sin(theta) * std::sin(phi)),
                     static_cast<float>(std::cos(theta)));
}

// Integral of g over the sphere (or the upper hemisphere) with the midpoint rule on an n x 2n
// grid in (t, phi). For the hemisphere mu = cos(theta) = 1 - t^2 (dmu = 2t dt), which puts the
// nodes close together at the pole, where glossy densities peak: a GGX NDF of alpha 0.1 is
// ~alpha^2 = 0.01 wide in mu, and a grid uniform in mu at n = 1024 misses its integral by 0.3%.
// The sphere uses mu uniform in [-1, 1] (dmu dphi is the solid angle).
inline double integrateSphere(const std::function<double(glm::vec3)>& g, int n, bool upperOnly) {
    double dt = 1.0 / n;
    double dphi = 2.0 * M_PI / (2 * n);
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
        double t = (i + 0.5) * dt;
        double mu = upperOnly ? 1.0 - t * t : -1.0 + 2.0 * t;
        double jacobian = upperOnly ? 2.0 * t : 2.0;
        double sinTheta = std::sqrt(std::max(0.0, 1.0 - mu * mu));
        for (int j = 0; j < 2 * n; ++j) {
            double phi = (j + 0.5) * dphi;
            glm::vec3 w(static_cast<float>(sinTheta * std::cos(phi)),
                        static_cast<float>(sinTheta * std::sin(phi)), static_cast<float>(mu));
            sum += g(w) * jacobian;
        }
    }
    return sum * dt * dphi;
}

// Upper tail of the chi-square distribution: Q(dof/2, x/2), the regularised upper incomplete
// gamma function (Numerical Recipes 6.2: series below a+1, continued fraction above).
double chiSquarePValue(double chi2, int dof);

struct ChiSquareResult {
    double pValue = 0.0;
    double chi2 = 0.0;
    int dof = 0;
    int validSamples = 0;
    double pdfIntegral = 0.0;  // integral of the pdf over the sphere
    std::string dumpPath;      // tables written here when the test fails
};

// pbrt-v4 / Mitsuba-style goodness of fit: `sampleCount` directions from `sampler` (which returns
// false for a failed sample) histogrammed on thetaBins x 2 thetaBins cells of (theta, phi) over
// the whole sphere; expected counts from integrating `pdf` over each cell (Simpson's rule on a
// 5x5 grid per cell); cells with expected count < 5 merged into one; Pearson's statistic.
// Writes observed/expected tables to `dumpName`.txt in the working folder when p < alpha.
ChiSquareResult chiSquareTest(const std::function<bool(Pcg32&, glm::vec3&)>& sampler,
                              const std::function<double(glm::vec3)>& pdf, int sampleCount,
                              int thetaBins, uint64_t seed, const std::string& dumpName,
                              double alpha);

}  // namespace pbr::test
