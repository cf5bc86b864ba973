// geometry.h — what the path tracer intersects: the analytic unit sphere of the canonical scene
// (exact intersection) or a triangle mesh through Embree 3. The integrator is a template over
// the two (no virtual call per ray); TraceGeometry holds one of them.
#pragma once

#include <algorithm>
#include <limits>
#include <memory>
#include <vector>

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

// Radius-1 sphere at the origin (the canonical scene), through the shared
// shaders/shared/sphere.glsl (hit and frame; tangent along increasing equirect azimuth, dP/dphi ~
// (-P.z, 0, P.x)), which the rasterizer's sphere impostor evaluates too.
struct SphereGeometry {
    bool intersect(const Ray& ray, float tMax, RayHit& hit) const;
    // The closest hits of `count` rays from `origin` along (dx[i], dy[i], dz[i]) with tMax =
    // infinity (a pixel's camera rays): intersect() ray by ray, in a loop the compiler vectorizes.
    void intersectCameraRays(glm::vec3 origin, const float* dx, const float* dy, const float* dz,
                             int count, RayHit* hits, bool* found) const;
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
    explicit MeshGeometry(const Mesh& mesh);  // throws pbr::Error for an empty/invalid mesh
    ~MeshGeometry();
    MeshGeometry(const MeshGeometry&) = delete;
    MeshGeometry& operator=(const MeshGeometry&) = delete;

    bool intersect(const Ray& ray, float tMax, RayHit& hit) const;
    // The closest hits of `count` (<= kRayPacketSize) rays with tMax = infinity, traced together
    // (rtcIntersect8): the camera rays of one pixel share the BVH nodes they visit, so a packet
    // costs little more than one ray. The same hits as intersect() ray by ray.
    void intersectPacket(const Ray* rays, int count, RayHit* hits, bool* found) const;
    // The closest hits of a pixel's `count` camera rays (from `origin` along (dx[i], dy[i],
    // dz[i]), tMax = infinity): packets of kRayPacketSize where there are that many, else ray by
    // ray (a pass of one or a few samples, the GUI's and the first ones of `pbrview trace`, costs
    // less so).
    void intersectCameraRays(glm::vec3 origin, const float* dx, const float* dy, const float* dz,
                             int count, RayHit* hits, bool* found) const;
    bool occluded(const Ray& ray, float tMax) const;
    SurfaceFrame frame(const Ray& ray, const RayHit& hit) const;
    float epsilon() const { return epsilon_; }

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    Mesh mesh_;
    // Per triangle: the unit normal of its plane, normalize(cross(p1 - p0, p2 - p0)), or 0 for a
    // degenerate one (frame() then takes -ray.direction): computed once here instead of per hit.
    std::vector<glm::vec3> faceNormals_;
    float epsilon_;
};

// The sphere's per-ray functions are inline: the integrator's flattened loop takes them in, with
// no call, no RayHit or SurfaceFrame through memory, per ray (callgrind: 3.9% fewer
// instructions per canonical sphere path than out of line; the same bits).
// The intersection and the frame are the shared shaders/shared/sphere.glsl, which the
// rasterizer's impostor (shaders/raster/sphere.frag) runs per fragment.
inline bool SphereGeometry::intersect(const Ray& ray, float tMax, RayHit& hit) const {
    float t = shading::sphereIntersect(ray.origin, ray.direction);
    if (!(t > 0.0f) || t >= tMax) return false;
    hit.t = t;
    hit.primitive = 0;
    hit.u = hit.v = 0.0f;
    return true;
}

inline void SphereGeometry::intersectCameraRays(glm::vec3 origin, const float* dx, const float* dy,
                                                const float* dz, int count, RayHit* hits,
                                                bool* found) const {
    constexpr int kMaxRays = 64;
    float t[kMaxRays];
    for (int first = 0; first < count; first += kMaxRays) {
        const int n = std::min(kMaxRays, count - first);
        for (int i = 0; i < n; ++i)
            t[i] = shading::sphereIntersect(origin,
                                            glm::vec3(dx[first + i], dy[first + i], dz[first + i]));
        for (int i = 0; i < n; ++i) {
            found[first + i] = t[i] > 0.0f && t[i] < std::numeric_limits<float>::infinity();
            hits[first + i] = RayHit{t[i], 0u, 0.0f, 0.0f};
        }
    }
}

inline bool SphereGeometry::occluded(const Ray& ray, float tMax) const {
    RayHit hit;
    return intersect(ray, tMax, hit);
}

inline SurfaceFrame SphereGeometry::frame(const Ray& ray, const RayHit& hit) const {
    const shading::SphereFrame sphere = shading::sphereFrame(ray.origin, ray.direction, hit.t);
    SurfaceFrame f;
    f.position = sphere.position;
    f.geometricNormal = sphere.normal;
    f.normal = sphere.normal;
    f.tangent = sphere.tangent;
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
    glm::vec3 ng = faceNormals_[hit.primitive];
    if (!(ng.x != 0.0f || ng.y != 0.0f || ng.z != 0.0f)) ng = -ray.direction;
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
