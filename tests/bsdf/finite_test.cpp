// No NaN, Inf or negative value from eval, pdf or sample anywhere in the parameter space,
// including the degenerate corners.
#include <gtest/gtest.h>

#include "bsdf_test_util.h"

namespace pbr::test {
namespace {

using namespace shading;

bool finiteNonNegative(glm::vec3 v) {
    for (int c = 0; c < 3; ++c)
        if (!std::isfinite(v[c]) || v[c] < 0.0f) return false;
    return true;
}

bool finiteNonNegative(float x) {
    return std::isfinite(x) && x >= 0.0f;
}

void checkAll(const BsdfParams& p, glm::vec3 wo, glm::vec3 wi, glm::vec3 u, const char* what,
              int& failures) {
    glm::vec3 f = evalBsdf(p, wo, wi);
    float pdf = pdfBsdf(p, wo, wi);
    BsdfSample s = sampleBsdf(p, wo, u);
    bool ok = finiteNonNegative(f) && finiteNonNegative(pdf) && finiteNonNegative(s.f) &&
              finiteNonNegative(s.pdf) && std::isfinite(s.wi.x) && std::isfinite(s.wi.y) &&
              std::isfinite(s.wi.z);
    if (!ok && failures++ < 10) {
        ADD_FAILURE() << what << ": wo (" << wo.x << "," << wo.y << "," << wo.z << ") wi (" << wi.x
                      << "," << wi.y << "," << wi.z << ") f (" << f.x << "," << f.y << "," << f.z
                      << ") pdf " << pdf << " sample f (" << s.f.x << "," << s.f.y << "," << s.f.z
                      << ") pdf " << s.pdf;
    }
}

TEST(Finite, MillionRandomEvaluations) {
    Pcg32 rng(20261212);
    int failures = 0;
    const int materials = 1000, pairsPerMaterial = 1000;  // 1e6 (wi, wo, material) triples
    for (int k = 0; k < materials; ++k) {
        Material m = randomMaterial(rng);
        BsdfParams p = makeBsdfParams(m, k % 2 == 0);
        for (int i = 0; i < pairsPerMaterial; ++i) {
            glm::vec3 u(rng.nextFloat(), rng.nextFloat(), rng.nextFloat());
            checkAll(p, randomDirection(rng), randomDirection(rng), u, "random", failures);
        }
    }
    EXPECT_EQ(failures, 0);
}

TEST(Finite, DegenerateInputs) {
    std::vector<Material> materials;
    Pcg32 rng(7);
    for (int k = 0; k < 40; ++k) {
        Material m = randomMaterial(rng);
        switch (k % 8) {
            case 0:
                m.roughness = 0.0f;
                break;
            case 1:
                m.roughness = 1.0f;
                break;
            case 2:
                m.anisotropic = 1.0f;
                m.roughness = 0.0f;
                break;
            case 3:
                m.anisotropic = 1.0f;
                m.roughness = 1.0f;
                break;
            case 4:
                m.ior = 1.0f;
                m.transmission = 1.0f;
                m.metallic = 0.0f;
                break;
            case 5:
                m.ior = 1.0f;
                m.roughness = 0.0f;
                m.transmission = 1.0f;
                break;
            case 6:
                m.baseColor = glm::vec3(0.0f);
                m.specular = 0.0f;
                m.sheen = 0.0f;
                m.clearcoat = 0.0f;
                break;
            case 7:
                m.baseColor = glm::vec3(1.0f);
                m.metallic = 1.0f;
                m.roughness = 0.0f;
                break;
        }
        if (k % 5 == 0) m.model = MATERIAL_MODEL_LAMBERT;
        materials.push_back(m);
    }
    // Grazing and exactly tangent directions, both sides, and the special pairs wi = wo, wi = -wo.
    std::vector<glm::vec3> dirs;
    for (float z : {1.0f, 0.5f, 1e-3f, 1e-7f, 1e-20f, 0.0f, -0.0f, -1e-7f, -0.5f, -1.0f}) {
        float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
        dirs.push_back(glm::vec3(r, 0.0f, z));
        dirs.push_back(glm::vec3(0.0f, r, z));
        dirs.push_back(glm::vec3(-r * 0.6f, r * 0.8f, z));
    }
    std::vector<glm::vec3> us = {glm::vec3(0.0f), glm::vec3(0.99999994f), glm::vec3(0.5f),
                                 glm::vec3(0.0f, 0.99999994f, 0.0f),
                                 glm::vec3(0.99999994f, 0.0f, 0.5f)};
    int failures = 0;
    for (const Material& m : materials) {
        for (bool compensation : {false, true}) {
            BsdfParams p = makeBsdfParams(m, compensation);
            for (glm::vec3 wo : dirs) {
                for (glm::vec3 u : us) {
                    checkAll(p, wo, wo, u, "wi = wo", failures);
                    checkAll(p, wo, -wo, u, "wi = -wo", failures);
                    for (glm::vec3 wi : dirs) checkAll(p, wo, wi, u, "degenerate grid", failures);
                }
            }
        }
    }
    EXPECT_EQ(failures, 0);
}

}  // namespace
}  // namespace pbr::test
