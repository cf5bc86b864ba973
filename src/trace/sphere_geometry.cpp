#include "core/shading.h"
#include "trace/geometry.h"

namespace pbr::trace {

// The intersection and the frame are the shared shaders/shared/sphere.glsl, which the
// rasterizer's impostor (shaders/raster/sphere.frag) runs per fragment.
bool SphereGeometry::intersect(const Ray& ray, float tMax, RayHit& hit) const {
    float t = shading::sphereIntersect(ray.origin, ray.direction);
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
    const shading::SphereFrame sphere = shading::sphereFrame(ray.origin, ray.direction, hit.t);
    SurfaceFrame f;
    f.position = sphere.position;
    f.geometricNormal = sphere.normal;
    f.normal = sphere.normal;
    f.tangent = sphere.tangent;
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
