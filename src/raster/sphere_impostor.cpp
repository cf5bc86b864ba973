#include "raster/sphere_impostor.h"

#include <algorithm>
#include <cmath>

#include "core/shading.h"

namespace pbr::raster {

namespace {

// The hull reaches this fraction beyond the silhouette circle, so that float rounding of the
// corners cannot cut a hit off; nearer than kMinHullDistance the square grows without bound and
// the whole viewport is drawn instead.
constexpr float kHullMargin = 1e-3f;
constexpr float kMinHullDistance = 1.05f;

}  // namespace

SphereImpostor sphereImpostor(const CameraFrame& frame, const glm::mat4& viewProjection, int width,
                              int height) {
    SphereImpostor s;
    const float w = static_cast<float>(width), h = static_cast<float>(height);
    // primaryRayDirection (camera.cpp) with py = h - y: ndcX = 2 x / w - 1, ndcY = 2 y / h - 1.
    const glm::vec3 right = frame.tanHalfFovY * frame.aspect * frame.right;
    const glm::vec3 up = frame.tanHalfFovY * frame.up;
    s.rayBase = frame.forward - right - up;
    s.rayDx = (2.0f / w) * right;
    s.rayDy = (2.0f / h) * up;

    // Every sample of a 2x2 quad lies within sqrt(2) pixels of its centre, where the unnormalised
    // ray moves by at most sqrt(2) max(|rayDx|, |rayDy|); as its length is >= 1 (forward + an
    // orthogonal offset), that bounds the angle to the centre ray, and the distance of the ray's
    // line from the sphere's centre changes by at most |eye| times that angle. 5% covers the
    // angle's arcsine and the rounding.
    const float eyeDistance = glm::length(frame.eye);
    const float step = std::max(glm::length(s.rayDx), glm::length(s.rayDy));
    const float margin = 1.05f * eyeDistance * std::sqrt(2.0f) * step + 1e-5f;
    s.quadMissDiscriminant = 1.0f - (1.0f + margin) * (1.0f + margin);

    // The silhouette is the circle where the cone from the eye touches the sphere: centre
    // eye / d^2, radius sqrt(1 - 1 / d^2), in the plane normal to the eye direction. Any ray that
    // hits crosses that plane inside the circle, so a square around it, in front of the eye,
    // projects to a quadrilateral that holds every covered sample.
    s.fullViewport = eyeDistance < kMinHullDistance;
    if (!s.fullViewport) {
        const glm::vec3 n = frame.eye / eyeDistance;
        const glm::vec3 centre = n / eyeDistance;
        const float radius =
            (1.0f + kHullMargin) * std::sqrt(1.0f - 1.0f / (eyeDistance * eyeDistance));
        const glm::vec3 u = radius * shading::orthonormalTangent(n);
        const glm::vec3 v = radius * glm::normalize(glm::cross(n, u));
        const glm::vec3 corners[4] = {centre - u - v, centre + u - v, centre - u + v,
                                      centre + u + v};
        for (int i = 0; i < 4; ++i) {
            s.hullCorners[i] = viewProjection * glm::vec4(corners[i], 1.0f);
            // Clipping at the near plane would cut the square, and with it hits farther away.
            if (!(s.hullCorners[i].z > -s.hullCorners[i].w)) s.fullViewport = true;
        }
    }
    if (s.fullViewport) {
        s.hullCorners[0] = glm::vec4(-1.0f, -1.0f, 0.0f, 1.0f);
        s.hullCorners[1] = glm::vec4(1.0f, -1.0f, 0.0f, 1.0f);
        s.hullCorners[2] = glm::vec4(-1.0f, 1.0f, 0.0f, 1.0f);
        s.hullCorners[3] = glm::vec4(1.0f, 1.0f, 0.0f, 1.0f);
    }
    return s;
}

}  // namespace pbr::raster
