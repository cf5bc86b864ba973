// trace_test_util.h — shared helpers of the tracer tests: synthetic environments (no files),
// a procedural UV-sphere mesh for the Embree path, and renders with per-pixel error bars.
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "core/mesh.h"
#include "core/scene.h"
#include "image/image.h"
#include "trace/tracer.h"

namespace pbr::test {

// An equirect map whose texel (x, y) holds radiance(direction of the texel centre).
Image proceduralEnvironment(int width, int height,
                            const std::function<glm::vec3(glm::vec3)>& radiance);
// Constant radiance `value` (the white furnace).
Image constantEnvironment(float value);
// A sky gradient with a small bright "sun": the glossy-material scene of the estimator tests.
Image sunSkyEnvironment();

// A direction uniform on the unit sphere from two uniform numbers in [0, 1) (z = 1 - 2 u1).
glm::vec3 uniformSphere(float u1, float u2);

// The unit UV sphere as a mesh: normals = positions, tangents along increasing u (azimuth).
Mesh uvSphereMesh(int segments, int rings);

// The canonical camera (distance 4.2, fov 30) at `size` x `size`, the given material.
Scene sphereScene(const Material& material, int size);

struct TraceResult {
    Image image;
    std::vector<float> variance;  // per-pixel variance of one sample's luminance
    int spp;
    // Standard error of pixel i's luminance mean.
    double standardError(size_t i) const;
};

TraceResult traceScene(const Scene& scene, const Image& environment, int spp,
                       trace::TraceOptions options = {},
                       std::shared_ptr<const trace::TraceGeometry> geometry = nullptr);

// Lambert (model 1) material with the given albedo.
Material lambert(float albedo);

}  // namespace pbr::test
