// BSDF-only, light-only and MIS renders of one glossy scene converge to the same image mean
// (within 3 standard errors), and MIS has the lowest variance of the three.
#include <cmath>

#include <gtest/gtest.h>

#include "trace_test_util.h"

namespace pbr::test {
namespace {

struct Estimate {
    double mean;           // mean luminance over fully covered pixels
    double standardError;  // of that mean
    double meanVariance;   // mean per-pixel variance of one sample
};

Estimate estimate(const TraceResult& r) {
    Estimate e{0.0, 0.0, 0.0};
    double sumVar = 0.0;
    int n = 0;
    for (size_t i = 0; i < r.image.pixels.size(); ++i) {
        const glm::vec4& p = r.image.pixels[i];
        if (p.a < 1.0f) continue;
        e.mean += double(shading::luminance(glm::vec3(p)));
        sumVar += double(r.variance[i]) / r.spp;
        e.meanVariance += double(r.variance[i]);
        ++n;
    }
    e.mean /= n;
    e.standardError = std::sqrt(sumVar) / n;
    e.meanVariance /= n;
    return e;
}

Estimate render(const Material& m, trace::Strategy strategy, int spp,
                const Image& environment = sunSkyEnvironment()) {
    trace::TraceOptions options;
    options.strategy = strategy;
    options.seed = 7;
    return estimate(traceScene(sphereScene(m, 24), environment, spp, options));
}

void expectAgreement(const Estimate& a, const Estimate& b, const char* what) {
    double tolerance =
        3.0 * std::sqrt(a.standardError * a.standardError + b.standardError * b.standardError);
    EXPECT_LE(std::abs(a.mean - b.mean), tolerance) << what << ": " << a.mean << " vs " << b.mean;
}

TEST(Estimators, AgreeAndMisHasTheLowestVarianceOnGlossyPlastic) {
    Material m = shading::makeDefaultMaterial();
    m.baseColor = glm::vec3(0.8f, 0.05f, 0.05f);
    m.roughness = 0.3f;
    Estimate mis = render(m, trace::Strategy::Mis, 64);
    Estimate bsdf = render(m, trace::Strategy::BsdfOnly, 64);
    Estimate light = render(m, trace::Strategy::LightOnly, 64);
    expectAgreement(mis, bsdf, "MIS vs BSDF-only");
    expectAgreement(mis, light, "MIS vs light-only");
    expectAgreement(bsdf, light, "BSDF-only vs light-only");
    EXPECT_LT(mis.meanVariance, bsdf.meanVariance);
    EXPECT_LT(mis.meanVariance, light.meanVariance);
    std::printf(
        "mean: mis %.5f +- %.5f  bsdf %.5f +- %.5f  light %.5f +- %.5f\n"
        "variance per sample: mis %.4g  bsdf %.4g  light %.4g\n",
        mis.mean, mis.standardError, bsdf.mean, bsdf.standardError, light.mean, light.standardError,
        mis.meanVariance, bsdf.meanVariance, light.meanVariance);
}

// The MIS weights take the environment's texel-level density where the estimates take the
// cell density (environment_map.h): on a map whose bright patches border black texels, where
// the two differ most and some drawn texels hold cells of density 0, MIS must still agree with
// BSDF-only and light-only sampling.
TEST(Estimators, AgreeWithTexelLevelMisWeightsOnAMapWithBlackTexels) {
    Image environment = proceduralEnvironment(64, 32, [](glm::vec3 d) {
        // Stripes of light and black in azimuth above the horizon, a bright square, black below.
        if (d.y < 0.0f) return glm::vec3(0.0f);
        if (std::abs(d.x - 0.4f) < 0.15f && std::abs(d.z - 0.4f) < 0.15f && d.y > 0.5f)
            return glm::vec3(30.0f);
        return std::sin(6.0f * std::atan2(d.x, -d.z)) > 0.3f ? glm::vec3(1.0f, 0.8f, 0.6f)
                                                             : glm::vec3(0.0f);
    });
    Material m = shading::makeDefaultMaterial();
    m.baseColor = glm::vec3(0.8f, 0.05f, 0.05f);
    m.roughness = 0.3f;
    Estimate mis = render(m, trace::Strategy::Mis, 64, environment);
    Estimate bsdf = render(m, trace::Strategy::BsdfOnly, 64, environment);
    Estimate light = render(m, trace::Strategy::LightOnly, 64, environment);
    expectAgreement(mis, bsdf, "MIS vs BSDF-only");
    expectAgreement(mis, light, "MIS vs light-only");
    expectAgreement(bsdf, light, "BSDF-only vs light-only");
    std::printf("mean: mis %.5f +- %.5f  bsdf %.5f +- %.5f  light %.5f +- %.5f\n", mis.mean,
                mis.standardError, bsdf.mean, bsdf.standardError, light.mean, light.standardError);
}

}  // namespace
}  // namespace pbr::test
