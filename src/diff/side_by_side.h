// side_by_side.h — panels next to each other in one picture (raster | trace | heat map for
// `pbrview compare` and the regression report).
#pragma once

#include <vector>

#include "image/image.h"

namespace pbr::diff {

// The linear image as it is displayed (exposure and tone map of shaders/shared/tonemap.glsl),
// still linear and opaque, so that savePng(result, path, 0 EV, TONEMAP_LINEAR) writes exactly
// the bytes savePng(image, path, exposureEv, tonemap) would, minus the coverage alpha.
Image displayed(const Image& image, float exposureEv, int tonemap);

// The panels left to right, all of the first one's height (shorter ones padded with black); a
// panel-wide gap of `gap` black pixels between them.
Image sideBySide(const std::vector<Image>& panels, int gap = 2);

}  // namespace pbr::diff
