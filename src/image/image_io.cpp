// image_io.cpp — format dispatch (by file content, not extension), size checks, atomic saves.
#include "image/image_io.h"

#include <cstring>
#include <fstream>
#include <system_error>

#include "image/atomic_write.h"
#include "image/io_detail.h"

namespace pbr {

namespace fs = std::filesystem;

namespace detail {

std::string quoted(const fs::path& path) {
    // Appending (rather than "'" + string) sidesteps GCC 12's false -Wrestrict (PR 105329).
    std::string text(1, '\'');
    text.append(path.string()).push_back('\'');
    return text;
}

void checkImageSize(const fs::path& path, int64_t width, int64_t height) {
    if (width <= 0 || height <= 0 || width > kMaxImageSide || height > kMaxImageSide ||
        width * height > kMaxImagePixels) {
        throw Error(quoted(path) + ": image size " + std::to_string(width) + "x" +
                    std::to_string(height) + " is empty or absurd (at most " +
                    std::to_string(kMaxImageSide) + " on a side and " +
                    std::to_string(kMaxImagePixels) + " pixels)");
    }
}

std::vector<unsigned char> readFileBytes(const fs::path& path) {
    std::error_code ec;
    if (!fs::exists(path, ec)) throw Error(quoted(path) + ": file not found");
    if (fs::is_directory(path, ec)) throw Error(quoted(path) + ": is a folder, not an image");
    uintmax_t size = fs::file_size(path, ec);
    if (ec) throw Error(quoted(path) + ": cannot read: " + ec.message());
    if (size == 0) throw Error(quoted(path) + ": file is empty");
    if (size > kMaxFileBytes) throw Error(quoted(path) + ": file is absurdly large");
    std::ifstream in(path, std::ios::binary);
    std::vector<unsigned char> bytes(static_cast<size_t>(size));
    if (!in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size))) {
        throw Error(quoted(path) + ": cannot read the file");
    }
    return bytes;
}

void checkWritable(const Image& image, const fs::path& path) {
    checkImageSize(path, image.width, image.height);
    if (image.pixels.size() != static_cast<size_t>(image.width) * image.height) {
        throw Error("cannot write " + quoted(path) + ": image has " +
                    std::to_string(image.pixels.size()) + " pixels, not " +
                    std::to_string(image.width) + "x" + std::to_string(image.height));
    }
}

}  // namespace detail

namespace {

bool startsWith(const std::vector<unsigned char>& bytes, const char* magic, size_t length) {
    return bytes.size() >= length && std::memcmp(bytes.data(), magic, length) == 0;
}

std::string lowerExtension(const fs::path& path) {
    std::string ext = path.extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

}  // namespace

Image loadImage(const fs::path& path) {
    std::vector<unsigned char> bytes = detail::readFileBytes(path);
    // Magic numbers: PNG (ISO 15948 5.2), OpenEXR (0x762f3101 little-endian), Radiance.
    if (startsWith(bytes, "\x89PNG\r\n\x1a\n", 8)) return detail::decodePng(path, bytes);
    if (startsWith(bytes, "\x76\x2f\x31\x01", 4)) return detail::readExr(path);
    if (startsWith(bytes, "#?", 2)) return detail::decodeHdr(path, bytes);
    throw Error(detail::quoted(path) +
                ": not a PNG, Radiance HDR or OpenEXR file (unrecognised header)");
}

void saveExr(const Image& image, const fs::path& path, ExrPrecision precision) {
    detail::checkWritable(image, path);
    detail::atomicWrite(path, [&](const fs::path& temp) {
        detail::writeExrFile(image, temp, precision == ExrPrecision::Half);
    });
}

void savePng(const Image& image, const fs::path& path, float exposureEv, int tonemap) {
    detail::checkWritable(image, path);
    detail::atomicWrite(path, [&](const fs::path& temp) {
        detail::writePngFile(image, temp, exposureEv, tonemap);
    });
}

void saveImage(const Image& image, const fs::path& path, float exposureEv, int tonemap) {
    std::string ext = lowerExtension(path);
    if (ext == ".exr") return saveExr(image, path);
    if (ext == ".png") return savePng(image, path, exposureEv, tonemap);
    throw Error("cannot write " + detail::quoted(path) +
                ": unknown image extension (use .png or .exr)");
}

void saveRender(const Image& image, const fs::path& path, const View& view) {
    if (lowerExtension(path) != ".png" || view.background.kind == BackgroundKind::Transparent)
        return saveImage(image, path, view.exposureEv, view.tonemap);
    Image opaque = image;
    for (glm::vec4& pixel : opaque.pixels) pixel.a = 1.0f;
    savePng(opaque, path, view.exposureEv, view.tonemap);
}

}  // namespace pbr
