#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <embree3/rtcore.h>

#include "core/error.h"
#include "core/shading.h"
#include "trace/geometry.h"

namespace pbr::trace {

struct MeshGeometry::Impl {
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;
};

MeshGeometry::MeshGeometry(const Mesh& mesh) : impl_(std::make_unique<Impl>()), mesh_(mesh) {
    const size_t vertexCount = mesh_.positions.size();
    const size_t triangleCount = mesh_.indices.size() / 3;
    if (vertexCount == 0 || triangleCount == 0 || mesh_.indices.size() % 3 != 0)
        throw Error("mesh: no triangles to trace");
    if (mesh_.normals.size() != vertexCount) throw Error("mesh: normals missing");
    for (uint32_t index : mesh_.indices)
        if (index >= vertexCount) throw Error("mesh: vertex index out of range");
    if (mesh_.tangents.size() != vertexCount) mesh_.tangents.assign(vertexCount, glm::vec4(0.0f));
    faceNormals_.resize(triangleCount);
    for (size_t i = 0; i < triangleCount; ++i) {
        const glm::vec3& p0 = mesh_.positions[mesh_.indices[3 * i]];
        const glm::vec3& p1 = mesh_.positions[mesh_.indices[3 * i + 1]];
        const glm::vec3& p2 = mesh_.positions[mesh_.indices[3 * i + 2]];
        glm::vec3 ng = glm::cross(p1 - p0, p2 - p0);
        float ngLen = glm::length(ng);
        faceNormals_[i] = ngLen > 0.0f ? ng / ngLen : glm::vec3(0.0f);
    }
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    for (const glm::vec3& p : mesh_.positions) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    // Spawned rays are offset by a small fraction of the model's size: float positions carry a
    // relative error of ~1e-7, Embree's watertight test a few ulps more.
    float extent = glm::max(glm::max(glm::abs(lo.x), glm::abs(hi.x)),
                            glm::max(glm::max(glm::abs(lo.y), glm::abs(hi.y)),
                                     glm::max(glm::abs(lo.z), glm::abs(hi.z))));
    epsilon_ = 1e-4f * glm::max(extent, 1e-3f);

    impl_->device = rtcNewDevice(nullptr);
    if (!impl_->device) throw Error("embree: cannot create a device");
    impl_->scene = rtcNewScene(impl_->device);
    rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);
    RTCGeometry geometry = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
    // rtcSetNewGeometryBuffer allocates with the padding Embree's SIMD loads need.
    auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
        geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), vertexCount));
    for (size_t i = 0; i < vertexCount; ++i)
        for (int c = 0; c < 3; ++c) vertices[3 * i + size_t(c)] = mesh_.positions[i][c];
    auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), triangleCount));
    for (size_t i = 0; i < mesh_.indices.size(); ++i) indices[i] = mesh_.indices[i];
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(impl_->scene, geometry);
    rtcReleaseGeometry(geometry);
    rtcCommitScene(impl_->scene);
    if (rtcGetDeviceError(impl_->device) != RTC_ERROR_NONE)
        throw Error("embree: building the BVH failed");
}

MeshGeometry::~MeshGeometry() {
    if (impl_->scene) rtcReleaseScene(impl_->scene);
    if (impl_->device) rtcReleaseDevice(impl_->device);
}

bool MeshGeometry::intersect(const Ray& ray, float tMax, RayHit& hit) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit rayHit;
    rayHit.ray.org_x = ray.origin.x;
    rayHit.ray.org_y = ray.origin.y;
    rayHit.ray.org_z = ray.origin.z;
    rayHit.ray.dir_x = ray.direction.x;
    rayHit.ray.dir_y = ray.direction.y;
    rayHit.ray.dir_z = ray.direction.z;
    rayHit.ray.tnear = 0.0f;
    rayHit.ray.tfar = tMax;
    rayHit.ray.time = 0.0f;
    rayHit.ray.mask = 0xFFFFFFFFu;
    rayHit.ray.id = 0;
    rayHit.ray.flags = 0;
    rayHit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rayHit.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(impl_->scene, &context, &rayHit);
    if (rayHit.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
    hit.t = rayHit.ray.tfar;
    hit.primitive = rayHit.hit.primID;
    hit.u = rayHit.hit.u;
    hit.v = rayHit.hit.v;
    return true;
}

void MeshGeometry::intersectCameraRays(glm::vec3 origin, const float* dx, const float* dy,
                                       const float* dz, int count, RayHit* hits,
                                       bool* found) const {
    Ray rays[kRayPacketSize];
    for (int first = 0; first < count; first += kRayPacketSize) {
        const int n = std::min(kRayPacketSize, count - first);
        for (int i = 0; i < n; ++i)
            rays[i] = Ray{origin, glm::vec3(dx[first + i], dy[first + i], dz[first + i])};
        if (count < kRayPacketSize) {
            for (int i = 0; i < n; ++i)
                found[first + i] =
                    intersect(rays[i], std::numeric_limits<float>::infinity(), hits[first + i]);
        } else {
            intersectPacket(rays, n, hits + first, found + first);
        }
    }
}

void MeshGeometry::intersectPacket(const Ray* rays, int count, RayHit* hits, bool* found) const {
    constexpr float kInfinity = std::numeric_limits<float>::infinity();
    if (count == 1) {
        found[0] = intersect(rays[0], kInfinity, hits[0]);
        return;
    }
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    // Camera rays of one pixel: Embree may trace the packet as a whole.
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    alignas(32) int valid[kRayPacketSize];
    RTCRayHit8 packet;
    for (int i = 0; i < kRayPacketSize; ++i) {
        const Ray& ray = rays[i < count ? i : 0];
        valid[i] = i < count ? -1 : 0;
        packet.ray.org_x[i] = ray.origin.x;
        packet.ray.org_y[i] = ray.origin.y;
        packet.ray.org_z[i] = ray.origin.z;
        packet.ray.dir_x[i] = ray.direction.x;
        packet.ray.dir_y[i] = ray.direction.y;
        packet.ray.dir_z[i] = ray.direction.z;
        packet.ray.tnear[i] = 0.0f;
        packet.ray.tfar[i] = kInfinity;
        packet.ray.time[i] = 0.0f;
        packet.ray.mask[i] = 0xFFFFFFFFu;
        packet.ray.id[i] = unsigned(i);
        packet.ray.flags[i] = 0;
        packet.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
        packet.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
    }
    rtcIntersect8(valid, impl_->scene, &context, &packet);
    for (int i = 0; i < count; ++i) {
        found[i] = packet.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID;
        if (!found[i]) continue;
        hits[i].t = packet.ray.tfar[i];
        hits[i].primitive = packet.hit.primID[i];
        hits[i].u = packet.hit.u[i];
        hits[i].v = packet.hit.v[i];
    }
}

bool MeshGeometry::occluded(const Ray& ray, float tMax) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRay r;
    r.org_x = ray.origin.x;
    r.org_y = ray.origin.y;
    r.org_z = ray.origin.z;
    r.dir_x = ray.direction.x;
    r.dir_y = ray.direction.y;
    r.dir_z = ray.direction.z;
    r.tnear = 0.0f;
    r.tfar = tMax;
    r.time = 0.0f;
    r.mask = 0xFFFFFFFFu;
    r.id = 0;
    r.flags = 0;
    rtcOccluded1(impl_->scene, &context, &r);
    // Embree sets tfar to -inf when the ray is blocked.
    return r.tfar < 0.0f;
}

}  // namespace pbr::trace
