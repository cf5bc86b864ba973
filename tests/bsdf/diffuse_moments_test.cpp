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

// The NoL-weighted totals of a lobe over the upper hemisphere for a view at NoV (azimuth 0):
// x = int lobe NoL, y = int lobe NoL^2, z = int lobe NoL (l . t) (t: the tangent toward v).
glm::dvec3 lobeCentroidSums(const std::function<double(glm::vec3, glm::vec3)>& lobe, float mu) {
    glm::vec3 wo(std::sqrt(1.0f - mu * mu), 0.0f, mu);
    glm::dvec3 sums(0.0);
    sums.x = integrateSphere([&](glm::vec3 wi) { return lobe(wo, wi) * wi.z; }, 256, true);
    sums.y = integrateSphere([&](glm::vec3 wi) { return lobe(wo, wi) * wi.z * wi.z; }, 256, true);
    sums.z = integrateSphere([&](glm::vec3 wi) { return lobe(wo, wi) * wi.z * wi.x; }, 256, true);
    return sums;
}

TEST(DiffuseMoments, SubsurfaceProfileSlopeFitsTheHkCentroid) {
    double worst = 0.0;
    for (float roughness : {0.0f, 0.25f, 0.5f, 0.75f, 1.0f}) {
        for (float mu : {0.05f, 0.1f, 0.2f, 0.4f, 0.6f, 0.8f, 1.0f}) {
            glm::dvec3 sums = lobeCentroidSums(
                [&](glm::vec3 wo, glm::vec3 wi) {
                    float LoH = saturate(glm::dot(wi, glm::normalize(wo + wi)));
                    return double(Fd_SubsurfaceHK(wo.z, wi.z, LoH, roughness));
                },
                mu);
            // (1/3 + g/4) / (1/2 + g/3) = mean NoL, solved for g.
            double meanNoL = sums.y / sums.x;
            double g = (1.0 / 3.0 - meanNoL / 2.0) / (meanNoL / 3.0 - 0.25);
            double e = std::abs(subsurfaceProfileSlope(mu, roughness) - g);
            worst = std::max(worst, e);
            std::printf("roughness %.2f NoV %.2f g %.3f fit %.3f\n", double(roughness), double(mu),
                        g, double(subsurfaceProfileSlope(mu, roughness)));
        }
    }
    std::printf("worst slope error %.3f\n", worst);
    // The six-term fit's measured worst: 0.061 at roughness 0, NoV 0.05, <= 0.028 elsewhere (g
    // runs from -0.37 to -0.80 here; a wrong sign or term is off by >= 0.1). An error of 0.06 in
    // g moves the radiance by 0.06 (n.M0 / E0 - 2/3) / (1 + 2 g / 3), under 1% for n.M0 within
    // 0.1 E0 of the uniform 2/3.
    EXPECT_LT(worst, 0.07);
}

TEST(DiffuseMoments, SheenCentroidFitsTheLobe) {
    double worst = 0.0;
    for (float mu : {0.05f, 0.1f, 0.2f, 0.4f, 0.6f, 0.8f, 0.9f}) {
        glm::dvec3 sums = lobeCentroidSums(
            [&](glm::vec3 wo, glm::vec3 wi) {
                float LoH = saturate(glm::dot(wi, glm::normalize(wo + wi)));
                return double(evalSheen(glm::vec3(1.0f), LoH).x);
            },
            mu);
        glm::vec2 fit = sheenCentroid(mu);
        double angle = std::atan2(-sums.z, sums.y);
        double fitAngle = std::atan2(-double(fit.y), double(fit.x));
        std::printf("NoV %.2f centroid angle %.1f fit %.1f degrees\n", double(mu),
                    angle * 180.0 / M_PI, fitAngle * 180.0 / M_PI);
        worst = std::max(worst, std::abs(angle - fitAngle) * 180.0 / M_PI);
    }
    std::printf("worst sheen direction error %.2f degrees\n", worst);
    // Measured worst 0.74 degrees (NoV 0.9; the lobe's direction runs from 59 to 69 degrees
    // off n, away from v; the Burley dominant direction it replaced leaned toward v).
    EXPECT_LT(worst, 1.0);
}

}  // namespace
}  // namespace pbr::test
