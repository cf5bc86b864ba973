// Helmholtz reciprocity f(wi, wo) = f(wo, wi) for every reflection lobe and for the whole
// reflection part of the BSDF (the BTDF is not reciprocal in radiance units: eta^2 factor).
#include <gtest/gtest.h>

#include "bsdf_test_util.h"

namespace pbr::test {
namespace {

using namespace shading;

// 1e-5 relative, as the issue asks; an absolute floor of 1e-6 keeps values that are 0 up to
// float rounding (f ~ 1e-9 at grazing) from dividing by nothing.
void expectReciprocal(const std::function<glm::vec3(glm::vec3, glm::vec3)>& f, const char* lobe) {
    Pcg32 rng(hashSeed(std::hash<std::string>{}(lobe)));
    int failures = 0;
    for (int i = 0; i < 200000; ++i) {
        glm::vec3 a = randomDirection(rng), b = randomDirection(rng);
        a.z = std::abs(a.z);
        b.z = std::abs(b.z);
        glm::vec3 fab = f(a, b), fba = f(b, a);
        for (int c = 0; c < 3; ++c) {
            float scale = std::max(std::abs(fab[c]), std::abs(fba[c]));
            if (std::abs(fab[c] - fba[c]) > 1e-5f * scale + 1e-6f && failures++ < 5)
                ADD_FAILURE() << lobe << ": f(a,b) = " << fab[c] << " f(b,a) = " << fba[c];
        }
    }
    EXPECT_EQ(failures, 0) << lobe;
}

glm::vec3 halfVector(glm::vec3 wo, glm::vec3 wi) {
    return glm::normalize(wo + wi);
}

TEST(Reciprocity, EveryReflectionLobe) {
    expectReciprocal([](glm::vec3, glm::vec3) { return glm::vec3(Fd_Lambert()); }, "lambert");
    expectReciprocal(
        [](glm::vec3 o, glm::vec3 i) {
            return glm::vec3(Fd_Burley(o.z, i.z, halfAngleCosine(o, i), 0.7f));
        },
        "burley");
    expectReciprocal(
        [](glm::vec3 o, glm::vec3 i) {
            return glm::vec3(Fd_SubsurfaceHK(o.z, i.z, halfAngleCosine(o, i), 0.7f));
        },
        "subsurface");
    expectReciprocal(
        [](glm::vec3 o, glm::vec3 i) {
            return evalSheen(glm::vec3(1.0f, 0.5f, 0.2f), halfAngleCosine(o, i));
        },
        "sheen");
    expectReciprocal(
        [](glm::vec3 o, glm::vec3 i) {
            return evalSpecularGGX(o, i, halfVector(o, i), glm::vec3(0.9f, 0.6f, 0.3f), 0.3f,
                                   0.08f);
        },
        "ggx anisotropic");
    expectReciprocal(
        [](glm::vec3 o, glm::vec3 i) {
            return glm::vec3(evalClearcoat(o, i, halfVector(o, i), 0.05f));
        },
        "clearcoat");
    expectReciprocal(
        [](glm::vec3 o, glm::vec3 i) { return glm::vec3(evalDielectric(o, i, 1.5f, 0.2f, 0.4f)); },
        "dielectric reflection");
}

TEST(Reciprocity, WholeReflectionBsdf) {
    Pcg32 rng(99);
    for (int k = 0; k < 50; ++k) {
        Material m = randomMaterial(rng);
        BsdfParams p = makeBsdfParams(m, k % 2 == 0);
        expectReciprocal([&](glm::vec3 o, glm::vec3 i) { return evalBsdf(p, o, i); }, "disney");
    }
}

}  // namespace
}  // namespace pbr::test
