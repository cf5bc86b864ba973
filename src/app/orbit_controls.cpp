#include "app/orbit_controls.h"

#include <algorithm>
#include <cmath>

namespace pbr::app {

namespace {
// Degrees of orbit per pixel dragged: a drag across a 720-pixel view turns the camera ~180 deg.
constexpr float kDegreesPerPixel = 0.25f;
// Each scroll step moves the eye 10% closer or farther.
constexpr float kZoomPerStep = 0.9f;
// Elevation stays short of the poles, where the orbit basis (up = +Y) degenerates.
constexpr float kMaxElevation = 89.0f;
// defaultScene(): radius 1 at fov 30 sits at distance 4.2 = 1.087 / sin(15 deg).
constexpr float kFrameMargin = 4.2f * 0.25881904f;
}  // namespace

void orbitRotate(OrbitCamera& camera, glm::vec2 deltaPixels) {
    camera.azimuthDeg = std::fmod(camera.azimuthDeg - deltaPixels.x * kDegreesPerPixel, 360.0f);
    camera.elevationDeg = std::clamp(camera.elevationDeg + deltaPixels.y * kDegreesPerPixel,
                                     -kMaxElevation, kMaxElevation);
}

void orbitPan(OrbitCamera& camera, glm::vec2 deltaPixels, float viewHeight) {
    CameraFrame frame = cameraFrame(camera, 1, 1);
    // World units per pixel at the target's depth, so the point under the cursor follows it.
    float unitsPerPixel = 2.0f * camera.distance * frame.tanHalfFovY / std::max(viewHeight, 1.0f);
    camera.target += (-deltaPixels.x * frame.right + deltaPixels.y * frame.up) * unitsPerPixel;
}

void orbitZoom(OrbitCamera& camera, float scrollSteps) {
    camera.distance =
        std::clamp(camera.distance * std::pow(kZoomPerStep, scrollSteps), 1e-3f, 1e4f);
}

void orbitFrame(OrbitCamera& camera, const Bounds& bounds) {
    camera.target = bounds.center;
    float halfFov = 0.5f * camera.fovYDeg * 3.14159265f / 180.0f;
    camera.distance = kFrameMargin * bounds.radius / std::sin(halfFov);
}

}  // namespace pbr::app
