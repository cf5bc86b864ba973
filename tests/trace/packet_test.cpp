// MeshGeometry::intersectPacket against intersect() ray by ray on the shader ball. The tracer
// casts a run's camera rays (up to 64 of a pixel's samples) as packets only when the run holds
// at least one packet (MeshGeometry::intersectCameraRays), so a render is deterministic across
// spp and thread counts only if the two give the same hits bit for bit: hit or miss, t,
// primitive and barycentrics.
#include <bit>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "core/mesh.h"
#include "trace/geometry.h"

namespace pbr::test {
namespace {

TEST(MeshPacket, PacketHitsEqualRayByRayHitsBitwise) {
    const Mesh mesh = loadModel("shaderball");
    trace::MeshGeometry geometry(mesh);
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (const glm::vec3& p : mesh.positions) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    const glm::vec3 centre = 0.5f * (lo + hi);
    const float radius = 0.5f * glm::length(hi - lo);

    std::mt19937 rng(20261213u);
    std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
    auto onSphere = [&] {
        float z = 2.0f * uniform(rng) - 1.0f, phi = 6.2831853f * uniform(rng);
        float s = std::sqrt(std::max(0.0f, 1.0f - z * z));
        return glm::vec3(s * std::cos(phi), s * std::sin(phi), z);
    };
    constexpr int kPackets = 3000;
    int rays = 0, hitCount = 0, mismatches = 0;
    for (int p = 0; p < kPackets; ++p) {
        // A camera 1.5-4 radii from the centre; the packet is the rays of one "pixel": one origin,
        // directions within a small cone around an aim point inside the bounds (as the tracer's
        // camera rays of one pixel), and every fourth packet incoherent (aims anywhere).
        const glm::vec3 origin = centre + radius * (1.5f + 2.5f * uniform(rng)) * onSphere();
        const glm::vec3 aim = centre + radius * uniform(rng) * onSphere();
        const bool coherent = p % 4 != 0;
        const int count = p % 7 == 0 ? 1 + p % trace::kRayPacketSize : trace::kRayPacketSize;
        trace::Ray packet[trace::kRayPacketSize];
        for (int i = 0; i < count; ++i) {
            glm::vec3 target = coherent ? aim + 0.01f * radius * onSphere()
                                        : centre + radius * uniform(rng) * onSphere();
            packet[i] = {origin, glm::normalize(target - origin)};
        }
        trace::RayHit hits[trace::kRayPacketSize];
        bool found[trace::kRayPacketSize];
        geometry.intersectPacket(packet, count, hits, found);
        for (int i = 0; i < count; ++i) {
            trace::RayHit single;
            const bool alone = geometry.intersect(packet[i], INFINITY, single);
            ++rays;
            hitCount += alone;
            bool same = alone == found[i];
            if (same && alone)
                same = std::bit_cast<uint32_t>(single.t) == std::bit_cast<uint32_t>(hits[i].t) &&
                       single.primitive == hits[i].primitive &&
                       std::bit_cast<uint32_t>(single.u) == std::bit_cast<uint32_t>(hits[i].u) &&
                       std::bit_cast<uint32_t>(single.v) == std::bit_cast<uint32_t>(hits[i].v);
            if (!same && ++mismatches <= 10)
                ADD_FAILURE() << "packet " << p << " lane " << i << ": single " << alone << " t "
                              << single.t << " prim " << single.primitive << " u " << single.u
                              << " v " << single.v << "; packet " << found[i] << " t " << hits[i].t
                              << " prim " << hits[i].primitive << " u " << hits[i].u << " v "
                              << hits[i].v;
        }
    }
    EXPECT_EQ(mismatches, 0) << "of " << rays << " rays";
    // Both outcomes are exercised (a test of only misses would prove nothing).
    EXPECT_GT(hitCount, rays / 4);
    EXPECT_LT(hitCount, rays);
}

}  // namespace
}  // namespace pbr::test
