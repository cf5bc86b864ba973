// PNG: the sRGB decode goes through the shared color.glsl, writes round-trip, bad files fail.
#include <stb_image.h>
#include <stb_image_write.h>

#include <cmath>
#include <memory>
#include <random>

#include <gtest/gtest.h>

#include "core/shading.h"
#include "image/image_io.h"
#include "image/io_detail.h"
#include "temp_dir.h"

namespace pbr {
namespace {

using test::TempDir;

// A 256x1 8-bit RGBA PNG holding every code in red, its complement in green, alpha = code.
std::filesystem::path writeRamp(const TempDir& dir) {
    std::vector<unsigned char> rgba(256 * 4);
    for (int i = 0; i < 256; ++i) {
        rgba[4 * i + 0] = static_cast<unsigned char>(i);
        rgba[4 * i + 1] = static_cast<unsigned char>(255 - i);
        rgba[4 * i + 2] = 128;
        rgba[4 * i + 3] = static_cast<unsigned char>(i);
    }
    auto path = dir / "ramp.png";
    EXPECT_TRUE(stbi_write_png(path.c_str(), 256, 1, 4, rgba.data(), 256 * 4));
    return path;
}

TEST(Png, DecodesEveryCodeThroughSharedSrgbDecode) {
    TempDir dir;
    Image image = loadImage(writeRamp(dir));
    ASSERT_EQ(image.width, 256);
    ASSERT_EQ(image.height, 1);
    for (int i = 0; i < 256; ++i) {
        const float code = static_cast<float>(i) / 255.0f;
        // Exact equality: the loader must call the very same shared function.
        EXPECT_EQ(image.at(i, 0).x, shading::srgbDecode(code)) << i;
        EXPECT_EQ(image.at(i, 0).y, shading::srgbDecode(static_cast<float>(255 - i) / 255.0f)) << i;
        EXPECT_EQ(image.at(i, 0).w, code) << "alpha is linear coverage, not sRGB: " << i;
    }
    // Spot values of IEC 61966-2-1 itself, so a broken shared function also fails here.
    EXPECT_NEAR(image.at(128, 0).x, 0.2158605f, 1e-6f);
    EXPECT_NEAR(image.at(255, 0).x, 1.0f, 1e-7f);
    EXPECT_EQ(image.at(0, 0).x, 0.0f);
}

TEST(Png, SaveThenLoadRoundTripsWithinQuantisation) {
    TempDir dir;
    Image image(17, 9);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            image.at(x, y) =
                glm::vec4(float(x) / 16.0f, float(y) / 8.0f, 0.25f, float(x + y) / 24.0f);
    auto path = dir / "round.png";
    savePng(image, path, 0.0f, shading::TONEMAP_LINEAR);
    Image back = loadImage(path);
    ASSERT_EQ(back.width, 17);
    ASSERT_EQ(back.height, 9);
    float worst = 0.0f, worstAlpha = 0.0f;
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            // Compare in the encoded domain: 8 bits round to within half a code.
            glm::vec3 want = shading::srgbEncode(glm::vec3(image.at(x, y)));
            glm::vec3 got = shading::srgbEncode(glm::vec3(back.at(x, y)));
            worst = std::max(worst, glm::length(want - got) / std::sqrt(3.0f));
            worstAlpha = std::max(worstAlpha, std::fabs(image.at(x, y).w - back.at(x, y).w));
        }
    }
    // Measured: max 0.00196 (half a code is 0.00196); bound at half a code plus float slack.
    EXPECT_LE(worst, 0.5f / 255.0f + 1e-5f);
    EXPECT_LE(worstAlpha, 0.5f / 255.0f + 1e-6f);
}

// The encoder (zlib deflate, "Up" filter: stb_impl.cpp) is lossless: a file decodes to exactly
// the codes it was given. Random codes, flat runs and gradients, an odd width (rows that are not
// a multiple of any block) and 513 x 131 = 0.27 MB of pixels, so that deflate emits several
// blocks.
TEST(Png, SavedFileDecodesToExactlyTheEncodedCodes) {
    TempDir dir;
    const int width = 513, height = 131;
    std::vector<unsigned char> codes(static_cast<size_t>(width) * height * 4);
    std::mt19937 rng(7);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            for (int c = 0; c < 4; ++c) {
                size_t i = (static_cast<size_t>(y) * width + x) * 4 + c;
                if (y < 40)
                    codes[i] = static_cast<unsigned char>(rng() & 255u);  // noise
                else if (y < 80)
                    codes[i] = static_cast<unsigned char>((x + 3 * y + 50 * c) & 255);  // ramps
                else
                    codes[i] = static_cast<unsigned char>(c == 3 ? 255 : 17 * c);  // flat
            }
    // Pixels that the linear tone map and the sRGB encode turn back into those codes.
    Image image(width, height);
    for (size_t k = 0; k < image.pixels.size(); ++k)
        image.pixels[k] =
            glm::vec4(shading::srgbDecode(codes[4 * k] / 255.0f),
                      shading::srgbDecode(codes[4 * k + 1] / 255.0f),
                      shading::srgbDecode(codes[4 * k + 2] / 255.0f), codes[4 * k + 3] / 255.0f);
    auto path = dir / "codes.png";
    savePng(image, path, 0.0f, shading::TONEMAP_LINEAR);
    std::vector<unsigned char> file = test::readBytes(path);
    int w = 0, h = 0, channels = 0;
    std::unique_ptr<unsigned char, void (*)(void*)> decoded(
        stbi_load_from_memory(file.data(), static_cast<int>(file.size()), &w, &h, &channels, 4),
        stbi_image_free);
    ASSERT_TRUE(decoded);
    ASSERT_EQ(w, width);
    ASSERT_EQ(h, height);
    size_t mismatches = 0;
    for (size_t i = 0; i < codes.size(); ++i) mismatches += decoded.get()[i] != codes[i];
    EXPECT_EQ(mismatches, 0u);
    // And through pbrview's own loader: the same linear values it was given.
    Image back = loadImage(path);
    size_t differ = 0;
    for (size_t k = 0; k < image.pixels.size(); ++k) differ += back.pixels[k] != image.pixels[k];
    EXPECT_EQ(differ, 0u);
}

