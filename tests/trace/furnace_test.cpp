// White-furnace tests: under a constant environment of radiance 1, a lossless surface renders
// 1.0 everywhere and a grey Lambertian its albedo; checked per pixel against the Monte Carlo
// error bar the tracer reports (k standard errors) and on the image mean.
#include <cmath>

#include <gtest/gtest.h>

#include "trace_test_util.h"

namespace pbr::test {
namespace {

// Standard errors come from the per-pixel sample variance, as for independent samples. The
// tracer's Owen-scrambled Sobol samples (path_sampler.h) are stratified: on smooth integrands
// like these their pixel-mean error is below that estimate (Owen 1997 bounds it by a small
// constant times the independent-sample error in any case).
// 5 standard errors: over the ~1000 pixels of a test the chance of a false failure with a
// correct renderer is ~1e-3 (Gaussian tail 5.7e-7 per pixel); the seeds are fixed anyway.
constexpr double kSigmas = 5.0;
// Float accumulation floor for pixels whose samples are (nearly) all equal.
constexpr double kFloor = 1e-5;

struct FurnaceStats {
    int checked = 0;
    double meanError = 0.0;  // mean of (L - expected) over checked pixels
    double meanStandardError = 0.0;
    double worstSigmas = 0.0;
    double worstError = 0.0;
};

// The clear glass floor. Roughness 0 is GGX at alpha = 1e-3 (bsdf.glsl), not a delta lobe, so
// two tiny deterministic losses remain where the sample variance is ~0: G2/G1 < 1 and normals
// whose mirror direction points below the horizon (single-scattering GGX; measured with the
// shared sampleBsdf, the first event keeps 0.9983 of the energy at mu = 0.02 and > 1 - 1e-4 for
// mu > 0.1), and Russian roulette with q ~ 1e-5 whose rare kills do not show in 64 samples.
// Measured at 1024 spp: fully covered pixels -2e-5 (sphere), -5e-5 (mesh).
// The larger loss these tests once showed was max-depth truncation, not the BSDF: GGX tilts some
// internal rays past the critical angle and total internal reflection traps them for hundreds
// of bounces (silhouette pixels lost 4.3e-3 at depth 16, 2.9e-4 at 1024, 6e-5 +- 7e-5 at 4096;
// trace_options.h).
constexpr double kGlassFloor = 2e-4;

// expected(i): pixel i's expected luminance, NaN to leave the pixel out.
// floor: an absolute allowance on top of k sigma (see each caller).
FurnaceStats checkFurnace(const TraceResult& r, const std::function<double(size_t)>& expected,
                          double floor = kFloor) {
    FurnaceStats stats;
    double sumVar = 0.0;
    for (size_t i = 0; i < r.image.pixels.size(); ++i) {
        const glm::vec4& p = r.image.pixels[i];
        if (p.a <= 0.0f) continue;
        double lum = double(shading::luminance(glm::vec3(p)));
        double want = expected(i);
        if (std::isnan(want)) continue;
        double se = r.standardError(i);
        double err = lum - want;
        EXPECT_LE(std::abs(err), kSigmas * se + floor)
            << "pixel " << i % size_t(r.image.width) << "," << i / size_t(r.image.width)
            << " L=" << lum << " expected " << want << " se " << se;
        stats.worstSigmas = std::max(stats.worstSigmas, std::abs(err) / (se + floor));
        stats.worstError = std::max(stats.worstError, std::abs(err));
        stats.meanError += err;
        sumVar += se * se;
        ++stats.checked;
    }
    stats.meanError /= stats.checked;
    stats.meanStandardError = std::sqrt(sumVar) / stats.checked;
    return stats;
}

TEST(Furnace, WhiteLambertRendersOne) {
    // Measured (32x32, 64 spp): 731 covered pixels, image-mean error -9.5e-4 with SE 1.1e-3,
    // worst pixel 2.4 sigma.
    TraceResult r = traceScene(sphereScene(lambert(1.0f), 32), constantEnvironment(1.0f), 64);
    FurnaceStats s = checkFurnace(r, [](size_t) { return 1.0; });
    std::printf("white lambert: %d pixels, mean error %.3g (se %.3g), worst %.2f sigma\n",
                s.checked, s.meanError, s.meanStandardError, s.worstSigmas);
    EXPECT_GT(s.checked, 500);
    EXPECT_LE(std::abs(s.meanError), 4.0 * s.meanStandardError + kFloor);
}

TEST(Furnace, GreyLambertRendersItsAlbedo) {
    // A covered fraction alpha of the samples sees 0.5, the rest the background's 1.
    TraceResult r = traceScene(sphereScene(lambert(0.5f), 32), constantEnvironment(1.0f), 64);
    FurnaceStats s = checkFurnace(r, [&r](size_t i) {
        double a = double(r.image.pixels[i].a);
        return 0.5 * a + (1.0 - a);
    });
    EXPECT_LE(std::abs(s.meanError), 4.0 * s.meanStandardError + kFloor);
}

TEST(Furnace, RoughWhiteMetalWithCompensationRendersOneWithinOnePercent) {
    Material m = shading::makeDefaultMaterial();
    m.baseColor = glm::vec3(1.0f);
    m.metallic = 1.0f;
    m.roughness = 1.0f;
    Scene scene = sphereScene(m, 32);
    scene.energyCompensation = true;
    TraceResult r = traceScene(scene, constantEnvironment(1.0f), 64);
    // Multiple bounces do not occur (convex sphere); the compensated lobe alone must reflect all
    // of the light. Measured: image-mean 0.9989, per pixel within 1% + 5 sigma.
    double sum = 0.0;
    int n = 0;
    for (size_t i = 0; i < r.image.pixels.size(); ++i) {
        const glm::vec4& p = r.image.pixels[i];
        if (p.a < 1.0f) continue;
        double lum = double(shading::luminance(glm::vec3(p)));
        EXPECT_NEAR(lum, 1.0, 0.01 + kSigmas * r.standardError(i)) << "pixel " << i;
        sum += lum;
        ++n;
    }
    ASSERT_GT(n, 500);
    std::printf("rough metal: mean %.5f over %d pixels\n", sum / n, n);
    EXPECT_NEAR(sum / n, 1.0, 0.01);
}

Material clearGlass() {
    Material m = shading::makeDefaultMaterial();
    m.baseColor = glm::vec3(1.0f);
    m.transmission = 1.0f;
    m.roughness = 0.0f;
    m.ior = 1.5f;
    return m;
}

TEST(Furnace, ClearGlassSphereRendersOne) {
    // Refraction in and out (and internal reflections) of a lossless dielectric: no energy made
    // or lost. Measured (32x32, 64 spp, default max depth 1024): mean error -1.5e-5 with SE
    // 1.1e-4, worst pixel 1.4 sigma.
    Scene scene = sphereScene(clearGlass(), 32);
    TraceResult r = traceScene(scene, constantEnvironment(1.0f), 64);
    FurnaceStats s = checkFurnace(
        r, [](size_t) { return 1.0; }, kGlassFloor);
    std::printf(
        "glass sphere: %d pixels, mean error %.3g (se %.3g), worst |L-E| %.3g, worst "
        "%.2f sigma\n",
        s.checked, s.meanError, s.meanStandardError, s.worstError, s.worstSigmas);
    EXPECT_LE(std::abs(s.meanError), 4.0 * s.meanStandardError + kFloor);
    // Fully covered pixels on their own, where no silhouette grazing can hide a loss.
    FurnaceStats inner = checkFurnace(
        r, [&r](size_t i) { return r.image.pixels[i].a < 1.0f ? std::nan("") : 1.0; }, kGlassFloor);
    EXPECT_LE(std::abs(inner.meanError), 4.0 * inner.meanStandardError + kFloor);
}

TEST(Furnace, MeshSphereThroughEmbreeMatchesTheFurnace) {
    // The same furnace through the Embree path: a closed UV-sphere mesh, Lambert and glass.
    // Measured glass (32 spp): mean error -4.5e-4 with SE 2.0e-4. At 512 spp the silhouette
    // pixels of the faceted mesh lose 1.4e-3 +- 1.8e-4 (interior -4e-5 +- 5e-5; 2.0e-3 before
    // the integrator fell back to the facet normal where the two disagree about the side of
    // the ray): shading normals do not conserve energy (Veach 1997 sec. 5.3). Per pixel that is far
    // inside 5 sigma, and the image-mean check below (4 SE ~ 1e-3 at 32 spp) is too coarse to
    // see it: a known limit of the mesh path, not a tolerance tuned to pass.
    auto mesh = trace::TraceGeometry::makeMesh(uvSphereMesh(64, 32));
    TraceResult white =
        traceScene(sphereScene(lambert(1.0f), 32), constantEnvironment(1.0f), 32, {}, mesh);
    checkFurnace(white, [](size_t) { return 1.0; });
    Scene scene = sphereScene(clearGlass(), 32);
    TraceResult glass = traceScene(scene, constantEnvironment(1.0f), 32, {}, mesh);
    FurnaceStats s = checkFurnace(
        glass, [](size_t) { return 1.0; }, kGlassFloor);
    std::printf(
        "glass mesh: %d pixels, mean error %.3g (se %.3g), worst |L-E| %.3g, worst "
        "%.2f sigma\n",
        s.checked, s.meanError, s.meanStandardError, s.worstError, s.worstSigmas);
    EXPECT_LE(std::abs(s.meanError), 4.0 * s.meanStandardError + kFloor);
}

}  // namespace
}  // namespace pbr::test
