#include "app/screenshot.h"

#include <cstdint>
#include <vector>

#include <glad/gl.h>

#include "core/error.h"
#include "core/shading.h"
#include "image/image_io.h"

namespace pbr::app {

void saveWindowScreenshot(const std::filesystem::path& path, int width, int height) {
    if (path.extension() != ".png")
        throw Error(path.string() + ": screenshots are written as PNG; use a .png file name");
    std::vector<uint8_t> rgba(static_cast<size_t>(width) * static_cast<size_t>(height) * 4u);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    // The window holds display-encoded sRGB bytes. savePng takes linear radiance, so decode with
    // the shared srgbDecode: its encode(decode(code / 255)) returns every 8-bit code exactly.
    Image image(width, height);
    for (int y = 0; y < height; ++y) {
        const uint8_t* row = rgba.data() + static_cast<size_t>(height - 1 - y) * width * 4u;
        for (int x = 0; x < width; ++x) {
            const uint8_t* p = row + static_cast<size_t>(x) * 4u;
            glm::vec3 encoded(p[0], p[1], p[2]);
            image.at(x, y) = glm::vec4(shading::srgbDecode(encoded / 255.0f), 1.0f);
        }
    }
    savePng(image, path, 0.0f, shading::TONEMAP_LINEAR);
}

}  // namespace pbr::app