TEST(Png, SaveAppliesExposureAndToneMapFromSharedCode) {
    TempDir dir;
    Image image(1, 1, glm::vec4(0.3f, 2.0f, 0.05f, 1.0f));
    auto path = dir / "aces.png";
    savePng(image, path, 1.0f, shading::TONEMAP_ACES);
    Image back = loadImage(path);
    glm::vec3 want =
        shading::displayEncode(glm::vec3(0.3f, 2.0f, 0.05f), 1.0f, shading::TONEMAP_ACES);
    glm::vec3 got = shading::srgbEncode(glm::vec3(back.at(0, 0)));
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], 0.5f / 255.0f + 1e-5f) << c;
}

TEST(Png, SixteenBitIsDecodedToo) {
    TempDir dir;
    // Smallest valid 16-bit greyscale PNG is awkward to write with stb (8-bit only), so check
    // that a 16-bit file written by hand (1x1, grey 0x8000, no filter, zlib stored block) loads.
    const unsigned char png[] = {
        0x89, 'P', 'N', 'G', 0x0d, 0x0a, 0x1a, 0x0a, 0, 0, 0, 13, 'I', 'H', 'D', 'R', 0, 0, 0, 1, 0,
        0, 0, 1, 16, 0, 0, 0, 0, 0x00, 0x00, 0x00, 0x00,  // CRC (stb does not check
                                                          // chunk CRCs)
        0, 0, 0, 14, 'I', 'D', 'A', 'T', 0x78, 0x01, 0x01, 0x03, 0x00, 0xfc, 0xff, 0x00, 0x80, 0x00,
        0x01, 0x03, 0x00, 0x81,  // stored deflate block, then its Adler-32
        0x00, 0x00, 0x00, 0x00, 0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xae, 0x42, 0x60, 0x82};
    auto path = dir / "grey16.png";
    test::writeBytes(path, std::vector<unsigned char>(std::begin(png), std::end(png)));
    Image image = loadImage(path);
    ASSERT_EQ(image.width, 1);
    EXPECT_FLOAT_EQ(image.at(0, 0).x, shading::srgbDecode(32768.0f / 65535.0f));
    EXPECT_FLOAT_EQ(image.at(0, 0).w, 1.0f);
}

TEST(Png, TruncatedAndCorruptFilesThrowNamingTheFile) {
    TempDir dir;
    auto good = test::readBytes(writeRamp(dir));
    auto truncated = dir / "truncated.png";
    test::writeBytes(truncated, std::vector<unsigned char>(good.begin(), good.begin() + 40));
    test::expectErrorNaming([&] { loadImage(truncated); }, truncated);

    auto corrupt = dir / "corrupt.png";
    auto bytes = good;
    for (size_t i = 33; i < bytes.size(); ++i) bytes[i] = static_cast<unsigned char>(i * 7);
    test::writeBytes(corrupt, bytes);
    test::expectErrorNaming([&] { loadImage(corrupt); }, corrupt);
}

TEST(Png, AbsurdHeaderSizeIsRefusedBeforeDecoding) {
    TempDir dir;
    auto bytes = test::readBytes(writeRamp(dir));
    // IHDR width/height live at bytes 16..23 (big-endian); claim 100000 x 100000.
    const unsigned char huge[4] = {0x00, 0x01, 0x86, 0xa0};
    std::copy(huge, huge + 4, bytes.begin() + 16);
    std::copy(huge, huge + 4, bytes.begin() + 20);
    auto path = dir / "huge.png";
    test::writeBytes(path, bytes);
    std::string message = test::expectErrorNaming([&] { loadImage(path); }, path);
    // Either our size check or stb's (STBI_MAX_DIMENSIONS) refuses; both say so.
    EXPECT_TRUE(message.find("absurd") != std::string::npos ||
                message.find("large") != std::string::npos)
        << message;
}

// A full disk: stbi_write_png never checked fwrite/fclose, so the writer returned success on a
// truncated file and atomicWrite renamed it over the old one. /dev/full fails every write with
// ENOSPC (Linux null(4)), which the writer must report.
TEST(Png, WriteErrorsThrowNamingTheFile) {
    if (!std::filesystem::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
    Image image(64, 64, glm::vec4(0.5f, 0.25f, 0.125f, 1.0f));
    try {
        detail::writePngFile(image, "/dev/full", 0.0f, 0);
        FAIL() << "a write to /dev/full must throw";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("/dev/full"), std::string::npos) << e.what();
    }
}

// stb_image_write's int arithmetic: an image over INT_MAX / 2 bytes of RGBA is refused with a
// message before any pixel is read (the image below has no pixels, so a read would crash).
TEST(Png, ImagesTooLargeForTheEncoderAreRefused) {
    Image image;
    image.width = 20000;
    image.height = 20000;  // 1.6e9 bytes of RGBA > 1073741823
    try {
        detail::writePngFile(image, "too-large.png", 0.0f, 0);
        FAIL() << "must throw";
    } catch (const Error& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("too-large.png"), std::string::npos) << message;
        EXPECT_NE(message.find("too large"), std::string::npos) << message;
    }
    EXPECT_FALSE(std::filesystem::exists("too-large.png"));
}

}  // namespace
}  // namespace pbr
