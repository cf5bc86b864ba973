// Parity of shaders/shared/sphere.glsl: the unit sphere's hit and frame, which the path tracer
// traces (src/trace/geometry.h) and the rasterizer's impostor ray-casts
// (shaders/raster/sphere.frag), evaluated for 128 x 128 random rays on the GPU (OSMesa) and in
// C++ (src/core/shading.h).
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "float_pass.h"

#include "core/rng.h"
#include "core/shading.h"
#include "gl/context.h"
#include "gl/gl_objects.h"
#include "gl/program.h"

namespace pbr::test {
namespace {

constexpr int kSize = 128;

glm::vec3 randomDirection(Pcg32& rng) {
    float z = 2.0f * rng.nextFloat() - 1.0f;
    float phi = 2.0f * shading::PI * rng.nextFloat();
    float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
    return glm::vec3(r * std::cos(phi), r * std::sin(phi), z);
}

TEST(Parity, SphereHitAndFrameAgreeOnGpuAndCpu) {
    // Origins from inside the sphere (0.3) to 6 radii out, aimed at points within 1.3 of the
    // centre: 80% of the rays hit (13093), some of them near grazing.
    std::vector<glm::vec4> origins(kSize * kSize), directions(kSize * kSize);
    Pcg32 rng(hashSeed(2026, 7));
    for (size_t k = 0; k < origins.size(); ++k) {
        glm::vec3 o = (0.3f + 5.7f * rng.nextFloat()) * randomDirection(rng);
        glm::vec3 aim = 1.3f * std::cbrt(rng.nextFloat()) * randomDirection(rng);
        origins[k] = glm::vec4(o, 0.0f);
        directions[k] = glm::vec4(glm::normalize(aim - o), 0.0f);
    }

    auto context = gl::createHeadlessContext(gl::Backend::OSMesa);
    gl::Program program({{GL_VERTEX_SHADER, "ibl/fullscreen.vert"},
                         {GL_FRAGMENT_SHADER, PBR_TEST_SPHERE_PARITY_FRAG}});
    program.use();
    gl::Texture inputs[2] = {uploadFloatTexture(origins, kSize),
                             uploadFloatTexture(directions, kSize)};
    for (int i = 0; i < 2; ++i) glBindTextureUnit(static_cast<GLuint>(i), inputs[i].id());
    program.set("uOrigin", 0);
    program.set("uDirection", 1);
    const std::vector<std::vector<glm::vec4>> gpu =
        drawToFloatTargets(kSize, 4, "the sphere parity targets");

    int hits = 0, hitMismatches = 0, compared = 0;
    double worstT = 0.0, worstFrame = 0.0;
    for (size_t k = 0; k < origins.size(); ++k) {
        const glm::vec3 o(origins[k]), d(directions[k]);
        const float t = shading::sphereIntersect(o, d);
        const bool hit = t > 0.0f;
        const float discriminant = shading::sphereDiscriminant(o, d);
        // sphereHit is sphereIntersect's test, on either side.
        EXPECT_EQ(shading::sphereHit(o, d), hit) << "ray " << k;
        hits += hit ? 1 : 0;
        // The two sides' dot products round differently: only rays within rounding of the
        // silhouette may disagree about the hit.
        if ((gpu[0][k].x > 0.0f) != hit || (gpu[0][k].y == 1.0f) != hit) {
            if (std::abs(discriminant) > 1e-5f) ++hitMismatches;
            continue;
        }
        // t and the frame away from grazing, where dt = d(disc) / (2 sqrt(disc)) amplifies the
        // rounding of the discriminant, and beyond 0.1 of the poles' axis, where the tangent
        // divides the normal's rounding by that distance (within 0.01 the frame differed by
        // 1.1e-5).
        const shading::SphereFrame f = shading::sphereFrame(o, d, hit ? t : 1.0f);
        if (hit && discriminant < 1e-3f) continue;
        if (f.normal.x * f.normal.x + f.normal.z * f.normal.z < 1e-2f) continue;
        ++compared;
        if (hit)
            worstT = std::max(worstT, std::abs(static_cast<double>(gpu[0][k].x - t)) /
                                          std::max(1.0, static_cast<double>(t)));
        const glm::vec3 cpu[3] = {f.normal, f.tangent, f.bitangent};
        for (int i = 0; i < 3; ++i)
            worstFrame = std::max(
                worstFrame, static_cast<double>(glm::length(glm::vec3(gpu[i + 1][k]) - cpu[i])));
        worstFrame =
            std::max(worstFrame, static_cast<double>(std::abs(gpu[1][k].w - f.position.x)));
    }
    std::printf(
        "%d of %d rays hit; %d hit disagreements off the silhouette; %d compared: t %.3g "
        "relative, frame %.3g\n",
        hits, kSize * kSize, hitMismatches, compared, worstT, worstFrame);
    // Measured: t 5.7e-7 relative (a few float ulps), frame 3.8e-6 (normal, tangent, bitangent,
    // position); the bounds are about 10x and 5x those, far below a pixel of the 720p sphere
    // (about 3e-3 of its radius).
    EXPECT_GT(hits, kSize * kSize / 2);
    EXPECT_EQ(hitMismatches, 0);
    EXPECT_LT(worstT, 5e-6);
    EXPECT_LT(worstFrame, 2e-5);
}

}  // namespace
}  // namespace pbr::test
