// The anisotropic GGX lobe's read (ibl_shading.glsl, PBR_ANISOTROPIC): the renderer compiles it
// for alphaX != alphaY only, and it mixes the elliptical read of isotropic lobes into its line of
// visible-normal taps by the lobe's elongation, so a vanishing anisotropy must give the isotropic
// image (no jump where the variant switches).
#include <cstdio>

#include <gtest/gtest.h>

#include "core/material_io.h"
#include "raster_test_util.h"

namespace pbr::test {
namespace {

Image renderBrushedSteel(RasterFixture& f, const char* anisotropic) {
    Scene scene = canonicalScene("brushed_steel", "studio", 64);
    applyMaterialOverride(scene.material, std::string("anisotropic=") + anisotropic);
    return f.renderer->render(scene);
}

TEST(AnisotropicLobe, VanishingAnisotropyGivesTheIsotropicImage) {
    RasterFixture f("studio", "sphere");
    Image isotropic = renderBrushedSteel(f, "0");
    Image weak = renderBrushedSteel(f, "0.002");  // elongation 0.0018
    Image strong = renderBrushedSteel(f, "0.8");
    double weakChange = relativeMae(weak, isotropic);
    double strongChange = relativeMae(strong, isotropic);
    std::printf("relMAE against anisotropic 0: 0.002 %.5f, 0.8 %.4f\n", weakChange, strongChange);
    // Measured 0.00093 (the alphas' own 0.1% change); the line of taps alone (kAnisoLineFade
    // -1..0) reads the round lobe as a streak: 0.355 against the isotropic image.
    EXPECT_LT(weakChange, 0.005);
    // Measured 0.530: the same statistic does see the anisotropic lobe.
    EXPECT_GT(strongChange, 0.1);
}

}  // namespace
}  // namespace pbr::test
