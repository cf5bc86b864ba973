// regression_scenes.h — the image-regression scene list (tests/regression/scenes.json): each entry
// is a pbr::Scene in its JSON form (src/core/scene.h) plus a name and the tolerance its golden is
// held to.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/scene.h"
#include "image/image.h"

namespace pbr::regression {

struct RegressionScene {
    std::string name;  // also the golden's file name: golden/<name>.png
    Scene scene;
    double flipTolerance;  // fail when the mean LDR-FLIP against the golden exceeds this
    std::string preset;    // the "material" preset name, empty for an inline material
    bool refine = false;   // "refine": true renders the refined frame (raster::kRefinePasses)
};

// Reads the list; throws pbr::Error naming the file and the entry that is wrong. Every entry
// starts from the file's "defaults" object, then its own keys.
std::vector<RegressionScene> loadRegressionScenes(const std::filesystem::path& path);

// The rasterizer's output as the golden stores it: the scene's exposure and tone map, sRGB
// 8-bit (PNG, written atomically) — and read back, so that a check compares the same bytes a
// re-baseline would have written.
void writeRegressionPng(const Image& image, const Scene& scene, const std::filesystem::path& path);

}  // namespace pbr::regression
