// sphere_impostor.h — what the ray-cast sphere (shaders/raster/sphere.vert, sphere.frag) takes
// from the camera: a hull around the unit sphere's silhouette, the camera rays per window
// position and the per-quad miss test's threshold; and where the background behind it is drawn.
#pragma once

#include <glm/glm.hpp>

#include "core/camera.h"

namespace pbr::raster {

// The camera ray through GL window position (x, y) (pixel centres at +0.5, row 0 at the bottom)
// is normalize(base + x dx + y dy): the camera's primaryRayDirection with py = height - y, an
// affine function of the window position (so a fragment forms it with three multiply-adds
// instead of an inverse view-projection product, a divide and a subtraction).
struct WindowRays {
    glm::vec3 base, dx, dy;
};
WindowRays windowRays(const CameraFrame& frame, int width, int height);

struct SphereImpostor {
    // Clip-space corners of the hull, in order round it (a triangle fan): an octagon in the
    // plane of the silhouette circle, circumscribing it, projected and grown by 1.5 pixels (a
    // pixel is shaded only where its centre is inside, and it must be wherever a sample is
    // covered), or the whole viewport (fullViewport, 4 corners) when that octagon would reach
    // behind the near plane (an eye close to or inside the sphere, or the sphere behind the
    // eye) or is too small to grow (a silhouette of well under a pixel). An octagon holds 1.055
    // times the disc's area, a square 1.27: the quads outside the disc are discarded early, but
    // each is rasterized and tested.
    static constexpr int kMaxHullCorners = 8;
    glm::vec4 hullCorners[kMaxHullCorners];
    int hullCornerCount;
    bool fullViewport;
    // The ray through GL window position (x, y) is normalize(rayBase + x rayDx + y rayDy).
    glm::vec3 rayBase, rayDx, rayDy;
    // sphereDiscriminant of a 2x2 quad's centre ray below which none of its samples can hit,
    // and above which (the ray heading toward the sphere's centre) every one of them hits; the
    // latter is 2 (no ray) with the whole-viewport hull.
    float quadMissDiscriminant;
    float quadHitDiscriminant;
};

// For the unit sphere at the origin seen by `frame` through `viewProjection` (the depth pass's
// matrix) over a width x height viewport.
SphereImpostor sphereImpostor(const CameraFrame& frame, const glm::mat4& viewProjection, int width,
                              int height);

// Triangles (clip-space x, y; z = 0, w = 1) that cover the viewport except for a polygon inside
// the sphere's silhouette, eroded so that every sample of every pixel whose centre it holds hits
// the sphere: there the impostor's alpha is exactly 1 and the background's composite, out =
// model + (1 - alpha) background, adds nothing, so the background need not be shaded there
// (llvmpipe shades only the 4x4 blocks a primitive touches). One triangle over the viewport when
// there is no such polygon (the eye near or inside the sphere, a silhouette a few pixels wide).
struct BackgroundCover {
    static constexpr int kHoleSides = 16;
    static constexpr int kMaxVertices = 6 * kHoleSides;
    int vertexCount = 0;
    glm::vec2 vertices[kMaxVertices];
};
BackgroundCover backgroundCover(const CameraFrame& frame, const glm::mat4& viewProjection,
                                int width, int height);
// The one triangle over the whole viewport (a mesh's background).
BackgroundCover wholeViewportCover();

}  // namespace pbr::raster
