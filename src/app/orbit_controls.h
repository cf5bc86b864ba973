// orbit_controls.h — mouse and keys to the orbit camera of core/camera.h: left-drag rotates,
// scroll zooms, right-drag or shift+left-drag pans, double-click or F reframes the model.
#pragma once

#include <glm/glm.hpp>

#include "core/camera.h"

namespace pbr::app {

struct Bounds {
    glm::vec3 center{0.0f};
    float radius = 1.0f;
};

// Per-event updates; pixel deltas are in window (not framebuffer) pixels, `viewHeight` too.
void orbitRotate(OrbitCamera& camera, glm::vec2 deltaPixels);
void orbitPan(OrbitCamera& camera, glm::vec2 deltaPixels, float viewHeight);
void orbitZoom(OrbitCamera& camera, float scrollSteps);
// Centres the target on the bounds and backs off until the bounding sphere fills the vertical
// field of view with the default scene's margin (the unit sphere at fov 30 -> distance 4.2).
void orbitFrame(OrbitCamera& camera, const Bounds& bounds);

}  // namespace pbr::app
