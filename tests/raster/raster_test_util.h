// raster_test_util.h — a headless OSMesa context and a Renderer for the rasterizer tests, and
// small image statistics.
#pragma once

#include <memory>
#include <string>

#include "core/scene.h"
#include "gl/context.h"
#include "image/image.h"
#include "raster/renderer.h"

namespace pbr::test {

// One context + renderer with `environment` baked and `model` uploaded. For experiments (the
// accuracy tool), $RASTER_CUBE, $RASTER_PREFILTER and $RASTER_LEVELS override IblSettings.
struct RasterFixture {
    std::unique_ptr<gl::Context> context;
    std::unique_ptr<raster::Renderer> renderer;
    RasterFixture(const std::string& environment, const std::string& model);
};

// The canonical scene of the accuracy tests: sphere, distance 4.2, fov 30, `size` square.
Scene canonicalScene(const std::string& preset, const std::string& environment, int size);

// Sum of |a - b| / sum of |b| over pixels where b's alpha >= 0.5 (pbrview diff's relMAE).
double relativeMae(const Image& test, const Image& reference);
// Mean of |a - b| over all pixels and rgb channels.
double meanAbsDifference(const Image& a, const Image& b);
double coverageSum(const Image& image);

// Where pbrview was built (for the command-line tests).
std::string pbrviewExecutable();

}  // namespace pbr::test
