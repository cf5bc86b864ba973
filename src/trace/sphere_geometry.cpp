#include "trace/geometry.h"

namespace pbr::trace {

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
