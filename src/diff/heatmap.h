// heatmap.h — the FLIP error map as a picture: magma colour map, as the FLIP reference shows it.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "image/image.h"

namespace pbr::diff {

// Entry `index` (clamped to 0..255) of matplotlib's magma map, sRGB-encoded in [0, 1].
glm::vec3 magmaSrgb(int index);

// Pixel error e in [0, 1] -> magma entry round(255 e), returned as a *linear* image with alpha 1,
// so that savePng(image, path, 0 EV, TONEMAP_LINEAR) (shared clamp + sRGB encode) writes the
// magma bytes themselves.
Image flipHeatmap(const std::vector<float>& errors, int width, int height);

}  // namespace pbr::diff
