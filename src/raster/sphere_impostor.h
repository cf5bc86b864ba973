// sphere_impostor.h — what the ray-cast sphere (shaders/raster/sphere.vert, sphere.frag) takes
// from the camera: a hull around the unit sphere's silhouette, the camera rays per window
// position and the per-quad miss test's threshold.
#pragma once

#include <glm/glm.hpp>

#include "core/camera.h"

namespace pbr::raster {

struct SphereImpostor {
    // Clip-space corners of the hull, triangle-strip order: a square in the plane of the
    // silhouette circle, circumscribing it, or the whole viewport (fullViewport) when that
    // square would reach behind the near plane (an eye close to or inside the sphere).
    glm::vec4 hullCorners[4];
    bool fullViewport;
    // The ray through GL window position (x, y) is normalize(rayBase + x rayDx + y rayDy).
    glm::vec3 rayBase, rayDx, rayDy;
    // sphereDiscriminant of a 2x2 quad's centre ray below which none of its samples can hit.
    float quadMissDiscriminant;
};

// For the unit sphere at the origin seen by `frame` through `viewProjection` (the depth pass's
// matrix) over a width x height viewport.
SphereImpostor sphereImpostor(const CameraFrame& frame, const glm::mat4& viewProjection, int width,
                              int height);

}  // namespace pbr::raster
