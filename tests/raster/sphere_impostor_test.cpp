// The built-in sphere's ray-cast impostor (Renderer::setSphere) against the same sphere as a
// mesh (its glTF UV sphere, loaded by file path): the same image up to the mesh's facets, edges
// antialiased by 4x MSAA, the background filling exactly what the sphere leaves uncovered, and
// the hull's fallbacks (eye near or inside the sphere, an off-centre target, no MSAA).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "core/camera.h"
#include "core/paths.h"
#include "raster/sphere_impostor.h"
#include "raster_test_util.h"

namespace pbr::test {
namespace {

const std::string& uvSpherePath() {
    static const std::string path = (assetsDir() / "models" / "sphere.gltf").string();
    return path;
}

struct Pair {
    Image impostor, mesh;
};

Pair renderBoth(const Scene& scene, const raster::RenderSettings& settings = {}) {
    RasterFixture f(scene.environment, "sphere");
    Pair p;
    p.impostor = f.renderer->render(scene, settings);
    f.renderer->loadModel(uvSpherePath());
    p.mesh = f.renderer->render(scene, settings);
    return p;
}

int partialPixels(const Image& image) {
    int n = 0;
    for (const glm::vec4& p : image.pixels) n += (p.a > 0.0f && p.a < 1.0f) ? 1 : 0;
    return n;
}

// The analytic sphere and its UV mesh shade alike: the same frame convention (an anisotropic
// lobe turns with the tangent) and the same shading code. Measured relMAE (impostor against
// mesh, 128x128, studio): red_plastic 0.0034, brushed_steel 0.0044; coverage ratio 1.00023 (the
// mesh's silhouette is an inscribed polygon). The limits are 2x those; the impostor's tangent
// turned by 90 degrees measured brushed_steel 0.90.
TEST(SphereImpostor, MatchesTheUvSphereMesh) {
    const struct {
        const char* preset;
        double limit;
    } cases[] = {{"red_plastic", 0.007}, {"brushed_steel", 0.009}};
    for (const auto& c : cases) {
        Scene scene = canonicalScene(c.preset, "studio", 128);
        Pair p = renderBoth(scene);
        double relMae = relativeMae(p.impostor, p.mesh);
        double coverage = coverageSum(p.impostor) / coverageSum(p.mesh);
        std::printf("%s: relMAE impostor vs mesh %.4f, coverage ratio %.5f\n", c.preset, relMae,
                    coverage);
        EXPECT_LT(relMae, c.limit) << c.preset;
        EXPECT_NEAR(coverage, 1.0, 0.001) << c.preset;
    }
}

// Edges are antialiased: silhouette pixels take the fraction of their 4 samples the sphere
// covers, about as many pixels as along the mesh's edge (measured: 264 impostor, 262 mesh); and
// the pixels that both leave uncovered (5472 of 16384; the disc is 10771) are the background
// composite's alone: the impostor leaves their coverage 0. They differ from the
// mesh render's by float rounding only (measured 1.75e-5 relative at most: the depth planes,
// from the exact radius 1 instead of the mesh's bounding sqrt(3), change the background's
// inverse matrix), where a sample shaded by the sphere would differ by its whole radiance.
TEST(SphereImpostor, EdgesAreAntialiasedAndTheBackgroundFillsTheRest) {
    Scene scene = canonicalScene("red_plastic", "studio", 128);
    Pair p = renderBoth(scene);
    int impostorEdge = partialPixels(p.impostor), meshEdge = partialPixels(p.mesh);
    std::printf("partially covered pixels: impostor %d, mesh %d\n", impostorEdge, meshEdge);
    EXPECT_GT(impostorEdge, 200);
    EXPECT_NEAR(impostorEdge, meshEdge, 0.1 * meshEdge);
    int background = 0;
    float worst = 0.0f;
    for (size_t k = 0; k < p.impostor.pixels.size(); ++k) {
        const glm::vec4 a = p.impostor.pixels[k], b = p.mesh.pixels[k];
        // 4 samples per pixel: coverage is a multiple of 1/4.
        EXPECT_FLOAT_EQ(a.a * 4.0f, std::round(a.a * 4.0f)) << "pixel " << k;
        if (a.a == 0.0f && b.a == 0.0f) {
            ++background;
            for (int c = 0; c < 3; ++c)
                worst = std::max(worst, std::abs(a[c] - b[c]) / std::max(b[c], 1e-6f));
        }
    }
    std::printf("background pixels %d, largest relative difference %.3g\n", background,
                static_cast<double>(worst));
    EXPECT_GT(background, 5000);
    EXPECT_LT(worst, 1e-4f);
}

// Transparent background: (0, 0, 0, 0) outside the silhouette, alpha = coverage at the edge.
TEST(SphereImpostor, TransparentBackgroundIsZeroOutside) {
    Scene scene = canonicalScene("red_plastic", "studio", 64);
    scene.view.background.kind = BackgroundKind::Transparent;
    RasterFixture f("studio", "sphere");
    Image image = f.renderer->render(scene);
    EXPECT_EQ(image.at(0, 0), glm::vec4(0.0f));
    EXPECT_EQ(image.at(63, 63), glm::vec4(0.0f));
    EXPECT_FLOAT_EQ(image.at(32, 32).a, 1.0f);
    EXPECT_GT(image.at(32, 32).r, 0.0f);
}

// Without MSAA each pixel is its centre's ray: covered or not (an uncovered fragment of the hull
// is discarded). The disc's area stays within 0.3% of the
// analytic 10771 pixels (measured 10764; a pixel more of radius is 3.4%).
TEST(SphereImpostor, WithoutMsaaCoverageIsThePixelCentresRay) {
    Scene scene = canonicalScene("red_plastic", "studio", 128);
    RasterFixture f("studio", "sphere");
    raster::RenderSettings settings;
    settings.msaaSamples = 1;
    Image image = f.renderer->render(scene, settings);
    int covered = 0;
    for (const glm::vec4& p : image.pixels) {
        EXPECT_TRUE(p.a == 0.0f || p.a == 1.0f);
        covered += p.a == 1.0f ? 1 : 0;
    }
    double d = static_cast<double>(scene.camera.distance);
    double halfFov = 0.5 * static_cast<double>(glm::radians(scene.camera.fovYDeg));
    double radiusPx = std::tan(std::asin(1.0 / d)) / std::tan(halfFov) * 0.5 * 128.0;
    double analytic = M_PI * radiusPx * radiusPx;
    std::printf("1x coverage %d px, analytic %.1f\n", covered, analytic);
    EXPECT_NEAR(covered / analytic, 1.0, 0.003);
}

// The hull's cases: an off-centre target (the square in the silhouette plane projects to a
// general quadrilateral; coverage as the mesh's, measured ratio 1.00028), the eye just outside
// the sphere and inside it (the whole viewport: every pixel covered, finite radiance).
TEST(SphereImpostor, HullHoldsTheSilhouetteFromAnyEye) {
    Scene scene = canonicalScene("red_plastic", "studio", 64);
    scene.camera.target = glm::vec3(0.7f, -0.4f, 0.2f);
    scene.camera.azimuthDeg = 35.0f;
    scene.camera.elevationDeg = 20.0f;
    Pair p = renderBoth(scene);
    double ratio = coverageSum(p.impostor) / coverageSum(p.mesh);
    std::printf("off-centre target: coverage ratio impostor / mesh %.5f\n", ratio);
    EXPECT_NEAR(ratio, 1.0, 0.003);

    RasterFixture f("studio", "sphere");
    for (float distance : {1.02f, 0.5f}) {
        Scene near = canonicalScene("red_plastic", "studio", 32);
        near.camera.distance = distance;
        Image image = f.renderer->render(near);
        for (const glm::vec4& px : image.pixels) {
            ASSERT_EQ(px.a, 1.0f) << "distance " << distance;
            ASSERT_TRUE(std::isfinite(px.r) && std::isfinite(px.g) && std::isfinite(px.b));
        }
    }
}

// The impostor's affine camera rays (rayBase + x rayDx + y rayDy, GL window coordinates, y up)
// are the camera's primaryRayDirection with py = h - y, at pixel centres and corners, for a
// non-square view and an orbiting eye. Measured smallest cosine 0.99999976 (float rounding); the
// bound 1 - 1e-6 still fails for half a pixel's offset (~4 mrad here, cosine 1 - 8e-6).
TEST(SphereImpostor, CameraRaysAreTheCamerasPrimaryRays) {
    OrbitCamera camera;
    camera.azimuthDeg = 40.0f;
    camera.elevationDeg = -25.0f;
    camera.distance = 3.1f;
    camera.target = glm::vec3(0.2f, -0.1f, 0.3f);
    const int w = 96, h = 64;
    const CameraFrame frame = cameraFrame(camera, w, h);
    const raster::SphereImpostor s = raster::sphereImpostor(
        frame, projectionMatrix(frame, 0.1f, 100.0f) * viewMatrix(frame), w, h);
    float worst = 1.0f;
    for (float y : {0.0f, 0.5f, 17.5f, 63.5f, 64.0f})
        for (float x : {0.0f, 0.5f, 40.25f, 95.5f, 96.0f}) {
            glm::vec3 affine = glm::normalize(s.rayBase + x * s.rayDx + y * s.rayDy);
            glm::vec3 primary = primaryRayDirection(frame, x, float(h) - y, w, h);
            worst = std::min(worst, glm::dot(affine, primary));
            EXPECT_GT(glm::dot(affine, primary), 1.0f - 1e-6f) << x << ", " << y;
        }
    std::printf("smallest cosine between the impostor's and the camera's rays: %.9f\n",
                static_cast<double>(worst));
}

}  // namespace
}  // namespace pbr::test
