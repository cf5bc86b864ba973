// geometry.h — what the path tracer intersects: the analytic unit sphere of the canonical scene
// (exact intersection) or a triangle mesh through Embree 3. The integrator is a template over
// the two (no virtual call per ray); TraceGeometry holds one of them.
#pragma once

#include <memory>

#include <glm/glm.hpp>

#include "core/mesh.h"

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

// Radius-1 sphere at the origin (ARCHITECTURE.md), through the shared shaders/shared/sphere.glsl
// (hit and frame; tangent along increasing equirect azimuth, dP/dphi ~ (-P.z, 0, P.x)), which
// the rasterizer's sphere impostor evaluates too.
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

// One of the two; the tracer dispatches on it once per tile.
struct TraceGeometry {
    std::unique_ptr<SphereGeometry> sphere;
    std::unique_ptr<MeshGeometry> mesh;

    static std::shared_ptr<const TraceGeometry> makeSphere();
    static std::shared_ptr<const TraceGeometry> makeMesh(const Mesh& mesh);
};

}  // namespace pbr::trace
