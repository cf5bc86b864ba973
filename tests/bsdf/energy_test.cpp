// Energy conservation: directional albedo of every lobe by quadrature, the Kulla-Conty
// compensation, and the measured overshoot of Burley's diffuse.
#include <cstdio>

#include <gtest/gtest.h>

#include "bsdf_test_util.h"
#include "core/albedo.h"
#include "core/ms_table.h"

namespace pbr::test {
namespace {

using namespace shading;

// Quadrature grid for albedo integrals: 256 x 512 cells. Against 1024 x 2048 it changes the
// GGX albedo at roughness >= 0.2 by < 2e-4 (measured), well inside every tolerance below.
constexpr int kGrid = 256;

glm::vec3 woAtMu(float mu) {
    return glm::vec3(std::sqrt(1.0f - mu * mu), 0.0f, mu);
}

// integral over the upper hemisphere of lobe(wo, wi) * cos(theta_i).
double hemisphereAlbedo(const std::function<double(glm::vec3, glm::vec3)>& lobe, glm::vec3 wo,
                        int grid = kGrid) {
    return integrateSphere([&](glm::vec3 wi) { return lobe(wo, wi) * wi.z; }, grid, true);
}

double burley(glm::vec3 wo, glm::vec3 wi, float roughness) {
    glm::vec3 m = glm::normalize(wo + wi);
    return Fd_Burley(wo.z, wi.z, saturate(glm::dot(wi, m)), roughness);
}

double subsurfaceHK(glm::vec3 wo, glm::vec3 wi, float roughness) {
    glm::vec3 m = glm::normalize(wo + wi);
    return Fd_SubsurfaceHK(wo.z, wi.z, saturate(glm::dot(wi, m)), roughness);
}

// Measured maxima of the lobes that may exceed 1 (see the tests that print them).
// Burley diffuse, white, roughness 1: 1.5556 at mu = 0.001 (it is 1.036 at normal incidence).
constexpr double kMaxBurleyAlbedo = 1.5556;
// The Hanrahan-Krueger-like lobe (white): 1.5100 at mu = 0.001, from its 1 / (NoL + NoV) term.
constexpr double kMaxSubsurfaceAlbedo = 1.5100;

const float kMus[] = {1.0f, 0.8f, 0.6f, 0.4f, 0.2f, 0.1f, 0.05f};

TEST(Energy, LambertEqualsAlbedo) {
    Material m = makeDefaultMaterial();
    m.model = MATERIAL_MODEL_LAMBERT;
    m.baseColor = glm::vec3(0.8f, 0.5f, 0.25f);
    BsdfParams p = makeBsdfParams(m, true);
    for (float mu : kMus) {
        glm::vec3 wo = woAtMu(mu);
        for (int c = 0; c < 3; ++c) {
            double a = hemisphereAlbedo(
                [&](glm::vec3 o, glm::vec3 i) { return evalBsdf(p, o, i)[c]; }, wo);
            EXPECT_NEAR(a, m.baseColor[c], 1e-3) << "mu " << mu << " channel " << c;
        }
    }
}

// Burley's diffuse is not energy conserving: its retro-reflection (F_D90 up to 2.5) pushes the
// albedo of a white, rough surface above 1 at grazing view. This is the published model, kept
// as is in both renderers; the test pins the measured maximum so that a change is noticed.
TEST(Energy, BurleyDiffuseOvershootIsTheMeasuredOne) {
    double maxAlbedo = 0.0;
    float argMu = 0, argRoughness = 0;
    std::printf(
        "Burley diffuse albedo (baseColor 1)\n  mu\\rough   0.00   0.25   0.50   0.75   1.00\n");
    // Down to mu = 0.001 (89.94 degrees): the overshoot grows toward grazing and saturates there.
    for (float mu : {1.0f, 0.8f, 0.6f, 0.4f, 0.2f, 0.1f, 0.05f, 0.02f, 0.01f, 0.001f}) {
        std::printf("  %5.2f   ", mu);
        for (float r : {0.0f, 0.25f, 0.5f, 0.75f, 1.0f}) {
            double a = hemisphereAlbedo([&](glm::vec3 o, glm::vec3 i) { return burley(o, i, r); },
                                        woAtMu(mu));
            std::printf(" %6.4f", a);
            if (a > maxAlbedo) {
                maxAlbedo = a;
                argMu = mu;
                argRoughness = r;
            }
        }
        std::printf("\n");
    }
    std::printf("max %.4f at mu %.2f roughness %.2f\n", maxAlbedo, argMu, argRoughness);
    // The published model's overshoot; the same in raster and reference (one source).
    EXPECT_NEAR(maxAlbedo, kMaxBurleyAlbedo, 2e-3);
    EXPECT_FLOAT_EQ(argRoughness, 1.0f);
}

TEST(Energy, SubsurfaceLobeMeasured) {
    double maxAlbedo = 0.0;
    for (float mu : {1.0f, 0.6f, 0.2f, 0.05f, 0.01f, 0.001f})
        for (float r : {0.0f, 0.5f, 1.0f})
            maxAlbedo = std::max(
                maxAlbedo,
                hemisphereAlbedo([&](glm::vec3 o, glm::vec3 i) { return subsurfaceHK(o, i, r); },
                                 woAtMu(mu)));
    std::printf("Hanrahan-Krueger-like subsurface lobe: max albedo %.4f\n", maxAlbedo);
    EXPECT_LE(maxAlbedo, kMaxSubsurfaceAlbedo + 2e-3);
}

TEST(Energy, SheenBelowQuarter) {
    // lobeProbabilities() assumes the sheen albedo is below 0.25 for sheen colour 1.
    for (float mu : kMus) {
        double a = hemisphereAlbedo(
            [](glm::vec3 o, glm::vec3 i) {
                glm::vec3 m = glm::normalize(o + i);
                return evalSheen(glm::vec3(1.0f), saturate(glm::dot(i, m))).x;
            },
            woAtMu(mu));
        EXPECT_LE(a, 0.25) << "mu " << mu;
    }
}

// Importance-sampled albedo of one lobe with its own sampler (whose pdf the chi-square tests
// verify): robust for lobes too narrow for the quadrature grid. Returns mean and standard error.
std::pair<double, double> lobeAlbedoMc(const std::function<double(glm::vec3, glm::vec3)>& f,
                                       const std::function<glm::vec3(glm::vec3, Pcg32&)>& sampler,
                                       const std::function<double(glm::vec3, glm::vec3)>& pdf,
                                       glm::vec3 wo, int n, uint64_t seed) {
    Pcg32 rng(seed);
    double sum = 0.0, sum2 = 0.0;
    for (int i = 0; i < n; ++i) {
        glm::vec3 wi = sampler(wo, rng);
        double p = glm::dot(wi, wi) > 0.0f ? pdf(wo, wi) : 0.0;
        double v = p > 0.0 ? f(wo, wi) * std::abs(wi.z) / p : 0.0;
        sum += v;
        sum2 += v * v;
    }
    double mean = sum / n;
    return {mean, std::sqrt(std::max(0.0, sum2 / n - mean * mean) / n)};
}

TEST(Energy, ClearcoatAtMostOne) {
    // The coat lobe with F = 1 (its D V part), sampled with sampleGtr1. With GTR1's own Smith G
    // it conserves energy at every gloss and angle. GTR1's long tail (D -> constant at grazing
    // normals) sends part of the light below the horizon already at normal incidence: measured
    // single-scattering albedo 0.788 (gloss 0), 0.839 (0.5), 0.900 (0.9), 0.938 (1).
    for (float gloss : {0.0f, 0.5f, 0.9f, 1.0f}) {
        float alpha = mix(0.1f, 0.001f, gloss);
        for (float mu : {1.0f, 0.6f, 0.3f, 0.1f, 0.05f, 0.02f, 0.01f}) {
            auto [mean, se] = lobeAlbedoMc(
                [&](glm::vec3 o, glm::vec3 i) {
                    glm::vec3 m = glm::normalize(o + i);
                    return double(D_GTR1(m.z, alpha) * V_SmithGTR1Correlated(o, i, alpha));
                },
                [&](glm::vec3 o, Pcg32& rng) {
                    glm::vec3 wi = glm::reflect(
                        -o, sampleGtr1(glm::vec2(rng.nextFloat(), rng.nextFloat()), alpha));
                    return wi.z > 0.0f ? wi : glm::vec3(0.0f);
                },
                [&](glm::vec3 o, glm::vec3 i) { return double(pdfClearcoat(o, i, alpha)); },
                woAtMu(mu), 1 << 18,
                hashSeed(static_cast<uint64_t>(gloss * 10), static_cast<uint64_t>(mu * 100)));
            EXPECT_LE(mean, 1.01 + 3.0 * se) << "gloss " << gloss << " mu " << mu;
            if (mu == 1.0f) {
                EXPECT_GT(mean, 0.75) << "gloss " << gloss;
            }
        }
    }
}

TEST(Energy, DielectricAtMostOne) {
    // Reflected plus transmitted energy; the transmitted radiance carries 1/eta'^2 (radiance
    // transport), which energy (importance) does not, so it is multiplied back.
    for (float roughness : {0.0f, 0.2f, 0.5f, 1.0f}) {
        float alpha = std::max(roughness * roughness, GGX_ALPHA_MIN);
        for (float eta : {1.33f, 1.5f, 2.0f}) {
            for (float mu : {1.0f, 0.5f, 0.2f, -0.3f, -0.5f, -0.9f}) {
                auto [mean, se] = lobeAlbedoMc(
                    [&](glm::vec3 o, glm::vec3 i) {
                        double f = evalDielectric(o, i, eta, alpha, alpha);
                        if (o.z * i.z < 0.0f) f *= sqr(o.z > 0.0f ? eta : 1.0f / eta);
                        return f;
                    },
                    [&](glm::vec3 o, Pcg32& rng) {
                        return sampleDielectric(
                            o, glm::vec3(rng.nextFloat(), rng.nextFloat(), rng.nextFloat()), eta,
                            alpha, alpha);
                    },
                    [&](glm::vec3 o, glm::vec3 i) {
                        return double(pdfDielectric(o, i, eta, alpha, alpha));
                    },
                    glm::vec3(std::sqrt(1.0f - mu * mu), 0.0f, mu), 1 << 16,
                    hashSeed(static_cast<uint64_t>(roughness * 10),
                             static_cast<uint64_t>(eta * 100),
                             static_cast<uint64_t>(mu * 10 + 10)));
                EXPECT_LE(mean, 1.01 + 3.0 * se)
                    << "roughness " << roughness << " eta " << eta << " mu " << mu;
                // A smooth interface is lossless: R + T = 1 (single scattering loses nothing).
                if (roughness == 0.0f) {
                    EXPECT_NEAR(mean, 1.0, 2e-3) << "eta " << eta << " mu " << mu;
                }
            }
        }
    }
}

// GGX with F = 1: single scattering loses energy at high roughness; Kulla-Conty restores it.
// Both columns are importance-sampled estimates (sampleBsdf) with standard errors < 1e-3.
TEST(Energy, GgxCompensationRestoresWhiteFurnace) {
    const float roughnesses[] = {0.0f, 0.1f, 0.3f, 0.5f, 0.7f, 0.9f, 1.0f};
    std::printf("GGX F=1 directional albedo: single scattering / with Kulla-Conty compensation\n");
    std::printf("  mu\\rough");
    for (float r : roughnesses) std::printf("      %4.2f     ", r);
    std::printf("\n");
    double worstCompensated = 0.0, lossAtFullRoughness = 0.0;
    for (float mu : kMus) {
        std::printf("  %5.2f  ", mu);
        for (float r : roughnesses) {
            Material m = makeDefaultMaterial();
            m.baseColor = glm::vec3(1.0f);
            m.metallic = 1.0f;
            m.roughness = r;
            glm::vec3 wo = woAtMu(mu);
            uint64_t seed =
                hashSeed(static_cast<uint64_t>(mu * 100), static_cast<uint64_t>(r * 100));
            AlbedoEstimate single = directionalAlbedo(makeBsdfParams(m, false), wo, 1 << 16, seed);
            AlbedoEstimate total = directionalAlbedo(makeBsdfParams(m, true), wo, 1 << 16, seed);
            std::printf(" %6.4f/%6.4f", single.mean.x, total.mean.x);
            EXPECT_LE(single.mean.x, 1.01 + 3.0 * single.standardError.x);
            worstCompensated = std::max(worstCompensated, std::abs(double(total.mean.x) - 1.0));
            if (r == 1.0f && mu == 1.0f) lossAtFullRoughness = 1.0 - single.mean.x;
        }
        std::printf("\n");
    }
    std::printf("worst |albedo - 1| with compensation: %.4f\n", worstCompensated);
    EXPECT_LT(worstCompensated, 0.01);
    // Without compensation a fully rough F = 1 metal loses a visible share at normal incidence.
    EXPECT_GT(lossAtFullRoughness, 0.03);
}

// The build-time table (kMsTableSamples Hammersley points per texel) against a quarter of the
// points: quasi-Monte Carlo error shrinks with the count, so this difference bounds the table's
// own error. Measured 3.3e-4 (absolute, in E), 30x below the 1% energy budget.
TEST(Energy, MsTableConverged) {
    MsTable coarse = buildMsTable(kMsTableSamples / 4);
    const MsTable& table = msTable();
    float worst = 0.0f;
    for (size_t i = 0; i < coarse.texels.size(); ++i)
        worst = std::max(worst, glm::length(coarse.texels[i] - table.texels[i]));
    std::printf("MS table: max |E_%d - E_%d| = %.2e\n", kMsTableSamples / 4, kMsTableSamples,
                worst);
    EXPECT_LT(worst, 1e-3f);
}

// The Monte Carlo estimator of sampleBsdf agrees with the quadrature albedo (3 standard errors).
TEST(Energy, EstimatorMatchesQuadrature) {
    const char* names[] = {"plastic", "metal", "coated", "glass", "sheen"};
    Material materials[5];
    for (Material& m : materials) m = makeDefaultMaterial();
    materials[0].baseColor = glm::vec3(0.8f, 0.1f, 0.1f);
    materials[0].roughness = 0.4f;
    materials[1].metallic = 1.0f;
    materials[1].roughness = 0.5f;
    materials[1].anisotropic = 0.6f;
    materials[2].clearcoat = 1.0f;
    materials[2].clearcoatGloss = 0.3f;
    materials[2].roughness = 0.6f;
    materials[3].transmission = 1.0f;
    materials[3].roughness = 0.5f;
    materials[4].sheen = 1.0f;
    materials[4].roughness = 0.9f;
    materials[4].subsurface = 0.5f;
    for (int k = 0; k < 5; ++k) {
        BsdfParams p = makeBsdfParams(materials[k], true);
        for (float mu : {0.9f, 0.5f, 0.2f}) {
            glm::vec3 wo = woAtMu(mu);
            AlbedoEstimate mc =
                directionalAlbedo(p, wo, 1 << 20, hashSeed(k, static_cast<uint64_t>(mu * 10)));
            for (int c = 0; c < 3; ++c) {
                double q = integrateSphere(
                    [&](glm::vec3 wi) { return evalBsdf(p, wo, wi)[c] * std::abs(wi.z); }, 512,
                    false);
                EXPECT_NEAR(mc.mean[c], q, 3.0 * mc.standardError[c] + 1e-4)
                    << names[k] << " mu " << mu << " channel " << c << " se "
                    << mc.standardError[c];
            }
        }
    }
}

}  // namespace
}  // namespace pbr::test
