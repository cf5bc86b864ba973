// side_by_side.cpp — see side_by_side.h.
#include "diff/side_by_side.h"

#include <algorithm>

#include "core/shading.h"

namespace pbr::diff {

Image displayed(const Image& image, float exposureEv, int tonemap) {
    Image out(image.width, image.height);
    for (size_t i = 0; i < image.pixels.size(); ++i) {
        glm::vec3 rgb(image.pixels[i]);
        // tonemap() output is already in [0, 1], so the clamp of TONEMAP_LINEAR leaves it alone.
        glm::vec3 shown = shading::tonemap(shading::applyExposure(rgb, exposureEv), tonemap);
        out.pixels[i] = glm::vec4(shown, 1.0f);
    }
    return out;
}

Image sideBySide(const std::vector<Image>& panels, int gap) {
    if (panels.empty()) return Image();
    int width = 0, height = 0;
    for (const Image& p : panels) {
        width += p.width;
        height = std::max(height, p.height);
    }
    width += gap * static_cast<int>(panels.size() - 1);
    Image out(width, height, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    int x0 = 0;
    for (const Image& p : panels) {
        for (int y = 0; y < p.height; ++y)
            for (int x = 0; x < p.width; ++x) out.at(x0 + x, y) = p.at(x, y);
        x0 += p.width + gap;
    }
    return out;
}

}  // namespace pbr::diff
