#include "raster_test_util.h"

#include <cmath>
#include <cstdlib>

#include "core/mesh.h"
#include "image/environment.h"

namespace pbr::test {

RasterFixture::RasterFixture(const std::string& environment, const std::string& model) {
    Image env = loadEnvironment(environment);
    context = gl::createHeadlessContext(gl::Backend::OSMesa);
    renderer = std::make_unique<raster::Renderer>();
    ibl::IblSettings settings;
    if (const char* v = std::getenv("RASTER_CUBE")) settings.cubeSize = std::atoi(v);
    if (const char* v = std::getenv("RASTER_PREFILTER")) settings.prefilterSize = std::atoi(v);
    if (const char* v = std::getenv("RASTER_LEVELS")) settings.prefilterLevels = std::atoi(v);
    renderer->setEnvironment(env, settings);
    renderer->loadModel(model);
}

Scene canonicalScene(const std::string& preset, const std::string& environment, int size) {
    Scene scene = defaultScene();
    scene.material = loadMaterial(preset);
    scene.environment = environment;
    scene.view.width = size;
    scene.view.height = size;
    return scene;
}

double relativeMae(const Image& test, const Image& reference) {
    double num = 0.0, den = 0.0;
    for (size_t k = 0; k < reference.pixels.size(); ++k) {
        if (reference.pixels[k].a < 0.5f) continue;
        for (int c = 0; c < 3; ++c) {
            num += std::abs(static_cast<double>(test.pixels[k][c]) - reference.pixels[k][c]);
            den += std::abs(static_cast<double>(reference.pixels[k][c]));
        }
    }
    return den > 0.0 ? num / den : 0.0;
}

double meanAbsDifference(const Image& a, const Image& b) {
    double sum = 0.0;
    for (size_t k = 0; k < a.pixels.size(); ++k)
        for (int c = 0; c < 3; ++c)
            sum += std::abs(static_cast<double>(a.pixels[k][c]) - b.pixels[k][c]);
    return sum / (3.0 * static_cast<double>(a.pixels.size()));
}

double coverageSum(const Image& image) {
    double sum = 0.0;
    for (const glm::vec4& p : image.pixels) sum += p.a;
    return sum;
}

std::string pbrviewExecutable() {
    return PBRVIEW_EXECUTABLE;
}

}  // namespace pbr::test
