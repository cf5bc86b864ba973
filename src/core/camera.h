// camera.h — the one orbit-camera convention both renderers use.
//
// Right-handed world, +Y up. Azimuth 0 and elevation 0 put the eye on +Z looking toward the
// target (-Z); positive azimuth turns the eye toward +X, positive elevation lifts it toward +Y.
// Vertical field of view in degrees. Pixel (x, y) has its centre at (x + 0.5, y + 0.5), row 0 at
// the top of the image.
#pragma once

#include <glm/glm.hpp>

namespace pbr {

struct OrbitCamera {
    float azimuthDeg = 0.0f;
    float elevationDeg = 0.0f;
    float distance = 4.2f;
    glm::vec3 target{0.0f};
    float fovYDeg = 30.0f;
};

// World-space eye position and orthonormal basis (right, up, forward = toward the target).
struct CameraFrame {
    glm::vec3 eye;
    glm::vec3 right;
    glm::vec3 up;
    glm::vec3 forward;
    float tanHalfFovY;
    float aspect;  // width / height
};

CameraFrame cameraFrame(const OrbitCamera& camera, int width, int height);

// World-space unit direction of the primary ray through film position (px, py) in pixels, where
// (x + 0.5, y + 0.5) is the centre of pixel (x, y). Inline: the path tracer calls it once per
// camera path.
inline glm::vec3 primaryRayDirection(const CameraFrame& frame, float px, float py, int width,
                                     int height) {
    float ndcX = 2.0f * px / static_cast<float>(width) - 1.0f;
    float ndcY = 1.0f - 2.0f * py / static_cast<float>(height);
    glm::vec3 d = frame.forward + (ndcX * frame.tanHalfFovY * frame.aspect) * frame.right +
                  (ndcY * frame.tanHalfFovY) * frame.up;
    return glm::normalize(d);
}

// OpenGL matrices for the same camera (right-handed view, clip depth [-1, 1]).
glm::mat4 viewMatrix(const CameraFrame& frame);
glm::mat4 projectionMatrix(const CameraFrame& frame, float zNear, float zFar);

// Depth planes around a bounding sphere (centre, radius): tight planes keep 24-bit depth precise.
// Depths are along frame.forward (an off-centre target puts the sphere's nearest point nearer
// than its distance minus the radius). wholeInFront: the sphere lies beyond the near plane (it
// was not clamped), so clipping cannot open a closed mesh and its back faces may be culled.
struct DepthRange {
    float zNear, zFar;
    bool wholeInFront;
};
DepthRange depthRange(const CameraFrame& frame, glm::vec3 centre, float radius);

}  // namespace pbr
