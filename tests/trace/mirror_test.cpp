// A perfect mirror sphere (roughness 0, metallic 1, white: F = 1) shows the environment in the
// reflected direction: each fully covered pixel matches the pixel average of the analytic
// reflection lookup (8x8 stratified positions, the same bilinear filter).
#include <cmath>

#include <gtest/gtest.h>

#include "core/camera.h"
#include "trace/environment_map.h"
#include "trace_test_util.h"

namespace pbr::test {
namespace {

TEST(Mirror, MatchesTheAnalyticReflectionPerPixel) {
    // A smooth map with structure in every direction.
    Image env = proceduralEnvironment(128, 64, [](glm::vec3 d) {
        return glm::vec3(0.6f + 0.4f * d.x, 0.5f + 0.4f * d.y, 0.5f + 0.3f * d.z * d.x);
    });
    trace::EnvironmentMap map(env);
    Material m = shading::makeDefaultMaterial();
    m.baseColor = glm::vec3(1.0f);
    m.metallic = 1.0f;
    m.roughness = 0.0f;
    const int size = 24;
    Scene scene = sphereScene(m, size);
    scene.environmentRotationDeg = 30.0f;  // exercises the shared rotateY convention too
    const int spp = 64;
    TraceResult r = traceScene(scene, env, spp);
    CameraFrame camera = cameraFrame(scene.camera, size, size);
    const float rotation = glm::radians(scene.environmentRotationDeg);
    int checked = 0;
    double worst = 0.0;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            glm::vec3 ref(0.0f);
            bool allHit = true;
            constexpr int kGrid = 8;
            for (int j = 0; j < kGrid; ++j)
                for (int i = 0; i < kGrid; ++i) {
                    glm::vec3 d =
                        primaryRayDirection(camera, float(x) + (float(i) + 0.5f) / kGrid,
                                            float(y) + (float(j) + 0.5f) / kGrid, size, size);
                    trace::Ray ray{camera.eye, d};
                    trace::RayHit hit;
                    trace::SphereGeometry sphere;
                    if (!sphere.intersect(ray, 1e30f, hit)) {
                        allHit = false;
                        continue;
                    }
                    glm::vec3 n = glm::normalize(camera.eye + hit.t * d);
                    glm::vec3 reflected = glm::reflect(d, n);
                    ref += map.lookup(shading::rotateY(reflected, -rotation));
                }
            const glm::vec4& p = r.image.at(x, y);
            if (!allHit || p.a < 1.0f) continue;
            ref /= float(kGrid * kGrid);
            double se = r.standardError(size_t(y) * size + size_t(x));
            double lum = double(shading::luminance(glm::vec3(p)));
            double want = double(shading::luminance(ref));
            // 5 standard errors of the tracer's pixel mean; 2e-3 for the reference's own 8x8
            // quadrature and the alpha = 1e-3 GGX lobe (measured worst excess: see output).
            EXPECT_NEAR(lum, want, 5.0 * se + 2e-3) << "pixel " << x << "," << y;
            worst = std::max(worst, std::abs(lum - want));
            ++checked;
        }
    EXPECT_GT(checked, 250);
    std::printf("mirror: %d pixels, worst |difference| %.4g\n", checked, worst);
}

}  // namespace
}  // namespace pbr::test
