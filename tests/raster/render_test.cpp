// Render smoke tests: coverage against the sphere's analytic silhouette, every Disney parameter
// visibly changes the image, the furnace cases, and bit-identical repeated renders.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <gtest/gtest.h>

#include "core/camera.h"
#include "raster_test_util.h"

namespace pbr::test {
namespace {

TEST(RasterRender, CoverageMatchesTheSphereSilhouette) {
    RasterFixture f("studio", "sphere");
    Scene scene = canonicalScene("red_plastic", "studio", 128);
    Image image = f.renderer->render(scene);
    // A unit sphere at distance d subtends a cone of half-angle asin(1/d); its image is a disc of
    // radius tan(asin(1/d)) / tan(fov/2) half-heights.
    float d = scene.camera.distance;
    float tanHalf = std::tan(glm::radians(scene.camera.fovYDeg) * 0.5f);
    double radiusPx =
        static_cast<double>(std::tan(std::asin(1.0f / d)) / tanHalf) * 0.5 * scene.view.height;
    double analytic = M_PI * radiusPx * radiusPx;
    double measured = coverageSum(image);
    std::printf("coverage %.2f px, analytic %.2f px, ratio %.5f\n", measured, analytic,
                measured / analytic);
    // Measured ratio 1.00010 (the ray-cast sphere's exact silhouette, which 4x MSAA quantises;
    // the 128-segment UV mesh, an inscribed polygon, gave 0.99987); 0.1% allows that, while one
    // pixel of error in the 58.6-pixel radius (a wrong fov, distance, aspect or pixel-centre
    // convention) moves the area by 3.4%.
    EXPECT_NEAR(measured / analytic, 1.0, 0.001)
        << "measured " << measured << " analytic " << analytic;
    // Coverage is 1 at the centre, 0 in the corner.
    EXPECT_FLOAT_EQ(image.at(64, 64).a, 1.0f);
    EXPECT_FLOAT_EQ(image.at(0, 0).a, 0.0f);
}

TEST(RasterRender, RepeatedRendersAreBitIdentical) {
    RasterFixture f("studio", "sphere");
    Scene scene = canonicalScene("car_paint", "studio", 64);
    Image a = f.renderer->render(scene);
    Image b = f.renderer->render(scene);
    ASSERT_EQ(a.pixels.size(), b.pixels.size());
    EXPECT_EQ(0,
              std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(glm::vec4)));
    // And a fresh context gives the same bits.
    RasterFixture g("studio", "sphere");
    Image c = g.renderer->render(scene);
    EXPECT_EQ(0,
              std::memcmp(a.pixels.data(), c.pixels.data(), a.pixels.size() * sizeof(glm::vec4)));
}

struct ParameterCase {
    const char* context;     // overrides that make the parameter matter ("" = none)
    const char* assignment;  // the parameter moved away from its default
};

double meanRadiance(const Image& image) {
    double sum = 0.0;
    for (const glm::vec4& p : image.pixels) sum += static_cast<double>(p.r + p.g + p.b) / 3.0;
    return sum / static_cast<double>(image.pixels.size());
}

// Each Disney parameter moved away from its default (shared makeDefaultMaterial: a grey
// dielectric at roughness 0.5) must change the image by at least 1% of its mean radiance
// (the smallest measured changes: sheenTint 1.5%, sheen 1.8%; the others 5% to 356%; see the
// printed numbers).
TEST(RasterRender, EveryDisneyParameterChangesTheImage) {
    RasterFixture f("studio", "sphere");
    const ParameterCase cases[] = {
        {"", "baseColor=0.8,0.2,0.1"},
        {"", "metallic=1"},
        {"", "roughness=0.1"},
        {"", "specular=1"},
        {"baseColor=0.8,0.2,0.1;roughness=0.2", "specularTint=1"},
        {"metallic=1;roughness=0.4", "anisotropic=1"},
        {"", "sheen=1"},
        {"sheen=1;baseColor=0.8,0.2,0.1", "sheenTint=0"},
        {"", "clearcoat=1"},
        {"clearcoat=1", "clearcoatGloss=0"},
        {"", "subsurface=1"},
        {"", "transmission=1"},
        {"transmission=1;roughness=0.1", "ior=2.5"},
        {"", "model=lambert"},
    };
    for (const ParameterCase& c : cases) {
        Scene scene = canonicalScene("red_plastic", "studio", 64);
        scene.view.background.kind = BackgroundKind::Transparent;
        scene.material = shading::makeDefaultMaterial();
        std::string context = c.context;
        for (size_t start = 0; !context.empty() && start <= context.size();) {
            size_t end = context.find(';', start);
            if (end == std::string::npos) end = context.size();
            applyMaterialOverride(scene.material, context.substr(start, end - start));
            start = end + 1;
        }
        Image before = f.renderer->render(scene);
        applyMaterialOverride(scene.material, c.assignment);
        Image after = f.renderer->render(scene);
        double change = meanAbsDifference(before, after) / meanRadiance(before);
        std::printf("%-40s -> %-22s relative change %.4f\n", c.context, c.assignment, change);
        EXPECT_GT(change, 0.01) << c.assignment;
    }
}

// Furnace (issue 3): under constant radiance 1, a white, fully rough metal (F0 = 1) reflects
// everything once energy compensation adds the multiple-scattering lobe, and a white
// Lambertian sphere shows its albedo.
double maxDeviationFromOne(const Image& image, float albedo) {
    double worst = 0.0;
    for (const glm::vec4& p : image.pixels) {
        if (p.a < 1.0f) continue;  // interior pixels only: edges mix in the background
        for (int c = 0; c < 3; ++c)
            worst = std::max(worst, std::abs(static_cast<double>(p[c] / albedo) - 1.0));
    }
    return worst;
}

TEST(RasterRender, FurnaceRoughWhiteMetalIsUniformOne) {
    RasterFixture f("furnace", "sphere");
    Scene scene = canonicalScene("red_plastic", "furnace", 64);
    scene.material = shading::makeDefaultMaterial();
    applyMaterialOverride(scene.material, "baseColor=1,1,1");
    applyMaterialOverride(scene.material, "metallic=1");
    applyMaterialOverride(scene.material, "roughness=1");
    Image image = f.renderer->render(scene);
    EXPECT_LT(maxDeviationFromOne(image, 1.0f), 0.01);
    scene.energyCompensation = false;
    Image uncompensated = f.renderer->render(scene);
    // Without the Kulla-Conty lobe, single-scattering GGX at alpha 1 loses > 10% at normal
    // incidence and more toward the rim: the test above is not passed trivially.
    EXPECT_GT(maxDeviationFromOne(uncompensated, 1.0f), 0.1);
}

TEST(RasterRender, FurnaceLambertianShowsItsAlbedo) {
    RasterFixture f("furnace", "sphere");
    Scene scene = canonicalScene("red_plastic", "furnace", 64);
    scene.material = shading::makeDefaultMaterial();
    applyMaterialOverride(scene.material, "model=lambert");
    applyMaterialOverride(scene.material, "baseColor=0.7,0.7,0.7");
    Image image = f.renderer->render(scene);
    EXPECT_LT(maxDeviationFromOne(image, 0.7f), 0.01);
}

// The background is composited behind the resolved model (Renderer::draw): over a solid colour
// c each pixel is the transparent render's premultiplied radiance plus (1 - alpha) c, and alpha
// stays the coverage, on the sphere impostor (no depth test) and on a mesh (depth-tested), at 4x
// MSAA and without. Measured difference 0 on llvmpipe (its blend rounds as this C++ does); the
// bound 1e-6 leaves a fused multiply-add's rounding to another driver, where a wrong blend
// factor or an overwritten alpha is off by a whole c or a whole coverage step.
TEST(RasterRender, BackgroundIsCompositedBehindTheCoverage) {
    const glm::vec3 color(0.25f, 0.5f, 2.0f);
    for (const char* model : {"sphere", "shaderball"}) {
        RasterFixture f("studio", model);
        for (int samples : {4, 1}) {
            Scene scene = canonicalScene("red_plastic", "studio", 96);
            raster::RenderSettings settings;
            settings.msaaSamples = samples;
            scene.view.background.kind = BackgroundKind::Transparent;
            Image alone = f.renderer->render(scene, settings);
            scene.view.background.kind = BackgroundKind::Color;
            scene.view.background.color = color;
            Image composite = f.renderer->render(scene, settings);
            int partial = 0, empty = 0;
            float worst = 0.0f;
            for (size_t k = 0; k < alone.pixels.size(); ++k) {
                const glm::vec4 a = alone.pixels[k], b = composite.pixels[k];
                ASSERT_EQ(a.a, b.a) << model << " " << samples << "x, pixel " << k;
                partial += a.a > 0.0f && a.a < 1.0f ? 1 : 0;
                empty += a.a == 0.0f ? 1 : 0;
                const glm::vec3 expected = glm::vec3(a) + (1.0f - a.a) * color;
                for (int c = 0; c < 3; ++c)
                    worst = std::max(worst,
                                     std::abs(b[c] - expected[c]) / std::max(expected[c], 1e-6f));
            }
            std::printf(
                "%s %dx: %d edge pixels, %d background pixels, largest relative "
                "difference %.3g\n",
                model, samples, partial, empty, static_cast<double>(worst));
            if (samples > 1) {
                EXPECT_GT(partial, 100) << model;
            }
            EXPECT_GT(empty, 1000) << model;
            EXPECT_LT(worst, 1e-6f) << model << " " << samples << "x";
        }
    }
}

}  // namespace
}  // namespace pbr::test
