// OpenEXR: float round trip with alpha, the shipped DWAB files decode, bad files fail.
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "core/paths.h"
#include "image/image_io.h"
#include "temp_dir.h"

namespace pbr {
namespace {

using test::TempDir;

Image testPattern(int w, int h) {
    Image image(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            image.at(x, y) = glm::vec4(0.001f * float(x * x), 1234.5f / float(1 + y),
                                       -0.0f + float(x) * 1e-7f, (x + y) % 3 == 0 ? 0.0f : 0.75f);
    return image;
}

TEST(Exr, SaveThenLoadIsBitExactFloatWithAlpha) {
    TempDir dir;
    Image image = testPattern(33, 7);
    auto path = dir / "round.exr";
    saveExr(image, path);
    Image back = loadImage(path);
    ASSERT_EQ(back.width, image.width);
    ASSERT_EQ(back.height, image.height);
    // FLOAT channels and lossless ZIP: exactly the same numbers.
    for (size_t i = 0; i < image.pixels.size(); ++i)
        ASSERT_EQ(back.pixels[i], image.pixels[i]) << i;
}

TEST(Exr, HalfPrecisionRoundsEachValueToElevenBits) {
    TempDir dir;
    Image image(64, 4);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 64; ++x)
            image.at(x, y) = glm::vec4(0.01f + 0.37f * float(x), 1.0f / float(1 + x + y),
                                       3e-3f * float(y + 1), 0.5f);
    auto path = dir / "half.exr";
    saveExr(image, path, ExrPrecision::Half);
    {
        Imf::InputFile file(path.c_str());
        EXPECT_EQ(file.header().channels().findChannel("R")->type, Imf::HALF);
    }
    Image back = loadImage(path);
    ASSERT_EQ(back.width, 64);
    float worst = 0.0f;
    for (size_t i = 0; i < image.pixels.size(); ++i)
        for (int c = 0; c < 4; ++c)
            worst = std::max(
                worst, std::fabs(back.pixels[i][c] - image.pixels[i][c]) / image.pixels[i][c]);
    // Round to nearest of a 10-bit mantissa: relative error <= 2^-11 (all values are normal halfs).
    EXPECT_LE(worst, std::ldexp(1.0f, -11));
    EXPECT_GT(worst, 0.0f);  // it really is half, not float
}

TEST(Exr, ShippedEnvironmentsAreRealDwabFilesThatDecode) {
    for (const char* name : {"studio.exr", "outdoor.exr", "sunset.exr"}) {
        auto path = assetsDir() / "env" / name;
        {
            Imf::InputFile file(path.c_str());
            EXPECT_EQ(file.header().compression(), Imf::DWAB_COMPRESSION) << name;
        }
        Image image = loadImage(path);
        EXPECT_EQ(image.width, 512) << name;
        EXPECT_EQ(image.height, 256) << name;
        double sum = 0.0;
        float peak = 0.0f;
        for (const glm::vec4& px : image.pixels) {
            for (int c = 0; c < 3; ++c) {
                ASSERT_TRUE(std::isfinite(px[c])) << name;
                peak = std::max(peak, px[c]);
                sum += double(px[c]);
            }
            ASSERT_EQ(px.w, 1.0f) << "no alpha channel in the file, so alpha defaults to 1";
        }
        double mean = sum / double(3 * image.pixels.size());
        // Measured means 0.39 (sunset) .. 1.89 (studio), peaks 64 .. 3730: a real HDR capture
        // has a mean of order 1 and a peak far above it.
        EXPECT_GT(mean, 0.05) << name;
        EXPECT_LT(mean, 20.0) << name;
        EXPECT_GT(peak, 20.0f) << name;
    }
}

TEST(Exr, TruncatedAndCorruptFilesThrowNamingTheFile) {
    TempDir dir;
    auto bytes = test::readBytes(assetsDir() / "env" / "studio.exr");
    for (size_t keep : {size_t(8), size_t(300), bytes.size() / 2, bytes.size() - 10}) {
        auto path = dir / ("cut" + std::to_string(keep) + ".exr");
        test::writeBytes(path,
                         std::vector<unsigned char>(bytes.begin(), bytes.begin() + long(keep)));
        test::expectErrorNaming([&] { loadImage(path); }, path);
    }
    auto garbled = dir / "garbled.exr";
    auto bad = bytes;
    for (size_t i = 400; i < bad.size(); i += 3) bad[i] = static_cast<unsigned char>(i * 13);
    test::writeBytes(garbled, bad);
    // Lossy DWAB data may decode garbage without noticing; what it must not do is crash or
    // throw anything but pbr::Error.
    try {
        loadImage(garbled);
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("garbled.exr"), std::string::npos) << e.what();
    }
}

TEST(Exr, AbsurdDataWindowIsRefused) {
    TempDir dir;
    auto path = dir / "small.exr";
    saveExr(Image(4, 2, glm::vec4(1.0f)), path);
    auto bytes = test::readBytes(path);
    // The dataWindow attribute: name, type "box2i", size 16, then xMin yMin xMax yMax.
    const std::string key("dataWindow\0box2i\0", 17);
    auto at = std::search(bytes.begin(), bytes.end(), key.begin(), key.end());
    ASSERT_NE(at, bytes.end());
    auto box = at + long(key.size()) + 4;
    const int32_t maxXY[2] = {199999, 99999};
    std::memcpy(&*(box + 8), maxXY, sizeof(maxXY));
    auto huge = dir / "huge.exr";
    test::writeBytes(huge, bytes);
    test::expectErrorNaming([&] { loadImage(huge); }, huge);
}

}  // namespace
}  // namespace pbr
