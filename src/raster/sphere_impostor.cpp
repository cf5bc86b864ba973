#include "raster/sphere_impostor.h"

#include <algorithm>
#include <cmath>

#include "core/shading.h"

namespace pbr::raster {

namespace {

// Nearer than this the hull square grows without bound (and reaches behind the near plane), and
// the whole viewport is drawn instead.
constexpr float kMinHullDistance = 1.05f;

// Pixels by which the hull is grown and the background's hole shrunk. Pixels are shaded where
// their centre is inside a primitive, and a pixel's samples lie within sqrt(2)/2 of its centre
// (positions in [0, 1)^2); the rest is room for the rasterizer's fixed-point snapping and the
// float rounding of the corners and of each sample's hit test.
constexpr float kEdgePixels = 1.5f;

// The silhouette is the circle where the cone from the eye touches the sphere: centre eye / d^2,
// radius sqrt(1 - 1 / d^2), in the plane normal to the eye direction. Any ray that hits crosses
// that plane inside the circle, and a projective map keeps a convex figure in front of the eye
// convex, so a polygon around (inside) the circle projects around (inside) the silhouette's
// image. Writes `sides` points of that plane at `vertexRadius` times the circle's radius and
// angles 2 pi (i + phase) / sides, and the circle's centre, in GL window coordinates (pixels);
// false when one of them is not in front of the near plane.
bool projectSilhouettePolygon(const CameraFrame& frame, const glm::mat4& viewProjection, float w,
                              float h, int sides, float vertexRadius, float phase,
                              glm::vec2* window, glm::vec2& windowCentre) {
    const float d = glm::length(frame.eye);
    const glm::vec3 axis = frame.eye / d;
    const glm::vec3 centre = axis / d;
    const float radius = vertexRadius * std::sqrt(1.0f - 1.0f / (d * d));
    const glm::vec3 u = radius * shading::orthonormalTangent(axis);
    const glm::vec3 v = radius * glm::normalize(glm::cross(axis, u));
    auto toWindow = [&](const glm::vec3& p, glm::vec2& out) {
        const glm::vec4 clip = viewProjection * glm::vec4(p, 1.0f);
        if (!(clip.z > -clip.w) || !(clip.w > 0.0f)) return false;
        out = glm::vec2((clip.x / clip.w + 1.0f) * 0.5f * w, (clip.y / clip.w + 1.0f) * 0.5f * h);
        return true;
    };
    if (!toWindow(centre, windowCentre)) return false;
    for (int i = 0; i < sides; ++i) {
        const float angle =
            shading::TWO_PI * (static_cast<float>(i) + phase) / static_cast<float>(sides);
        if (!toWindow(centre + std::cos(angle) * u + std::sin(angle) * v, window[i])) return false;
    }
    return true;
}

// Moves each edge of a convex polygon (cyclic order, either winding, `inside` strictly inside
// it) `distance` pixels along its normal, outward for a positive distance, and puts each corner
// where its two moved edges meet. False when an edge is degenerate or the polygon no longer
// holds `inside` (eroded away).
bool offsetConvexPolygon(const glm::vec2* in, int n, glm::vec2 inside, float distance,
                         glm::vec2* out) {
    constexpr int kMaxSides = BackgroundCover::kHoleSides;
    glm::vec2 normals[kMaxSides];  // inward unit normals
    float offsets[kMaxSides];      // edge i, moved: dot(normals[i], x) >= offsets[i] inside
    for (int i = 0; i < n; ++i) {
        const glm::vec2 edge = in[(i + 1) % n] - in[i];
        const float length = glm::length(edge);
        if (!(length > 1e-3f)) return false;
        glm::vec2 normal = glm::vec2(-edge.y, edge.x) / length;
        if (glm::dot(normal, inside - in[i]) < 0.0f) normal = -normal;
        normals[i] = normal;
        offsets[i] = glm::dot(normal, in[i]) - distance;
        if (!(glm::dot(normal, inside) > offsets[i])) return false;
    }
    for (int i = 0; i < n; ++i) {
        // Corner i joins edges i - 1 and i (Cramer's rule on the two lines).
        const int j = (i + n - 1) % n;
        const float det = normals[j].x * normals[i].y - normals[j].y * normals[i].x;
        if (!(std::fabs(det) > 1e-6f)) return false;
        out[i] = glm::vec2(offsets[j] * normals[i].y - normals[j].y * offsets[i],
                           normals[j].x * offsets[i] - offsets[j] * normals[i].x) /
                 det;
    }
    // An edge shorter than the erosion allows turns round: the polygon would fold over.
    for (int i = 0; i < n; ++i)
        if (!(glm::dot(out[(i + 1) % n] - out[i], in[(i + 1) % n] - in[i]) > 0.0f)) return false;
    return true;
}

glm::vec2 windowToNdc(glm::vec2 p, float w, float h) {
    return glm::vec2(2.0f * p.x / w - 1.0f, 2.0f * p.y / h - 1.0f);
}

}  // namespace

WindowRays windowRays(const CameraFrame& frame, int width, int height) {
    // primaryRayDirection (camera.h) with py = h - y: ndcX = 2 x / w - 1, ndcY = 2 y / h - 1.
    const glm::vec3 right = frame.tanHalfFovY * frame.aspect * frame.right;
    const glm::vec3 up = frame.tanHalfFovY * frame.up;
    WindowRays rays;
    rays.base = frame.forward - right - up;
    rays.dx = (2.0f / static_cast<float>(width)) * right;
    rays.dy = (2.0f / static_cast<float>(height)) * up;
    return rays;
}

SphereImpostor sphereImpostor(const CameraFrame& frame, const glm::mat4& viewProjection, int width,
                              int height) {
    SphereImpostor s;
    const float w = static_cast<float>(width), h = static_cast<float>(height);
    const WindowRays rays = windowRays(frame, width, height);
    s.rayBase = rays.base;
    s.rayDx = rays.dx;
    s.rayDy = rays.dy;

    // Every sample of a 2x2 quad lies within sqrt(2) pixels of its centre, where the unnormalised
    // ray moves by at most sqrt(2) max(|rayDx|, |rayDy|); as its length is >= 1 (forward + an
    // orthogonal offset), that bounds the angle to the centre ray, and the distance of the ray's
    // line from the sphere's centre changes by at most |eye| times that angle. 5% covers the
    // angle's arcsine and the rounding.
    const float eyeDistance = glm::length(frame.eye);
    const float step = std::max(glm::length(s.rayDx), glm::length(s.rayDy));
    const float margin = 1.05f * eyeDistance * std::sqrt(2.0f) * step + 1e-5f;
    s.quadMissDiscriminant = 1.0f - (1.0f + margin) * (1.0f + margin);

    // An octagon circumscribing the silhouette circle (corners at 1 / cos(pi / 8) its radius),
    // grown by kEdgePixels on the screen: it holds the centre of every pixel with a covered
    // sample.
    constexpr int kSides = SphereImpostor::kMaxHullCorners;
    s.fullViewport = eyeDistance < kMinHullDistance;
    glm::vec2 polygon[kSides], hull[kSides], centre;
    if (!s.fullViewport)
        s.fullViewport = !projectSilhouettePolygon(frame, viewProjection, w, h, kSides,
                                                   1.0f / std::cos(shading::PI / kSides), 0.5f,
                                                   polygon, centre) ||
                         !offsetConvexPolygon(polygon, kSides, centre, kEdgePixels, hull);
    // Inside: each sample's line passes within 1 - margin - 1e-4 of the centre, so its
    // discriminant is >= 2e-4, far above its float rounding (~1e-6 at |eye| = 4, the bound the
    // coverage test takes for GLSL against C++), and heads toward the centre as the quad's
    // centre ray does (|b| >= sqrt(|eye|^2 - 1) > 0.3 along every hitting ray between them): every
    // sample hits, as sphereHit would find. The whole-viewport hull (an eye within 1.05 of the
    // centre, or the sphere behind it) keeps the per-sample test.
    const float inner = 1.0f - margin - 1e-4f;
    s.quadHitDiscriminant = s.fullViewport || !(inner > 0.0f) ? 2.0f : 1.0f - inner * inner;
    s.hullCornerCount = kSides;
    if (s.fullViewport) {
        s.hullCornerCount = 4;
        hull[0] = glm::vec2(0.0f, 0.0f);
        hull[1] = glm::vec2(w, 0.0f);
        hull[2] = glm::vec2(w, h);
        hull[3] = glm::vec2(0.0f, h);
    }
    // No depth is tested: z = 0.
    for (int i = 0; i < s.hullCornerCount; ++i)
        s.hullCorners[i] = glm::vec4(windowToNdc(hull[i], w, h), 0.0f, 1.0f);
    return s;
}

BackgroundCover wholeViewportCover() {
    // One triangle whose inside holds the clip square [-1, 1]^2 (as ibl/fullscreen.vert's).
    BackgroundCover cover;
    cover.vertexCount = 3;
    cover.vertices[0] = glm::vec2(-1.0f, -1.0f);
    cover.vertices[1] = glm::vec2(3.0f, -1.0f);
    cover.vertices[2] = glm::vec2(-1.0f, 3.0f);
    return cover;
}

BackgroundCover backgroundCover(const CameraFrame& frame, const glm::mat4& viewProjection,
                                int width, int height) {
    if (glm::length(frame.eye) < kMinHullDistance) return wholeViewportCover();
    // A polygon inscribed in the silhouette circle (1e-3 inside it), eroded by kEdgePixels: a
    // pixel whose centre it holds has every sample inside the silhouette.
    constexpr int n = BackgroundCover::kHoleSides;
    const float w = static_cast<float>(width), h = static_cast<float>(height);
    glm::vec2 inscribed[n], hole[n], windowCentre;
    if (!projectSilhouettePolygon(frame, viewProjection, w, h, n, 1.0f - 1e-3f, 0.0f, inscribed,
                                  windowCentre) ||
        !offsetConvexPolygon(inscribed, n, windowCentre, -kEdgePixels, hole))
        return wholeViewportCover();
    // Wedges from the hole's corners outward along the rays from the centre, far past the
    // viewport: they tile the plane outside the hole, and neighbours share bit-identical
    // corners, so no pixel is drawn twice (the composite must add the background once).
    const float reach = 4.0f * (w + h);
    glm::vec2 holeNdc[n], outerNdc[n];
    for (int i = 0; i < n; ++i) {
        const glm::vec2 outward = glm::normalize(hole[i] - windowCentre);
        const glm::vec2 outer = hole[i] + reach * outward;
        holeNdc[i] = windowToNdc(hole[i], w, h);
        outerNdc[i] = windowToNdc(outer, w, h);
    }
    BackgroundCover cover;
    for (int i = 0; i < n; ++i) {
        const int k = (i + 1) % n;
        const glm::vec2 wedge[6] = {holeNdc[i], holeNdc[k],  outerNdc[k],
                                    holeNdc[i], outerNdc[k], outerNdc[i]};
        for (const glm::vec2& corner : wedge) cover.vertices[cover.vertexCount++] = corner;
    }
    return cover;
}

}  // namespace pbr::raster
