// Radiance HDR: the furnace is exactly 1, RLE files written by another encoder load, bad files
// fail.
#include <stb_image_write.h>

#include <cmath>

#include <gtest/gtest.h>

#include "core/paths.h"
#include "image/image_io.h"
#include "temp_dir.h"

namespace pbr {
namespace {

using test::TempDir;

TEST(Hdr, FurnaceIsExactlyOneEverywhere) {
    Image image = loadImage(assetsDir() / "env" / "furnace.hdr");
    ASSERT_EQ(image.width, 64);
    ASSERT_EQ(image.height, 32);
    for (const glm::vec4& px : image.pixels) ASSERT_EQ(px, glm::vec4(1.0f));
}

// stb_image_write's encoder uses the new-style per-channel RLE for widths 8..32767.
TEST(Hdr, RunLengthEncodedFileFromStbLoads) {
    TempDir dir;
    const int w = 40, h = 6;
    std::vector<float> rgb(size_t(w) * h * 3);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float* p = &rgb[3 * (size_t(y) * w + x)];
            p[0] = x < 20 ? 1.0f : 3.5f;  // long runs
            p[1] = 0.01f * float(x * y);  // literals
            p[2] = 1000.0f;
        }
    auto path = dir / "rle.hdr";
    ASSERT_TRUE(stbi_write_hdr(path.c_str(), w, h, 3, rgb.data()));
    Image image = loadImage(path);
    ASSERT_EQ(image.width, w);
    ASSERT_EQ(image.height, h);
    float worst = 0.0f;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < 3; ++c) {
                float want = rgb[3 * (size_t(y) * w + x) + size_t(c)];
                float got = image.at(x, y)[c];
                // RGBE keeps 8 mantissa bits relative to the pixel's largest channel.
                float largest =
                    std::max({rgb[3 * (size_t(y) * w + x)], rgb[3 * (size_t(y) * w + x) + 1],
                              rgb[3 * (size_t(y) * w + x) + 2]});
                worst = std::max(worst, std::fabs(got - want) / largest);
            }
    // Measured: 0.0039 (1/256, truncation of the mantissa); bound 1/128.
    EXPECT_LE(worst, 1.0f / 128.0f);
    EXPECT_EQ(image.at(0, 0).w, 1.0f);
}

TEST(Hdr, TruncatedFilesThrowNamingTheFile) {
    TempDir dir;
    auto bytes = test::readBytes(assetsDir() / "env" / "furnace.hdr");
    for (size_t keep : {size_t(5), size_t(40), bytes.size() - 1}) {
        auto path = dir / ("truncated" + std::to_string(keep) + ".hdr");
        test::writeBytes(path,
                         std::vector<unsigned char>(bytes.begin(), bytes.begin() + long(keep)));
        test::expectErrorNaming([&] { loadImage(path); }, path);
    }
    // An RLE file cut in the middle of a scanline.
    std::vector<float> rgb(64 * 4 * 3, 0.5f);
    auto rle = dir / "rle.hdr";
    ASSERT_TRUE(stbi_write_hdr(rle.c_str(), 64, 4, 3, rgb.data()));
    auto rleBytes = test::readBytes(rle);
    auto cut = dir / "rle_cut.hdr";
    test::writeBytes(cut, std::vector<unsigned char>(rleBytes.begin(), rleBytes.end() - 7));
    std::string message = test::expectErrorNaming([&] { loadImage(cut); }, cut);
    EXPECT_NE(message.find("truncated"), std::string::npos) << message;
}

TEST(Hdr, AbsurdSizeAndBadHeadersAreRefused) {
    TempDir dir;
    auto huge = dir / "huge.hdr";
    test::writeText(huge, "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 100000 +X 200000\n");
    std::string message = test::expectErrorNaming([&] { loadImage(huge); }, huge);
    EXPECT_NE(message.find("absurd"), std::string::npos) << message;

    auto xyz = dir / "xyz.hdr";
    test::writeText(xyz, "#?RADIANCE\nFORMAT=32-bit_rle_xyze\n\n-Y 4 +X 8\n");
    test::expectErrorNaming([&] { loadImage(xyz); }, xyz);

    auto flipped = dir / "flipped.hdr";
    test::writeText(flipped, "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n+Y 4 +X 8\n");
    test::expectErrorNaming([&] { loadImage(flipped); }, flipped);
}

TEST(ImageIo, MissingEmptyAndUnknownFilesThrowNamingTheFile) {
    TempDir dir;
    auto missing = dir / "missing.exr";
    std::string message = test::expectErrorNaming([&] { loadImage(missing); }, missing);
    EXPECT_NE(message.find("not found"), std::string::npos) << message;

    auto empty = dir / "empty.png";
    test::writeText(empty, "");
    test::expectErrorNaming([&] { loadImage(empty); }, empty);

    auto text = dir / "notes.png";
    test::writeText(text, "this is not an image at all");
    test::expectErrorNaming([&] { loadImage(text); }, text);

    test::expectErrorNaming([&] { loadImage(dir.path()); }, dir.path());
}

}  // namespace
}  // namespace pbr
