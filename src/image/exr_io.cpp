// exr_io.cpp — OpenEXR through the library's general InputFile/OutputFile, which decodes every
// compression OpenEXR 3 knows (ZIP, PIZ, DWAA/DWAB, B44, ...), scanline or tiled, half or float.
#include <exception>
#include <string>
#include <thread>
#include <vector>

#include <Imath/half.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>

#include "image/io_detail.h"

namespace pbr::detail {

namespace fs = std::filesystem;

namespace {

int exrThreads() {
    return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

}  // namespace

Image readExr(const fs::path& path) {
    try {
        Imf::InputFile file(path.c_str(), exrThreads());
        const Imath::Box2i window = file.header().dataWindow();
        checkImageSize(path, int64_t(window.max.x) - window.min.x + 1,
                       int64_t(window.max.y) - window.min.y + 1);
        Image image(window.max.x - window.min.x + 1, window.max.y - window.min.y + 1,
                    glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));

        const Imf::ChannelList& channels = file.header().channels();
        const bool hasRgb =
            channels.findChannel("R") || channels.findChannel("G") || channels.findChannel("B");
        const bool hasLuminance = channels.findChannel("Y") != nullptr;
        if (!hasRgb && !hasLuminance) {
            std::string names;
            for (auto it = channels.begin(); it != channels.end(); ++it) {
                names += std::string(names.empty() ? "" : ", ") + it.name();
            }
            throw Error(quoted(path) + ": EXR has no R, G, B or Y channel (channels: " + names +
                        ")");
        }
        // Slices straight into the vec4 pixels; absent channels keep their fill value
        // (0 for colour, 1 for alpha, as the OpenEXR conventions say).
        constexpr size_t xStride = sizeof(glm::vec4);
        const size_t yStride = xStride * static_cast<size_t>(image.width);
        auto* base = reinterpret_cast<char*>(image.pixels.data());
        auto slice = [&](int component, double fill) {
            return Imf::Slice::Make(Imf::FLOAT, base + component * sizeof(float), window, xStride,
                                    yStride, 1, 1, fill);
        };
        Imf::FrameBuffer frame;
        if (hasRgb) {
            frame.insert("R", slice(0, 0.0));
            frame.insert("G", slice(1, 0.0));
            frame.insert("B", slice(2, 0.0));
        } else {
            // Luminance-only file: read Y into red, copied to green and blue below.
            frame.insert("Y", slice(0, 0.0));
        }
        frame.insert("A", slice(3, 1.0));
        file.setFrameBuffer(frame);
        file.readPixels(window.min.y, window.max.y);
        if (!hasRgb) {
            for (glm::vec4& px : image.pixels) px.y = px.z = px.x;
        }
        return image;
    } catch (const Error&) {
        throw;
    } catch (const std::exception& e) {
        throw Error(quoted(path) + ": corrupt or unreadable OpenEXR file (" + e.what() + ")");
    }
}

void writeExrFile(const Image& image, const fs::path& path, bool half) {
    Imf::Header header(image.width, image.height);
    // ZIP: lossless, widely supported, and a fraction of the size of uncompressed float.
    header.compression() = Imf::ZIP_COMPRESSION;
    const char* names[4] = {"R", "G", "B", "A"};
    const Imf::PixelType fileType = half ? Imf::HALF : Imf::FLOAT;
    for (const char* name : names) header.channels().insert(name, Imf::Channel(fileType));

    // OpenEXR converts pixel types only when reading, so half output needs a half frame buffer
    // (Imath's float -> half conversion rounds to nearest).
    std::vector<Imath::half> halves;
    if (half) {
        halves.reserve(image.pixels.size() * 4);
        for (const glm::vec4& p : image.pixels)
            for (int c = 0; c < 4; ++c) halves.emplace_back(p[c]);
    }
    const size_t channelSize = half ? sizeof(Imath::half) : sizeof(float);
    const size_t xStride = 4 * channelSize;
    const size_t yStride = xStride * static_cast<size_t>(image.width);
    // OpenEXR's slices take non-const pointers even for writing; the data is only read.
    auto* base = half ? reinterpret_cast<char*>(halves.data())
                      : const_cast<char*>(reinterpret_cast<const char*>(image.pixels.data()));
    Imf::FrameBuffer frame;
    for (int c = 0; c < 4; ++c) {
        frame.insert(names[c], Imf::Slice(fileType, base + static_cast<size_t>(c) * channelSize,
                                          xStride, yStride));
    }
    Imf::OutputFile file(path.c_str(), header, exrThreads());
    file.setFrameBuffer(frame);
    file.writePixels(image.height);
}

}  // namespace pbr::detail
