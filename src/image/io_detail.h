// io_detail.h — internal to src/image: size limits, file reading and the per-format readers and
// writers that image_io.cpp dispatches to. Every reader checks a header's size BEFORE allocating,
// so a corrupt or hostile header cannot ask for gigabytes.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/error.h"
#include "image/image.h"

namespace pbr::detail {

// 16384 on a side is the largest equirect map in common use (16k Poly Haven HDRIs); 16384 x 8192
// pixels of RGBA float is 2 GiB, the largest allocation a reader will make.
constexpr int64_t kMaxImageSide = 16384;
constexpr int64_t kMaxImagePixels = kMaxImageSide * (kMaxImageSide / 2);
// No image we accept is larger than this on disk (uncompressed 16-bit RGBA plus headers).
constexpr uintmax_t kMaxFileBytes = uintmax_t{1} << 31;

// The path in single quotes, for messages.
std::string quoted(const std::filesystem::path& path);

// Throws pbr::Error naming the file if width x height is empty or absurd.
void checkImageSize(const std::filesystem::path& path, int64_t width, int64_t height);

// The whole file; pbr::Error naming it if it is missing, unreadable, empty or absurdly large.
std::vector<unsigned char> readFileBytes(const std::filesystem::path& path);

// Per-format readers (bytes already read) and writers (to the temporary path atomicWrite gives).
Image decodePng(const std::filesystem::path& path, const std::vector<unsigned char>& bytes);
Image decodeHdr(const std::filesystem::path& path, const std::vector<unsigned char>& bytes);
Image readExr(const std::filesystem::path& path);
void writePngFile(const Image& image, const std::filesystem::path& path, float exposureEv,
                  int tonemap);
void writeExrFile(const Image& image, const std::filesystem::path& path, bool half);

// Throws pbr::Error naming path if the image's size and pixel count disagree or are absurd.
void checkWritable(const Image& image, const std::filesystem::path& path);

}  // namespace pbr::detail
