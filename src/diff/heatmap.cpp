// heatmap.cpp — FLIP error map -> magma image (see heatmap.h).
#include "diff/heatmap.h"

#include <algorithm>
#include <cmath>

#include "core/shading.h"

namespace pbr::diff {

Image flipHeatmap(const std::vector<float>& errors, int width, int height) {
    Image image(width, height, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    for (size_t i = 0; i < image.pixels.size() && i < errors.size(); ++i) {
        float e = std::isfinite(errors[i]) ? std::clamp(errors[i], 0.0f, 1.0f) : 1.0f;
        glm::vec3 srgb = magmaSrgb(static_cast<int>(std::lround(255.0f * e)));
        image.pixels[i] = glm::vec4(shading::srgbDecode(srgb), 1.0f);
    }
    return image;
}

}  // namespace pbr::diff
