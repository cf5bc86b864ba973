// The environment rotation (ibl_shading.glsl's envDirection): the renderer compiles the default
// rotation, 0, without the per-lookup rotateY (PBR_NO_ENV_ROTATION), so the rotated program at a
// full turn, the same lookups up to sin(2 pi)'s float rounding, must give the same image, and a
// quarter turn a different one.
#include <cstdio>

#include <gtest/gtest.h>

#include "raster_test_util.h"

namespace pbr::test {
namespace {

Image renderRotated(RasterFixture& f, float rotationDeg) {
    Scene scene = canonicalScene("red_plastic", "studio", 64);
    scene.environmentRotationDeg = rotationDeg;
    return f.renderer->render(scene);
}

TEST(EnvRotation, UnrotatedVariantMatchesAFullTurn) {
    RasterFixture f("studio", "sphere");
    Image unrotated = renderRotated(f, 0.0f);
    Image fullTurn = renderRotated(f, 360.0f);
    Image quarterTurn = renderRotated(f, 90.0f);
    const double fullTurnChange = relativeMae(fullTurn, unrotated);
    const double quarterTurnChange = relativeMae(quarterTurn, unrotated);
    std::printf("relMAE against rotation 0: 360 deg %.2e, 90 deg %.4f\n", fullTurnChange,
                quarterTurnChange);
    // Measured 3.0e-7: cos(2 pi) and sin(2 pi) in float move the lookups by ~1e-7 rad.
    EXPECT_LT(fullTurnChange, 1e-4);
    // Measured 1.52: the same statistic sees the studio's lights move.
    EXPECT_GT(quarterTurnChange, 0.05);
}

}  // namespace
}  // namespace pbr::test
