// Burley's diffuse lobe as the moment sum of shared/diffuse_moments.glsl (what the rasterizer
// shades from the baked moment cubes): the expansion against Fd_Burley on single directions, the
// uniform environment's moments and albedo against quadratures of the shared lobe.
#include <algorithm>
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

// A read of the raster's prefiltered chain at perceptual roughness r as a lobe in c = d.l about
// its direction d: level i holds D(h) NoL with h between d and l and alpha (i / 5)^4, normalised
// over the sphere, and lod sqrt(r) 5 blends the two levels about it linearly
// (raster/ibl_shading.glsl: prefilteredLod, prefilterLevelAlpha; environment_maps.h). Levels 2
// to 5 only (the sheen's reads blend levels 3 and 4): the grid below resolves alpha >= 0.026.
struct ChainRead {
    double norms[6] = {};
    ChainRead() {
        for (int i = 2; i <= 5; ++i)
            norms[i] = integrateSphere([&](glm::vec3 l) { return level(l.z, i); }, 512, true);
    }
    static double level(double c, int i) {
        if (c <= 0.0) return 0.0;
        float alpha = float(std::pow(i / 5.0, 4.0));
        return double(D_GGX(float(std::sqrt(0.5 + 0.5 * c)), alpha)) * c;
    }
    double operator()(double c, float roughness) const {
        double lod = std::clamp(std::sqrt(double(roughness)) * 5.0, 2.0, 5.0);
        int i = std::min(int(lod), 4);
        double f = lod - i;
        return (1.0 - f) * level(c, i) / norms[i] + f * level(c, i + 1) / norms[i + 1];
    }
};

TEST(DiffuseMoments, SheenReadsFitTheLobe) {
    ChainRead chain;
    double worst = 0.0;
    for (float mu : {0.05f, 0.2f, 0.4f, 0.6f, 0.8f, 0.9f}) {
        glm::vec3 wo(std::sqrt(1.0f - mu * mu), 0.0f, mu);
        auto sheen = [&](glm::vec3 wi) {
            if (wi.z <= 0.0f) return 0.0;
            float LoH = saturate(glm::dot(wi, glm::normalize(wo + wi)));
            return double(evalSheen(glm::vec3(1.0f), LoH).x) * wi.z;
        };
        double albedo = integrateSphere(sheen, 256, false);
        // The reads of sheenRadiance, with n = z and the tangent toward v = x.
        SheenReads s = sheenReads(mu);
        float ce = std::cos(s.elevation), se = std::sin(s.elevation);
        glm::vec3 centre(-ce, 0.0f, se);
        glm::vec3 side1(-ce * std::cos(s.azimuth), ce * std::sin(s.azimuth), se);
        glm::vec3 side2(side1.x, -side1.y, se);
        double distance = integrateSphere(
            [&](glm::vec3 wi) {
                double reads = s.centreWeight * chain(glm::dot(centre, wi), s.roughness) +
                               0.5 * (1.0 - s.centreWeight) *
                                   (chain(glm::dot(side1, wi), s.roughness) +
                                    chain(glm::dot(side2, wi), s.roughness));
                return std::abs(sheen(wi) / albedo - reads);
            },
            256, false);
        std::printf("NoV %.2f L1 distance of the reads to the sheen lobe %.3f\n", double(mu),
                    distance);
        worst = std::max(worst, distance);
    }
    std::printf("worst L1 distance %.3f\n", worst);
    // Measured 0.339 (NoV 0.05) to 0.486 (NoV 0.9, the worst), out of 2 for disjoint lobes; the
    // fit's own quadrature agrees within 0.001. The single read about the centroid that these
    // replaced measured 0.51-0.78 at NoV 0.05-0.85; the same reads mirrored to the near side
    // measured 1.98, lowered below the horizon by their elevation 1.79.
    EXPECT_LT(worst, 0.5);
}

}  // namespace
}  // namespace pbr::test
