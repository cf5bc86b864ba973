// Burley's diffuse lobe as the moment sum of shared/diffuse_moments.glsl (what the rasterizer
// shades from the baked moment cubes): the expansion against Fd_Burley on single directions, the
// uniform environment's moments and albedo against quadratures of the shared lobe.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "bsdf_test_util.h"

namespace pbr::shading {
#include "shared/diffuse_moments.glsl"
}  // namespace pbr::shading

namespace pbr::test {
namespace {

using namespace shading;

// The moment sum for an environment that is one unit of radiance from direction l (times
// NoL dOmega): E0 = 1, E_F = F_L, v.M0 = l.v, v.M_F = F_L l.v, v^T S_F v = F_L (l.v)^2.
double momentSum(glm::vec3 wo, glm::vec3 wi, float roughness) {
    BurleyMomentWeights w = burleyMomentWeights(wo.z, roughness);
    double fl = pow5(1.0f - wi.z);
    double x = glm::dot(wo, wi);
    return w.irradiance + w.horizon * fl + w.moment * x + w.horizonMoment * fl * x +
           w.horizonSecond * fl * x * x;
}

TEST(DiffuseMoments, ExpansionIsBurleyOnSingleDirections) {
    Pcg32 rng(7);
    double worst = 0.0;
    for (int i = 0; i < 100000; ++i) {
        glm::vec3 wo = randomDirection(rng), wi = randomDirection(rng);
        wo.z = std::abs(wo.z);
        wi.z = std::abs(wi.z);
        float roughness = rng.nextFloat();
        float LoH = saturate(glm::dot(wi, glm::normalize(wo + wi)));
        double burley = PI * Fd_Burley(wo.z, wi.z, LoH, roughness);
        worst = std::max(worst, std::abs(momentSum(wo, wi, roughness) - burley) / burley);
    }
    std::printf("worst relative difference %.3g\n", worst);
    // Float rounding of the two forms (measured 7.1e-7); an algebra slip is >= 1e-2.
    EXPECT_LT(worst, 1e-5);
}

// int g(wi) NoL dOmega / pi over the upper hemisphere.
double uniformMoment(const std::function<double(glm::vec3)>& g) {
    return integrateSphere([&](glm::vec3 wi) { return g(wi) * wi.z; }, 512, true) / M_PI;
}

TEST(DiffuseMoments, UniformMomentsMatchQuadrature) {
    double eF = uniformMoment([](glm::vec3 wi) { return double(pow5(1.0f - wi.z)); });
    EXPECT_NEAR(eF, uniformHorizonIrradiance(), 1e-5);
    for (float mu : {0.05f, 0.3f, 0.7f, 1.0f}) {
        glm::vec3 wo(std::sqrt(1.0f - mu * mu), 0.0f, mu);
        double m0 = uniformMoment([&](glm::vec3 wi) { return double(glm::dot(wo, wi)); });
        double mF = uniformMoment(
            [&](glm::vec3 wi) { return double(pow5(1.0f - wi.z) * glm::dot(wo, wi)); });
        double sF = uniformMoment([&](glm::vec3 wi) {
            double x = glm::dot(wo, wi);
            return double(pow5(1.0f - wi.z)) * x * x;
        });
        // The midpoint grid of 512 x 1024 cells: measured errors below 2e-6.
        EXPECT_NEAR(m0, uniformIrradianceMoment(mu), 1e-5) << mu;
        EXPECT_NEAR(mF, uniformHorizonMoment(mu), 1e-5) << mu;
        EXPECT_NEAR(sF, uniformHorizonIrradiance() * horizonSecondShape(mu), 1e-5) << mu;
    }
}

TEST(DiffuseMoments, UniformAlbedoIsBurleyAlbedo) {
    double worst = 0.0;
    for (float roughness : {0.0f, 0.35f, 0.5f, 1.0f}) {
        for (float mu : {0.02f, 0.1f, 0.3f, 0.6f, 1.0f}) {
            glm::vec3 wo(std::sqrt(1.0f - mu * mu), 0.0f, mu);
            double albedo = integrateSphere(
                [&](glm::vec3 wi) {
                    float LoH = saturate(glm::dot(wi, glm::normalize(wo + wi)));
                    return double(Fd_Burley(mu, wi.z, LoH, roughness)) * wi.z;
                },
                512, true);
            double moments = burleyMomentAlbedo(burleyMomentWeights(mu, roughness), mu);
            worst = std::max(worst, std::abs(moments - albedo));
        }
    }
    std::printf("worst albedo difference %.3g\n", worst);
    // Quadrature error (measured 4.2e-6 at 512 x 1024); the albedos are 0.6-1.4.
    EXPECT_LT(worst, 1e-4);
}

}  // namespace
}  // namespace pbr::test
