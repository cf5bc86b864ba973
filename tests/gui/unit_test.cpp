// The previewer's pieces that need no window: --set, the orbit camera controls, the plots'
// curves, the screenshot's sRGB round trip and the reference view's change detection.
#include <cmath>

#include <gtest/gtest.h>

#include "app/brdf_plots.h"
#include "app/orbit_controls.h"
#include "app/reference_view.h"
#include "app/scripted_settings.h"
#include "core/error.h"
#include "core/shading.h"

namespace pbr::app {
namespace {

TEST(ScriptedSettings, MaterialAndViewKeysMoveTheirValues) {
    AppState state = defaultAppState();
    applySetting(state, "roughness=0.25");
    applySetting(state, "baseColor=0.1,0.2,0.3");
    applySetting(state, "exposure=-1.5");
    applySetting(state, "view=split");
    applySetting(state, "tonemap=aces");
    EXPECT_FLOAT_EQ(state.scene.material.roughness, 0.25f);
    EXPECT_FLOAT_EQ(state.scene.material.baseColor.y, 0.2f);
    EXPECT_FLOAT_EQ(state.scene.view.exposureEv, -1.5f);
    EXPECT_EQ(state.mode, ViewMode::Split);
    EXPECT_EQ(state.scene.view.tonemap, shading::TONEMAP_ACES);
    EXPECT_TRUE(state.refineWhenStill);  // on by default
    applySetting(state, "refine=false");
    EXPECT_FALSE(state.refineWhenStill);
}

TEST(ScriptedSettings, BadInputIsAnError) {
    AppState state = defaultAppState();
    EXPECT_THROW(applySetting(state, "nonsense=1"), Error);
    EXPECT_THROW(applySetting(state, "roughness=2"), Error);  // outside [0, 1]
    EXPECT_THROW(applySetting(state, "exposure=abc"), Error);
    EXPECT_THROW(applySetting(state, "view=sideways"), Error);
    EXPECT_THROW(applySetting(state, "noequals"), Error);
    EXPECT_THROW(applySetting(state, "refine=maybe"), Error);
}

TEST(OrbitControls, FramingTheUnitSphereGivesTheDefaultCamera) {
    OrbitCamera camera;
    camera.distance = 10.0f;
    camera.target = glm::vec3(3.0f);
    orbitFrame(camera, Bounds{glm::vec3(0.0f), 1.0f});
    EXPECT_NEAR(camera.distance, defaultScene().camera.distance, 1e-4f);
    EXPECT_EQ(camera.target, glm::vec3(0.0f));
}

TEST(OrbitControls, ElevationStopsShortOfThePoles) {
    OrbitCamera camera;
    orbitRotate(camera, glm::vec2(0.0f, 1e5f));
    EXPECT_FLOAT_EQ(camera.elevationDeg, 89.0f);
    orbitRotate(camera, glm::vec2(0.0f, -1e6f));
    EXPECT_FLOAT_EQ(camera.elevationDeg, -89.0f);
}

TEST(OrbitControls, PanMovesTheTargetInTheViewPlane) {
    OrbitCamera camera;  // eye on +Z looking at -Z: right = +X, up = +Y
    orbitPan(camera, glm::vec2(-100.0f, 0.0f), 600.0f);
    // 100 of 600 pixels at distance 4.2, fov 30: 2 * 4.2 * tan(15 deg) / 6 world units.
    EXPECT_NEAR(camera.target.x, 2.0f * 4.2f * std::tan(glm::radians(15.0f)) / 6.0f, 1e-4f);
    EXPECT_NEAR(camera.target.y, 0.0f, 1e-6f);
    EXPECT_NEAR(camera.target.z, 0.0f, 1e-6f);
}

TEST(OrbitControls, ScrollZoomsGeometrically) {
    OrbitCamera camera;
    orbitZoom(camera, 2.0f);
    EXPECT_NEAR(camera.distance, 4.2f * 0.81f, 1e-5f);
}

TEST(BrdfPlots, LambertSliceIsFlatAtBaseColorOverPi) {
    Material m = shading::makeDefaultMaterial();
    m.model = shading::MATERIAL_MODEL_LAMBERT;
    m.baseColor = glm::vec3(0.2f, 0.5f, 0.9f);
    std::vector<CurveSample> slice = incidencePlaneSlice(m, true, 30.0f, 19);
    ASSERT_EQ(slice.size(), 19u);
    EXPECT_FLOAT_EQ(slice.front().thetaDeg, -89.9f);
    EXPECT_FLOAT_EQ(slice.back().thetaDeg, 89.9f);
    for (const CurveSample& s : slice)
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(s.value[c], m.baseColor[c] / 3.14159265f, 1e-6f);
}

TEST(BrdfPlots, LambertAlbedoIsBaseColorAtEveryAngle) {
    Material m = shading::makeDefaultMaterial();
    m.model = shading::MATERIAL_MODEL_LAMBERT;
    m.baseColor = glm::vec3(0.25f, 0.5f, 1.0f);
    std::vector<CurveSample> curve = albedoCurve(m, true, 8, 256);
    ASSERT_EQ(curve.size(), 8u);
    EXPECT_FLOAT_EQ(curve.back().thetaDeg, 89.0f);
    // Cosine sampling makes every sample's f cos / pdf exactly baseColor (float rounding only).
    for (const CurveSample& s : curve)
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(s.value[c], m.baseColor[c], 1e-5f);
}

TEST(BrdfPlots, GlossierMaterialHasTheHigherSpecularPeak) {
    Material rough = shading::makeDefaultMaterial();
    rough.roughness = 0.8f;
    Material glossy = rough;
    glossy.roughness = 0.2f;
    auto peak = [](const std::vector<CurveSample>& slice) {
        float best = 0.0f;
        for (const CurveSample& s : slice) best = std::max(best, s.value.y);
        return best;
    };
    EXPECT_GT(peak(incidencePlaneSlice(glossy, true, 45.0f, 181)),
              2.0f * peak(incidencePlaneSlice(rough, true, 45.0f, 181)));
}

// screenshot.cpp decodes the window's 8-bit codes with the shared srgbDecode and savePng encodes
// them again: that must give back every code.
TEST(Screenshot, SrgbRoundTripKeepsEvery8BitCode) {
    for (int code = 0; code < 256; ++code) {
        float linear = shading::srgbDecode(static_cast<float>(code) / 255.0f);
        long back = std::lround(shading::srgbEncode(linear) * 255.0f);
        EXPECT_EQ(back, code);
    }
}

TEST(ReferenceView, SameRenderSeesEveryChangeThatMatters) {
    Scene a = defaultScene();
    Scene b = a;
    EXPECT_TRUE(sameRender(a, b));
    b.view.exposureEv = 2.0f;  // display only: no restart
    b.view.tonemap = shading::TONEMAP_LINEAR;
    EXPECT_TRUE(sameRender(a, b));
    b = a;
    b.material.clearcoat = 0.5f;
    EXPECT_FALSE(sameRender(a, b));
    b = a;
    b.camera.azimuthDeg = 1.0f;
    EXPECT_FALSE(sameRender(a, b));
    b = a;
    b.environmentRotationDeg = 10.0f;
    EXPECT_FALSE(sameRender(a, b));
}

}  // namespace
}  // namespace pbr::app
