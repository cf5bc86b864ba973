// image.h — the linear HDR image both renderers return: RGBA float, row 0 at the top,
// rgb = linear Rec.709 radiance, a = coverage (1 where the model covers the pixel).
#pragma once

#include <vector>

#include <glm/glm.hpp>

namespace pbr {

struct Image {
    int width = 0;
    int height = 0;
    std::vector<glm::vec4> pixels;  // width * height, row-major from the top row

    Image() = default;
    Image(int w, int h, glm::vec4 fill = glm::vec4(0.0f))
        : width(w), height(h), pixels(static_cast<size_t>(w) * static_cast<size_t>(h), fill) {}
    glm::vec4& at(int x, int y) { return pixels[static_cast<size_t>(y) * width + x]; }
    const glm::vec4& at(int x, int y) const { return pixels[static_cast<size_t>(y) * width + x]; }
};

}  // namespace pbr
