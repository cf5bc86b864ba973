// The refined frame (RenderSettings::refinePasses, shaders/raster/refined_specular.glsl): it
// conserves energy under the furnace as the live frame does, leaves the lobes it does not sample
// alone, and is as deterministic. Its accuracy against the path tracer is the reference table's
// refined half (tests/reference).
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "raster_test_util.h"

namespace pbr::test {
namespace {

raster::RenderSettings refined(int passes) {
    raster::RenderSettings settings;
    settings.refinePasses = passes;
    return settings;
}

double worstDeviationFromOne(const Image& image) {
    double worst = 0.0;
    for (const glm::vec4& p : image.pixels) {
        if (p.a < 1.0f) continue;
        for (int c = 0; c < 3; ++c)
            worst = std::max(worst, std::abs(static_cast<double>(p[c]) - 1.0));
    }
    return worst;
}

// A white metal under the uniform environment: the sampled single scattering plus the
// Kulla-Conty lobe (whose albedo the table's E sets) is 1 wherever the 1024-sample estimate of E
// agrees with the table's. Measured worst pixel (64x64, every wholly covered pixel): 0.0038 at
// roughness 0.3, 0.0025 at 0.6, 0.0031 at 1. Bound 0.01, the furnace target; without
// the multiple-scattering lobe the same sphere is > 10% dark (render_test.cpp), and a sampled
// lobe that lost or doubled samples (a wrong pdf, a pass read twice) would be far off.
TEST(RasterRefine, FurnaceWhiteMetalStaysOne) {
    RasterFixture f("furnace", "sphere");
    for (const char* roughness : {"roughness=0.3", "roughness=0.6", "roughness=1"}) {
        Scene scene = canonicalScene("red_plastic", "furnace", 64);
        scene.material = shading::makeDefaultMaterial();
        applyMaterialOverride(scene.material, "baseColor=1,1,1");
        applyMaterialOverride(scene.material, "metallic=1");
        applyMaterialOverride(scene.material, roughness);
        Image image = f.renderer->render(scene, refined(raster::kRefinePasses));
        EXPECT_LT(worstDeviationFromOne(image), 0.01) << roughness;
    }
}

// The refinement samples the GGX and clearcoat lobes only: a Lambertian material has neither,
// so its refined frame is the live frame, bit for bit (the mean of identical passes).
TEST(RasterRefine, LambertianIsTheLiveFrame) {
    RasterFixture f("studio", "sphere");
    Scene scene = canonicalScene("red_plastic", "studio", 48);
    applyMaterialOverride(scene.material, "model=lambert");
    Image live = f.renderer->render(scene);
    Image refinedImage = f.renderer->render(scene, refined(8));
    EXPECT_EQ(meanAbsDifference(live, refinedImage), 0.0);
}

// The passes split one point set (refined_specular.glsl): the refined frame of a glossy metal
// differs from the live split sum, two refinements are bit-identical, and 4 passes of 256
// samples give the 64 passes' image to float rounding (a pass that read another's points, or
// a mean that weighted passes unequally, would not). Measured mean |difference| of the radiance
// (copper, studio, 48x48): live vs refined 0.201, 4 vs 64 passes 1.7e-7; the bounds are a
// tenth of the first and about 60 times the second (a summation order of another driver).
TEST(RasterRefine, PassesSplitOnePointSet) {
    RasterFixture f("studio", "sphere");
    Scene scene = canonicalScene("copper", "studio", 48);
    Image live = f.renderer->render(scene);
    Image full = f.renderer->render(scene, refined(raster::kRefinePasses));
    Image again = f.renderer->render(scene, refined(raster::kRefinePasses));
    Image split = f.renderer->render(scene, refined(4));
    EXPECT_EQ(meanAbsDifference(full, again), 0.0);
    EXPECT_GT(meanAbsDifference(live, full), 0.02);
    EXPECT_LT(meanAbsDifference(split, full), 1e-5);
    // Coverage is the live frame's: only the shading is refined.
    for (size_t k = 0; k < live.pixels.size(); ++k) ASSERT_EQ(live.pixels[k].a, full.pixels[k].a);
}

}  // namespace
}  // namespace pbr::test
