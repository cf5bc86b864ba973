// The shared direction -> equirect uv mapping (equirectUvFromDirection, polynomial atan2 for both
// angles; used by the rasterizer's stages and the path tracer alike) against the true uv in
// double, and against the float libm atan2/acos form it replaced: it must address the same point
// of the map to well below a texel.
#include <cmath>

#include <gtest/gtest.h>

#include "core/rng.h"
#include "core/shading.h"
#include "trace_test_util.h"

namespace pbr::test {
namespace {

TEST(EquirectMapping, Atan2MatchesLibmToFloatPrecision) {
    Pcg32 rng(7);
    double maxError = 0.0;
    for (int i = 0; i < 1000000; ++i) {
        float y = 2.0f * rng.nextFloat() - 1.0f;
        float x = 2.0f * rng.nextFloat() - 1.0f;
        double e =
            std::abs(double(shading::equirectAtan2(y, x)) - std::atan2(double(y), double(x)));
        maxError = std::max(maxError, e);
    }
    std::printf("equirectAtan2: max error %.3g rad\n", maxError);
    // Measured 3.0e-7 rad: the polynomial's 1.4e-7 plus the rounding of pi - a (ulp(pi) 2.4e-7).
    // Bound 2x.
    EXPECT_LT(maxError, 6e-7);
    EXPECT_EQ(shading::equirectAtan2(0.0f, 0.0f), 0.0f);
    EXPECT_EQ(shading::equirectAtan2(0.0f, 1.0f), 0.0f);
    EXPECT_NEAR(shading::equirectAtan2(1.0f, 0.0f), 0.5f * shading::PI, 1e-7f);
    EXPECT_NEAR(shading::equirectAtan2(0.0f, -1.0f), shading::PI, 1e-7f);
    EXPECT_NEAR(shading::equirectAtan2(-1.0f, -1.0f), -0.75f * shading::PI, 3e-7f);
}

TEST(EquirectMapping, UvIsWithinFloatPrecisionOfTheTrueUv) {
    // Both mappings against the exact uv of the same float direction, in double: theta from
    // atan2(sqrt(x^2 + z^2), y), which has no ill-conditioning anywhere.
    Pcg32 rng(11);
    double fastU = 0.0, fastV = 0.0, exactU = 0.0, exactV = 0.0, differenceU = 0.0;
    auto seamDistance = [](double a, double b) {
        double d = std::abs(a - b);
        return std::min(d, 1.0 - d);  // u = 0 and u = 1 are the same seam
    };
    for (int i = 0; i < 1000000; ++i) {
        glm::vec3 d = glm::normalize(uniformSphere(rng.nextFloat(), rng.nextFloat()));
        double x = d.x, y = d.y, z = d.z;
        double u = 0.5 + std::atan2(x, -z) / (2.0 * M_PI);
        double v = std::atan2(std::sqrt(x * x + z * z), y) / M_PI;
        glm::vec2 exact(0.5f + std::atan2(d.x, -d.z) / shading::TWO_PI,
                        std::acos(glm::clamp(d.y, -1.0f, 1.0f)) / shading::PI);  // libm, float
        glm::vec2 fast = shading::equirectUvFromDirection(d);
        fastU = std::max(fastU, seamDistance(fast.x, u));
        fastV = std::max(fastV, std::abs(fast.y - v));
        exactU = std::max(exactU, seamDistance(exact.x, u));
        exactV = std::max(exactV, std::abs(exact.y - v));
        differenceU = std::max(differenceU, seamDistance(fast.x, exact.x));
    }
    std::printf(
        "equirect uv error, shared: u %.3g v %.3g; libm atan2/acos: u %.3g v %.3g; shared - libm "
        "u %.3g\n",
        fastU, fastV, exactU, exactV, differenceU);
    // Measured: shared u 7.8e-8, v 1.1e-7; libm u 9.2e-8, v 1.4e-5 (acos(y) near the poles, where
    // the float y has lost the angle's low bits); shared - libm in u 1.2e-7 (two ulps of u in
    // [0.5, 1)). So the shared form is as close to the true uv as the libm one in u and closer in
    // v: at most 1/4000 of a texel of a 2048 x 1024 map either way. Bounds: 2x the measured.
    EXPECT_LT(fastU, 1.6e-7);
    EXPECT_LT(fastV, 2.2e-7);
    EXPECT_LT(differenceU, 2.4e-7);
}

}  // namespace
}  // namespace pbr::test
