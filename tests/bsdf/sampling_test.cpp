// Sampling: every sampler's histogram against its pdf (chi-square, pbrt-v4 / Mitsuba style:
// 80 x 160 cells over the sphere, 1e6 samples, significance 0.01 Sidak-corrected over all the
// tests, cells with expected count < 5 merged), and the pdfs' normalisation.
#include <algorithm>
#include <cstdio>

#include <gtest/gtest.h>

#include "bsdf_test_util.h"

namespace pbr::test {
namespace {

using namespace shading;

constexpr int kSamples = 1000000;
constexpr int kThetaBins = 80;

struct SamplerCase {
    std::string name;
    std::function<bool(Pcg32&, glm::vec3&)> sampler;
    std::function<double(glm::vec3)> pdf;
};

glm::vec3 viewAt(float thetaDeg, float phiDeg) {
    float t = glm::radians(thetaDeg), p = glm::radians(phiDeg);
    return glm::vec3(std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t));
}

glm::vec2 random2(Pcg32& rng) {
    return glm::vec2(rng.nextFloat(), rng.nextFloat());
}

std::vector<SamplerCase> allCases() {
    std::vector<SamplerCase> cases;
    cases.push_back({"cosine",
                     [](Pcg32& rng, glm::vec3& w) {
                         w = sampleCosineHemisphere(random2(rng));
                         return true;
                     },
                     [](glm::vec3 w) { return double(pdfCosineHemisphere(w)); }});
    struct Aniso {
        float ax, ay, theta, phi;
    };
    const Aniso ggxSets[] = {{0.3f, 0.3f, 30, 0},
                             {0.6f, 0.6f, 70, 40},
                             {0.2f, 0.5f, 45, 120},
                             {1.0f, 1.0f, 10, 0},
                             {0.4f, 0.1f, 80, 200}};
    for (const Aniso& s : ggxSets) {
        glm::vec3 wo = viewAt(s.theta, s.phi);
        char label[96];
        std::snprintf(label, sizeof label, "ax%.1f_ay%.1f_theta%.0f", s.ax, s.ay, s.theta);
        cases.push_back({std::string("ggx_ndf_") + label,
                         [=](Pcg32& rng, glm::vec3& w) {
                             w = glm::reflect(-wo, sampleGgxNdf(random2(rng), s.ax, s.ay));
                             return w.z > 0.0f;
                         },
                         [=](glm::vec3 w) { return double(pdfSpecularNdf(wo, w, s.ax, s.ay)); }});
        cases.push_back({std::string("ggx_vndf_") + label,
                         [=](Pcg32& rng, glm::vec3& w) {
                             w = glm::reflect(-wo, sampleGgxVndf(wo, random2(rng), s.ax, s.ay));
                             return w.z > 0.0f;
                         },
                         [=](glm::vec3 w) { return double(pdfSpecularVndf(wo, w, s.ax, s.ay)); }});
    }
    // GTR1 at the glossiest settings is too peaked for an 80x160 histogram; 0.1..0.03 span
    // clearcoatGloss 0..0.7.
    const float gtrSets[][2] = {{0.1f, 20}, {0.07f, 60}, {0.05f, 45}, {0.03f, 10}, {0.1f, 85}};
    for (const auto& s : gtrSets) {
        float alpha = s[0];
        glm::vec3 wo = viewAt(s[1], 30);
        char label[64];
        std::snprintf(label, sizeof label, "gtr1_alpha%.2f_theta%.0f", alpha, s[1]);
        cases.push_back({label,
                         [=](Pcg32& rng, glm::vec3& w) {
                             w = glm::reflect(-wo, sampleGtr1(random2(rng), alpha));
                             return w.z > 0.0f;
                         },
                         [=](glm::vec3 w) { return double(pdfClearcoat(wo, w, alpha)); }});
    }
    struct Glass {
        float alpha, eta, theta;
    };
    const Glass glassSets[] = {{0.3f, 1.5f, 30},
                               {0.5f, 1.33f, 70},
                               {0.2f, 2.0f, 10},
                               {0.4f, 1.5f, 150},
                               {0.6f, 1.5f, 120}};
    for (const Glass& s : glassSets) {
        glm::vec3 wo = viewAt(s.theta, 60);
        char label[64];
        std::snprintf(label, sizeof label, "dielectric_a%.1f_eta%.2f_theta%.0f", s.alpha, s.eta,
                      s.theta);
        cases.push_back(
            {label,
             [=](Pcg32& rng, glm::vec3& w) {
                 w = sampleDielectric(wo,
                                      glm::vec3(rng.nextFloat(), rng.nextFloat(), rng.nextFloat()),
                                      s.eta, s.alpha, s.alpha);
                 return glm::dot(w, w) > 0.0f;
             },
             [=](glm::vec3 w) { return double(pdfDielectric(wo, w, s.eta, s.alpha, s.alpha)); }});
    }
    // The combined sampler on whole materials.
    struct Combined {
        const char* name;
        Material m;
        float theta;
    };
    std::vector<Combined> combined;
    auto add = [&](const char* name, float theta, auto edit) {
        Material m = makeDefaultMaterial();
        edit(m);
        combined.push_back({name, m, theta});
    };
    add("plastic", 40, [](Material& m) {
        m.baseColor = glm::vec3(0.8f, 0.1f, 0.1f);
        m.roughness = 0.4f;
    });
    add("metal_aniso", 60, [](Material& m) {
        m.metallic = 1.0f;
        m.roughness = 0.5f;
        m.anisotropic = 0.7f;
    });
    add("coated", 30, [](Material& m) {
        m.roughness = 0.7f;
        m.clearcoat = 1.0f;
        m.clearcoatGloss = 0.2f;
    });
    add("sheen_subsurface", 75, [](Material& m) {
        m.sheen = 1.0f;
        m.subsurface = 1.0f;
        m.roughness = 0.9f;
    });
    add("glass_rough", 50, [](Material& m) {
        m.transmission = 1.0f;
        m.roughness = 0.5f;
    });
    add("glass_inside", 140, [](Material& m) {
        m.transmission = 1.0f;
        m.roughness = 0.6f;
        m.ior = 1.4f;
    });
    add("mixed", 65, [](Material& m) {
        m.metallic = 0.3f;
        m.transmission = 0.5f;
        m.roughness = 0.55f;
        m.clearcoat = 0.5f;
        m.clearcoatGloss = 0.0f;
        m.sheen = 0.5f;
    });
    add("lambert", 20, [](Material& m) { m.model = MATERIAL_MODEL_LAMBERT; });
    for (const Combined& c : combined) {
        BsdfParams p = makeBsdfParams(c.m, true);
        glm::vec3 wo = viewAt(c.theta, 15);
        cases.push_back({std::string("bsdf_") + c.name,
                         [=](Pcg32& rng, glm::vec3& w) {
                             BsdfSample s = sampleBsdf(
                                 p, wo,
                                 glm::vec3(rng.nextFloat(), rng.nextFloat(), rng.nextFloat()));
                             w = s.wi;
                             return s.pdf > 0.0f;
                         },
                         [=](glm::vec3 w) { return double(pdfBsdf(p, wo, w)); }});
    }
    return cases;
}

class SamplingTest : public ::testing::TestWithParam<int> {};

TEST_P(SamplingTest, ChiSquareAndNormalisation) {
    static const std::vector<SamplerCase> cases = allCases();
    const SamplerCase& c = cases[static_cast<size_t>(GetParam())];
    // Sidak correction: the family of all cases keeps an overall false-alarm rate of 0.01.
    double alpha = 1.0 - std::pow(1.0 - 0.01, 1.0 / static_cast<double>(cases.size()));
    ChiSquareResult r =
        chiSquareTest(c.sampler, c.pdf, kSamples, kThetaBins,
                      hashSeed(static_cast<uint64_t>(GetParam()), 1212), "chi2_" + c.name, alpha);
    double successRate = double(r.validSamples) / kSamples;
    std::printf("%-40s chi2 %10.1f dof %5d p %.4f  integral(pdf) %.5f  success %.5f\n",
                c.name.c_str(), r.chi2, r.dof, r.pValue, r.pdfIntegral, successRate);
    EXPECT_GE(r.pValue, alpha) << c.name << ": histogram does not follow the pdf; tables in "
                               << r.dumpPath;
    // The pdf integrates to the probability that the sampler returns a direction (1 for samplers
    // that never fail; less where a reflected direction falls below the horizon). Tolerance: the
    // issue's 1e-3 plus 3 binomial standard errors of the success rate (<= 1.5e-3 at 1e6).
    double binomialError = std::sqrt(successRate * (1.0 - successRate) / kSamples);
    EXPECT_NEAR(r.pdfIntegral, successRate, 1e-3 + 3.0 * binomialError) << c.name;
}

INSTANTIATE_TEST_SUITE_P(AllSamplers, SamplingTest,
                         ::testing::Range(0, static_cast<int>(allCases().size())),
                         [](const ::testing::TestParamInfo<int>& param) {
                             // gtest names allow [A-Za-z0-9_] only.
                             std::string name = allCases()[static_cast<size_t>(param.param)].name;
                             for (char& ch : name)
                                 if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                             return name;
                         });

// The half-vector densities themselves integrate to 1 over the hemisphere (no horizon loss).
TEST(Sampling, HalfVectorDensitiesIntegrateToOne) {
    for (float ax : {0.1f, 0.4f, 1.0f}) {
        for (float ay : {0.1f, 0.4f, 1.0f}) {
            double ndf = integrateSphere(
                [&](glm::vec3 m) { return double(pdfGgxNdfNormal(m, ax, ay)); }, 1024, true);
            EXPECT_NEAR(ndf, 1.0, 1e-3) << "ndf ax " << ax << " ay " << ay;
            glm::vec3 wo = viewAt(50, 30);
            double vndf = integrateSphere(
                [&](glm::vec3 m) { return double(pdfGgxVndfNormal(wo, m, ax, ay)); }, 1024, true);
            EXPECT_NEAR(vndf, 1.0, 1e-3) << "vndf ax " << ax << " ay " << ay;
        }
    }
    for (float alpha : {0.1f, 0.05f}) {
        double gtr = integrateSphere([&](glm::vec3 m) { return double(pdfGtr1Normal(m, alpha)); },
                                     2048, true);
        EXPECT_NEAR(gtr, 1.0, 1e-3) << "gtr1 alpha " << alpha;
    }
    double cosine =
        integrateSphere([](glm::vec3 w) { return double(pdfCosineHemisphere(w)); }, 512, false);
    EXPECT_NEAR(cosine, 1.0, 1e-3);
}

// The warps' azimuth (cosSinTwoPi, math.glsl) against cos / sin of 2 pi u in double, on every
// u = i / 2^22 of [0, 1]: measured 9.0e-8 in each component (the float libm form, cos of the
// rounded 2 pi u, was 4.1e-7 off). Bound 1.5e-7, under 3 ulp of 0.7. The quarter turns land
// exactly on the axes.
TEST(Sampling, AzimuthMatchesDoubleCosSin) {
    double worst = 0.0;
    for (int i = 0; i <= (1 << 22); ++i) {
        float u = float(i) / float(1 << 22);
        glm::vec2 cs = cosSinTwoPi(u);
        double phi = 2.0 * 3.14159265358979323846 * double(u);
        worst = std::max({worst, std::abs(double(cs.x) - std::cos(phi)),
                          std::abs(double(cs.y) - std::sin(phi))});
    }
    std::printf("cosSinTwoPi: max error %.3g\n", worst);
    EXPECT_LT(worst, 1.5e-7);
    const float quarters[][3] = {{0.0f, 1.0f, 0.0f},
                                 {0.25f, 0.0f, 1.0f},
                                 {0.5f, -1.0f, 0.0f},
                                 {0.75f, 0.0f, -1.0f},
                                 {1.0f, 1.0f, 0.0f}};
    for (const auto& q : quarters) {
        EXPECT_EQ(cosSinTwoPi(q[0]).x, q[1]) << "u = " << q[0];
        EXPECT_EQ(cosSinTwoPi(q[0]).y, q[2]) << "u = " << q[0];
    }
}

}  // namespace
}  // namespace pbr::test
