#include "core/camera.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace pbr {

CameraFrame cameraFrame(const OrbitCamera& camera, int width, int height) {
    float azimuth = glm::radians(camera.azimuthDeg);
    float elevation = glm::radians(camera.elevationDeg);
    glm::vec3 offset(std::sin(azimuth) * std::cos(elevation), std::sin(elevation),
                     std::cos(azimuth) * std::cos(elevation));
    CameraFrame frame;
    frame.eye = camera.target + camera.distance * offset;
    frame.forward = -offset;
    // Straight up or down the world up is degenerate; the azimuth then orients the image.
    glm::vec3 worldUp = std::abs(offset.y) > 0.9999f
                            ? glm::vec3(-std::sin(azimuth), 0.0f, -std::cos(azimuth)) *
                                  (offset.y > 0.0f ? 1.0f : -1.0f)
                            : glm::vec3(0.0f, 1.0f, 0.0f);
    frame.right = glm::normalize(glm::cross(frame.forward, worldUp));
    frame.up = glm::cross(frame.right, frame.forward);
    frame.tanHalfFovY = std::tan(0.5f * glm::radians(camera.fovYDeg));
    frame.aspect = static_cast<float>(width) / static_cast<float>(height);
    return frame;
}

glm::mat4 viewMatrix(const CameraFrame& frame) {
    return glm::lookAt(frame.eye, frame.eye + frame.forward, frame.up);
}

glm::mat4 projectionMatrix(const CameraFrame& frame, float zNear, float zFar) {
    return glm::perspective(2.0f * std::atan(frame.tanHalfFovY), frame.aspect, zNear, zFar);
}

DepthRange depthRange(const CameraFrame& frame, glm::vec3 centre, float radius) {
    const float centreDepth = glm::dot(centre - frame.eye, frame.forward);
    DepthRange r;
    r.zFar = std::max(centreDepth + 1.01f * radius, 1e-3f);
    const float nearest = centreDepth - 1.01f * radius;
    r.zNear = std::max(nearest, 1e-4f * r.zFar);
    r.wholeInFront = nearest >= r.zNear;
    return r;
}

}  // namespace pbr
