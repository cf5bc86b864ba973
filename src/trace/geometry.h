// geometry.h — what the path tracer intersects: the analytic unit sphere of the canonical scene
// (exact intersection) or a triangle mesh through Embree 3. The integrator is a template over
// the two (no virtual call per ray); TraceGeometry holds one of them.
#pragma once

#include <cmath>
#include <memory>
#include <utility>

#include <glm/glm.hpp>

#include "core/mesh.h"
#include "core/shading.h"

namespace pbr::trace {

struct Ray {
    glm::vec3 origin;
    glm::vec3 direction;  // unit
};

// Rays per intersectPacket call (Embree's 8-wide packets).
constexpr int kRayPacketSize = 8;

// A hit before its shading frame is built (cheap to return from an intersection).
struct RayHit {
    float t;
    unsigned primitive;
    float u, v;  // barycentrics of vertices 1 and 2 (meshes)
};

// The local shading frame at a hit point, all unit vectors, in world space.
struct SurfaceFrame {
    glm::vec3 position;
    glm::vec3 geometricNormal;  // outward (sphere) / oriented like the shading normal (meshes)
    glm::vec3 normal;           // shading normal: +z of the BSDF frame
    glm::vec3 tangent;          // +x of the BSDF frame (anisotropy axis), orthogonal to normal
};

// Radius-1 sphere at the origin (ARCHITECTURE.md). Tangent convention: the direction of
// increasing azimuth of equirect.glsl, phi = atan2(x, -z), i.e. dP/dphi ~ (-P.z, 0, P.x): the
// glTF UV sphere's u runs along that azimuth, so its tangents (along increasing u) agree.
struct SphereGeometry {
    // The tracer traces its camera rays one by one: the analytic test is cheaper than gathering
    // rays into packets.
    bool intersect(const Ray& ray, float tMax, RayHit& hit) const;
    bool occluded(const Ray& ray, float tMax) const;
    SurfaceFrame frame(const Ray& ray, const RayHit& hit) const;
    // Offset of a spawned ray's origin along the geometric normal: float rounding of |P| ~ 1.
    float epsilon() const { return 1e-4f; }
};

// A triangle mesh in an Embree 3 scene (rtcIntersect1 / rtcOccluded1). Shading normals are the
// barycentric interpolation of the vertex normals, renormalised (as the rasterizer's varyings);
// tangents likewise, then Gram-Schmidt against the shading normal.
class MeshGeometry {
  public:
    static constexpr int kCameraRaysPerPacket = kRayPacketSize;
    explicit MeshGeometry(const Mesh& mesh);  // throws pbr::Error for an empty/invalid mesh
    ~MeshGeometry();
    MeshGeometry(const MeshGeometry&) = delete;
    MeshGeometry& operator=(const MeshGeometry&) = delete;

