// png_io.cpp — 8/16-bit PNG through stb_image / stb_image_write. Colour goes through the shared
// transfer functions (shaders/shared/color.glsl, tonemap.glsl): no second copy of them here.
#include <algorithm>
#include <climits>
#include <cmath>
#include <fstream>
#include <memory>
#include <thread>

#include <stb_image.h>
#include <stb_image_write.h>

#include "core/shading.h"
#include "image/io_detail.h"

namespace pbr::detail {

namespace fs = std::filesystem;

namespace {

// The size the IHDR chunk claims (PNG spec 11.2.2: it is the first chunk, width and height are
// 4-byte big-endian at file offsets 16 and 20), read before stb so that an absurd size gets our
// own message: stbi_info_from_memory reports "unknown image type" for it once every format has
// refused, which hides the reason.
void checkPngHeaderSize(const fs::path& path, const std::vector<unsigned char>& bytes) {
    static const unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', 0x0d, 0x0a, 0x1a, 0x0a};
    if (bytes.size() < 24 || !std::equal(kSignature, kSignature + 8, bytes.begin()) ||
        !std::equal(bytes.begin() + 12, bytes.begin() + 16, "IHDR")) {
        throw Error(quoted(path) + ": corrupt PNG (no PNG signature and IHDR chunk)");
    }
    auto bigEndian = [&](size_t offset) {
        return (int64_t{bytes[offset]} << 24) | (int64_t{bytes[offset + 1]} << 16) |
               (int64_t{bytes[offset + 2]} << 8) | int64_t{bytes[offset + 3]};
    };
    checkImageSize(path, bigEndian(16), bigEndian(20));
}

}  // namespace

Image decodePng(const fs::path& path, const std::vector<unsigned char>& bytes) {
    checkPngHeaderSize(path, bytes);
    const auto* data = bytes.data();
    const int length = static_cast<int>(bytes.size());
    int width = 0, height = 0, channels = 0;
    if (!stbi_info_from_memory(data, length, &width, &height, &channels)) {
        throw Error(quoted(path) + ": corrupt PNG (" + stbi_failure_reason() + ")");
    }
    checkImageSize(path, width, height);

    const bool sixteenBit = stbi_is_16_bit_from_memory(data, length) != 0;
    const float maxCode = sixteenBit ? 65535.0f : 255.0f;
    std::unique_ptr<void, void (*)(void*)> decoded(nullptr, stbi_image_free);
    if (sixteenBit) {
        decoded.reset(stbi_load_16_from_memory(data, length, &width, &height, &channels, 4));
    } else {
        decoded.reset(stbi_load_from_memory(data, length, &width, &height, &channels, 4));
    }
    if (!decoded) throw Error(quoted(path) + ": corrupt PNG (" + stbi_failure_reason() + ")");

    // 8-bit: 256 codes, so decode each once through the shared srgbDecode.
    float table[256];
    for (int code = 0; code < 256; ++code) {
        table[code] = shading::srgbDecode(static_cast<float>(code) / 255.0f);
    }
    Image image(width, height);
    const size_t count = image.pixels.size();
    for (size_t i = 0; i < count; ++i) {
        glm::vec4& px = image.pixels[i];
        if (sixteenBit) {
            const auto* s = static_cast<const uint16_t*>(decoded.get()) + 4 * i;
            px = glm::vec4(shading::srgbDecode(s[0] / maxCode), shading::srgbDecode(s[1] / maxCode),
                           shading::srgbDecode(s[2] / maxCode), s[3] / maxCode);
        } else {
            const auto* s = static_cast<const unsigned char*>(decoded.get()) + 4 * i;
            // Alpha is coverage, stored linearly (PNG spec 12.4: alpha is never gamma-encoded).
            px = glm::vec4(table[s[0]], table[s[1]], table[s[2]], s[3] / maxCode);
        }
    }
    return image;
}

namespace {

// stb_image_write sizes its buffers in int (stbiw__write_png_to_mem: (w * 4 + 1) * h for the
// filtered rows, then the deflate output and the chunks on top): past INT_MAX / 2 bytes of RGBA
// that arithmetic can overflow, so such an image is refused before stb sees it.
void checkPngEncodable(const Image& image, const fs::path& path) {
    const int64_t bytes = int64_t{image.width} * int64_t{image.height} * 4;
    if (bytes > INT_MAX / 2)
        throw Error("cannot write " + quoted(path) + ": a " + std::to_string(image.width) + "x" +
                    std::to_string(image.height) + " image is too large for the PNG encoder (" +
                    std::to_string(bytes) + " bytes of RGBA, at most " +
                    std::to_string(INT_MAX / 2) + ")");
}

void appendBytes(void* context, void* data, int size) {
    auto* out = static_cast<std::vector<unsigned char>*>(context);
    const auto* bytes = static_cast<const unsigned char*>(data);
    out->insert(out->end(), bytes, bytes + size);
}

}  // namespace

void writePngFile(const Image& image, const fs::path& path, float exposureEv, int tonemap) {
    checkPngEncodable(image, path);
    std::vector<unsigned char> rgba(image.pixels.size() * 4);
    auto quantize = [](float v) {
        // Round to nearest 8-bit code; NaN maps to 0 (std::clamp would pass it through).
        float c = std::isnan(v) ? 0.0f : std::clamp(v, 0.0f, 1.0f);
        return static_cast<unsigned char>(std::lround(c * 255.0f));
    };
    auto encode = [&](size_t begin, size_t end) {
        for (size_t i = begin; i < end; ++i) {
            const glm::vec4& px = image.pixels[i];
            glm::vec3 display =
                shading::displayEncode(glm::vec3(px.x, px.y, px.z), exposureEv, tonemap);
            rgba[4 * i + 0] = quantize(display.x);
            rgba[4 * i + 1] = quantize(display.y);
            rgba[4 * i + 2] = quantize(display.z);
            rgba[4 * i + 3] = quantize(px.w);
        }
    };
    // The tone map and sRGB encode were ~8 ms CPU of a 512x512 save, on one core while the
    // other idled at the end of `pbrview render`: the second half runs on a second thread.
    // Each pixel is encoded alone, so the bytes do not depend on the split.
    const size_t count = image.pixels.size();
    if (count >= (size_t{1} << 16)) {
        std::thread second(encode, count / 2, count);
        encode(0, count / 2);
        second.join();
    } else {
        encode(0, count);
    }
    // Encoded in memory and written here: stbi_write_png ignores fwrite's and fclose's errors,
    // so a full disk gave a truncated file that atomicWrite then renamed over a good one.
    std::vector<unsigned char> png;
    if (!stbi_write_png_to_func(appendBytes, &png, image.width, image.height, 4, rgba.data(),
                                image.width * 4))
        throw Error("cannot write " + quoted(path) + ": stb_image_write could not encode it");
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
    out.close();  // the last buffered bytes reach the disk (or fail) here
    if (!out)
        throw Error("cannot write " + quoted(path) + ": writing " + std::to_string(png.size()) +
                    " bytes failed (disk full or not writable?)");
}

}  // namespace pbr::detail
