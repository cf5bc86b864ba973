#include <cmath>

#include "trace/geometry.h"

namespace pbr::trace {

// Ray-sphere for |P| = 1 with a unit direction: t^2 + 2 b t + c = 0, b = o.d, c = o.o - 1. The
// discriminant is formed as 1 - |o - b d|^2 (Haines et al., Ray Tracing Gems ch. 7, eq. 10),
// which keeps its precision when the ray starts far away (c large) or nearly grazes.
bool SphereGeometry::intersect(const Ray& ray, float tMax, RayHit& hit) const {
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

bool SphereGeometry::occluded(const Ray& ray, float tMax) const {
    RayHit hit;
    return intersect(ray, tMax, hit);
}

SurfaceFrame SphereGeometry::frame(const Ray& ray, const RayHit& hit) const {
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

std::shared_ptr<const TraceGeometry> TraceGeometry::makeSphere() {
    auto g = std::make_shared<TraceGeometry>();
    g->sphere = std::make_unique<SphereGeometry>();
    return g;
}

std::shared_ptr<const TraceGeometry> TraceGeometry::makeMesh(const Mesh& mesh) {
    auto g = std::make_shared<TraceGeometry>();
    g->mesh = std::make_unique<MeshGeometry>(mesh);
    return g;
}

}  // namespace pbr::trace