    bool intersect(const Ray& ray, float tMax, RayHit& hit) const;
    // The closest hits of `count` (<= kRayPacketSize) rays with tMax = infinity, traced together
    // (rtcIntersect8): the camera rays of one pixel share the BVH nodes they visit, so a packet
    // costs little more than one ray. The same hits as intersect() ray by ray.
    void intersectPacket(const Ray* rays, int count, RayHit* hits, bool* found) const;
    bool occluded(const Ray& ray, float tMax) const;
    SurfaceFrame frame(const Ray& ray, const RayHit& hit) const;
    float epsilon() const { return epsilon_; }

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    Mesh mesh_;
    float epsilon_;
};

// The sphere's per-ray functions are inline: the integrator's flattened loop takes them in, with
// no call, no RayHit or SurfaceFrame through memory, per ray (callgrind: 3.9% fewer
// instructions per canonical sphere path than out of line; the same bits).
// Ray-sphere for |P| = 1 with a unit direction: t^2 + 2 b t + c = 0, b = o.d, c = o.o - 1. The
// discriminant is formed as 1 - |o - b d|^2 (Haines et al., Ray Tracing Gems ch. 7, eq. 10),
// which keeps its precision when the ray starts far away (c large) or nearly grazes.
inline bool SphereGeometry::intersect(const Ray& ray, float tMax, RayHit& hit) const {
    float b = glm::dot(ray.origin, ray.direction);
    float c = glm::dot(ray.origin, ray.origin) - 1.0f;
    // Starting outside (c > 0) and moving away (b >= 0): the roots have product c > 0 and sum
    // -2 b <= 0, so both are <= 0, and below t0 = c / q < 0 and t1 = q <= 0 fail the t > 0 test
    // anyway; returning here gives the same answer without the sqrt and the division. Every ray
    // leaving the convex sphere's outside (shadow rays, reflected paths) takes this exit.
    if (c > 0.0f && b >= 0.0f) return false;
    glm::vec3 closest = ray.origin - b * ray.direction;
    float discriminant = 1.0f - glm::dot(closest, closest);
    if (discriminant < 0.0f) return false;
    // q = -(b + sign(b) sqrt(disc)): the root pair is c / q and q, without cancellation.
    float q = -(b + std::copysign(std::sqrt(discriminant), b));
    float t0 = c / q;
    float t1 = q;
    if (t0 > t1) std::swap(t0, t1);
    float t = t0 > 0.0f ? t0 : t1;
    if (!(t > 0.0f) || t >= tMax) return false;
    hit.t = t;
    hit.primitive = 0;
    hit.u = hit.v = 0.0f;
    return true;
}

inline bool SphereGeometry::occluded(const Ray& ray, float tMax) const {
    RayHit hit;
    return intersect(ray, tMax, hit);
}

inline SurfaceFrame SphereGeometry::frame(const Ray& ray, const RayHit& hit) const {
    SurfaceFrame f;
    glm::vec3 p = ray.origin + hit.t * ray.direction;
    f.geometricNormal = glm::normalize(p);
    // Project onto the surface so that spawned rays start at |P| = 1 + offset exactly.
    f.position = f.geometricNormal;
    f.normal = f.geometricNormal;
    glm::vec3 t(-f.normal.z, 0.0f, f.normal.x);
    float len2 = glm::dot(t, t);
    // At the poles dP/dphi vanishes; any tangent is as good as another there.
    f.tangent = len2 > 1e-12f ? t / std::sqrt(len2) : glm::vec3(1.0f, 0.0f, 0.0f);
    return f;
}

// Inline for the same reason: once per path vertex.
inline SurfaceFrame MeshGeometry::frame(const Ray& ray, const RayHit& hit) const {
    const uint32_t* tri = &mesh_.indices[size_t(hit.primitive) * 3];
    const float w0 = 1.0f - hit.u - hit.v;
    const glm::vec3& p0 = mesh_.positions[tri[0]];
    const glm::vec3& p1 = mesh_.positions[tri[1]];
    const glm::vec3& p2 = mesh_.positions[tri[2]];
    SurfaceFrame f;
    // The barycentric point, not origin + t dir: it lies on the triangle's plane to rounding.
    f.position = w0 * p0 + hit.u * p1 + hit.v * p2;
    glm::vec3 n =
        w0 * mesh_.normals[tri[0]] + hit.u * mesh_.normals[tri[1]] + hit.v * mesh_.normals[tri[2]];
    glm::vec3 ng = glm::cross(p1 - p0, p2 - p0);
    float ngLen = glm::length(ng);
    ng = ngLen > 0.0f ? ng / ngLen : -ray.direction;
    float nLen = glm::length(n);
    n = nLen > 0.0f ? n / nLen : ng;
    // The geometric normal points to the side the vertex normals do (winding is not trusted).
    if (glm::dot(ng, n) < 0.0f) ng = -ng;
    f.geometricNormal = ng;
    f.normal = n;
    glm::vec3 t = glm::vec3(w0 * mesh_.tangents[tri[0]] + hit.u * mesh_.tangents[tri[1]] +
                            hit.v * mesh_.tangents[tri[2]]);
    t -= n * glm::dot(n, t);
    float tLen = glm::length(t);
    f.tangent = tLen > 1e-6f ? t / tLen : shading::orthonormalTangent(n);
    return f;
}

// One of the two; the tracer dispatches on it once per tile.
struct TraceGeometry {
    std::unique_ptr<SphereGeometry> sphere;
    std::unique_ptr<MeshGeometry> mesh;

    static std::shared_ptr<const TraceGeometry> makeSphere();
    static std::shared_ptr<const TraceGeometry> makeMesh(const Mesh& mesh);
};

}  // namespace pbr::trace
