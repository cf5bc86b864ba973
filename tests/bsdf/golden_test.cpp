// Golden values: evalBsdf and pdfBsdf for fixed inputs, recorded from this implementation when
// it passed the physics tests above. They catch *unintended* change; a deliberate change to the
// BSDF re-records them (run with PBR_PRINT_GOLDEN=1 and paste the printed table).
#include <cstdio>
#include <cstdlib>

#include <gtest/gtest.h>

#include "bsdf_test_util.h"

namespace pbr::test {
namespace {

using namespace shading;

struct GoldenInput {
    int preset;  // index into goldenMaterials()
    glm::vec3 wo, wi;
};

std::vector<Material> goldenMaterials() {
    std::vector<Material> ms(6, makeDefaultMaterial());
    ms[0].baseColor = glm::vec3(0.8f, 0.05f, 0.05f);
    ms[0].roughness = 0.35f;
    ms[1].metallic = 1.0f;
    ms[1].baseColor = glm::vec3(1.0f, 0.766f, 0.336f);
    ms[1].roughness = 0.15f;
    ms[2].metallic = 0.6f;
    ms[2].roughness = 0.4f;
    ms[2].clearcoat = 1.0f;
    ms[2].clearcoatGloss = 0.95f;
    ms[3].roughness = 1.0f;
    ms[3].sheen = 1.0f;
    ms[3].subsurface = 1.0f;
    ms[4].transmission = 1.0f;
    ms[4].roughness = 0.3f;
    ms[5].metallic = 1.0f;
    ms[5].roughness = 0.35f;
    ms[5].anisotropic = 0.8f;
    return ms;
}

std::vector<GoldenInput> goldenInputs() {
    std::vector<GoldenInput> inputs;
    Pcg32 rng(4242);
    for (int preset = 0; preset < 6; ++preset) {
        for (int i = 0; i < 4; ++i) {
            glm::vec3 wo = randomDirection(rng), wi = randomDirection(rng);
            wo.z = std::abs(wo.z);
            if (i < 3 || preset != 4) wi.z = std::abs(wi.z);  // glass also gets a refraction pair
            inputs.push_back({preset, wo, wi});
        }
    }
    return inputs;
}

// {f.r, f.g, f.b, pdf} per input, energy compensation on.
const float kGolden[][4] = {
#include "golden_values.inc"
};

TEST(Golden, EvalAndPdfUnchanged) {
    std::vector<Material> materials = goldenMaterials();
    std::vector<GoldenInput> inputs = goldenInputs();
    bool print = std::getenv("PBR_PRINT_GOLDEN") != nullptr;
    ASSERT_EQ(sizeof(kGolden) / sizeof(kGolden[0]), inputs.size());
    for (size_t i = 0; i < inputs.size(); ++i) {
        BsdfParams p = makeBsdfParams(materials[static_cast<size_t>(inputs[i].preset)], true);
        glm::vec3 f = evalBsdf(p, inputs[i].wo, inputs[i].wi);
        float pdf = pdfBsdf(p, inputs[i].wo, inputs[i].wi);
        if (print) std::printf("    {%.9gf, %.9gf, %.9gf, %.9gf},\n", f.x, f.y, f.z, pdf);
        float got[4] = {f.x, f.y, f.z, pdf};
        for (int c = 0; c < 4; ++c) {
            // 1e-5 relative: float rounding differences between compilers stay below 1e-6
            // relative on these well-conditioned inputs; any real change is far larger.
            EXPECT_NEAR(got[c], kGolden[i][c], 1e-5f * std::abs(kGolden[i][c]) + 1e-9f)
                << "input " << i << " component " << c;
        }
    }
}

}  // namespace
}  // namespace pbr::test
