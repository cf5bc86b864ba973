#include "trace_test_util.h"

#include <algorithm>
#include <cmath>

#include "core/shading.h"

namespace pbr::test {

Image proceduralEnvironment(int width, int height,
                            const std::function<glm::vec3(glm::vec3)>& radiance) {
    Image image(width, height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            glm::vec2 uv((float(x) + 0.5f) / float(width), (float(y) + 0.5f) / float(height));
            image.at(x, y) = glm::vec4(radiance(shading::equirectDirectionFromUv(uv)), 1.0f);
        }
    return image;
}

Image constantEnvironment(float value) {
    return Image(64, 32, glm::vec4(value, value, value, 1));
}

Image sunSkyEnvironment() {
    const glm::vec3 sun = glm::normalize(glm::vec3(0.5f, 0.7f, 0.5f));
    return proceduralEnvironment(256, 128, [sun](glm::vec3 d) {
        glm::vec3 sky =
            glm::mix(glm::vec3(0.1f, 0.1f, 0.1f), glm::vec3(0.3f, 0.5f, 0.9f), 0.5f + 0.5f * d.y);
        // A ~6 degree disc 50x brighter than the sky.
        return glm::dot(d, sun) > 0.9945f ? glm::vec3(50.0f) : sky;
    });
}

glm::vec3 uniformSphere(float u1, float u2) {
    float z = 1.0f - 2.0f * u1;
    float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
    float phi = shading::TWO_PI * u2;
    return glm::vec3(r * std::cos(phi), r * std::sin(phi), z);
}

Mesh uvSphereMesh(int segments, int rings) {
    Mesh mesh;
    for (int r = 0; r <= rings; ++r) {
        for (int s = 0; s <= segments; ++s) {
            glm::vec2 uv(float(s) / float(segments), float(r) / float(rings));
            glm::vec3 p = shading::equirectDirectionFromUv(uv);
            mesh.positions.push_back(p);
            mesh.normals.push_back(p);
            mesh.uvs.push_back(uv);
            float phi = (uv.x - 0.5f) * shading::TWO_PI;
            mesh.tangents.emplace_back(std::cos(phi), 0.0f, std::sin(phi), 1.0f);
        }
    }
    auto index = [segments](int r, int s) { return uint32_t(r * (segments + 1) + s); };
    for (int r = 0; r < rings; ++r)
        for (int s = 0; s < segments; ++s) {
            // Counter-clockwise seen from outside (glTF front faces).
            uint32_t a = index(r, s), b = index(r + 1, s), c = index(r + 1, s + 1),
                     d = index(r, s + 1);
            mesh.indices.insert(mesh.indices.end(), {a, c, b, a, d, c});
        }
    return mesh;
}

Scene sphereScene(const Material& material, int size) {
    Scene scene;
    scene.material = material;
    scene.view.width = size;
    scene.view.height = size;
    return scene;
}

double TraceResult::standardError(size_t i) const {
    return std::sqrt(double(variance[i]) / double(spp));
}

TraceResult traceScene(const Scene& scene, const Image& environment, int spp,
                       trace::TraceOptions options,
                       std::shared_ptr<const trace::TraceGeometry> geometry) {
    trace::ProgressiveTracer tracer(options);
    tracer.reset(scene, std::make_shared<trace::EnvironmentMap>(environment),
                 geometry ? geometry : trace::TraceGeometry::makeSphere());
    tracer.addSamples(spp);
    return TraceResult{tracer.image(), tracer.luminanceVariance(), spp};
}

Material lambert(float albedo) {
    Material m = shading::makeDefaultMaterial();
    m.model = shading::MATERIAL_MODEL_LAMBERT;
    m.baseColor = glm::vec3(albedo);
    return m;
}

}  // namespace pbr::test
