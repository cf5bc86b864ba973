// The screenshots of the scripted `pbrview gui` runs (tests/gui/CMakeLists.txt): 1000x600
// window, panel over the left 380 pixels, the view over the rest, black solid background.
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "core/shading.h"
#include "image/image_io.h"

namespace {

constexpr int kWidth = 1000, kHeight = 600;
constexpr int kPanelWidth = 380;  // app.cpp's kPanelWidth at content scale 1 (Xvfb)

struct Bytes {
    int width = 0, height = 0;
    std::vector<glm::ivec3> rgb;
    glm::ivec3 at(int x, int y) const { return rgb[static_cast<size_t>(y) * width + x]; }
};

// The PNG's 8-bit codes (loadImage decodes sRGB to linear; encode back and round).
Bytes loadShot(const std::string& name) {
    pbr::Image image = pbr::loadImage(std::string(PBR_GUI_SHOT_DIR) + "/" + name + ".png");
    Bytes bytes;
    bytes.width = image.width;
    bytes.height = image.height;
    for (const glm::vec4& p : image.pixels) {
        glm::vec3 encoded = pbr::shading::srgbEncode(glm::vec3(p)) * 255.0f;
        bytes.rgb.emplace_back(std::lround(encoded.x), std::lround(encoded.y),
                               std::lround(encoded.z));
    }
    return bytes;
}

// Pixels of the view that are not the black background: the sphere.
struct Coverage {
    double count = 0.0;
    double centerX = 0.0, centerY = 0.0;
};

Coverage sphereCoverage(const Bytes& shot) {
    Coverage c;
    for (int y = 0; y < shot.height; ++y)
        for (int x = kPanelWidth; x < shot.width; ++x) {
            glm::ivec3 p = shot.at(x, y);
            // > 2 codes: the black background is written as exactly 0 (no noise, no dither).
            if (std::max(p.x, std::max(p.y, p.z)) > 2) {
                c.count += 1.0;
                c.centerX += x + 0.5;
                c.centerY += y + 0.5;
            }
        }
    if (c.count > 0.0) {
        c.centerX /= c.count;
        c.centerY /= c.count;
    }
    return c;
}

// The unit sphere at distance 4.2, vertical fov 30, centred in a view of height H: its outline
// is a circle of radius (H / 2) tan(asin(1 / 4.2)) / tan(15 deg) pixels.
double expectedSphereArea() {
    double radius = 0.5 * kHeight * std::tan(std::asin(1.0 / 4.2)) / std::tan(15.0 * M_PI / 180.0);
    return M_PI * radius * radius;
}

TEST(GuiScreenshot, HasTheWindowSize) {
    Bytes shot = loadShot("default");
    EXPECT_EQ(shot.width, kWidth);
    EXPECT_EQ(shot.height, kHeight);
}

TEST(GuiScreenshot, PanelIsPresent) {
    Bytes shot = loadShot("default");
    ASSERT_EQ(shot.width, kWidth);
    int text = 0, header = 0, total = 0;
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kPanelWidth; ++x) {
            glm::ivec3 p = shot.at(x, y);
            ++total;
            if (p.x > 200 && p.y > 200 && p.z > 200) ++text;  // ImGui's white text
            if (p.z > p.x + 40) ++header;  // the dark style's blue headers, sliders, frames
        }
    std::printf("panel: %.2f%% text pixels, %.2f%% blue pixels\n", 100.0 * text / total,
                100.0 * header / total);
    // Measured: 2.6% text and 42.5% blue pixels in the panel; without a panel both are 0 (the
    // background is black and the sphere red).
    EXPECT_GT(text, total / 100);
    EXPECT_GT(header, total / 20);
}

TEST(GuiScreenshot, SphereIsPresentWhereTheCameraPutsIt) {
    Coverage c = sphereCoverage(loadShot("default"));
    double expected = expectedSphereArea();
    std::printf("raster sphere: area / disc %.4f, centre (%.2f, %.2f)\n", c.count / expected,
                c.centerX, c.centerY);
    // Measured: area / disc = 1.0033 (the antialiased edge pixels count whole), centre within
    // 0.35 px; 2% rejects a sphere whose radius is off by more than 1%.
    EXPECT_NEAR(c.count / expected, 1.0, 0.02);
    EXPECT_NEAR(c.centerX, kPanelWidth + 0.5 * (kWidth - kPanelWidth), 1.0);
    EXPECT_NEAR(c.centerY, 0.5 * kHeight, 1.0);
}

// How two shots of one scene differ over the sphere's pixels (those not background in `a`):
// the mean |difference| in 8-bit codes over r, g, b, and how many pixels differ by more than 8
// codes in some channel.
struct SphereDifference {
    double meanCodes = 0.0;
    int changed = 0, pixels = 0;
};

SphereDifference sphereDifference(const Bytes& a, const Bytes& b) {
    SphereDifference r;
    double sum = 0.0;
    for (int y = 0; y < kHeight; ++y)
        for (int x = kPanelWidth; x < kWidth; ++x) {
            if (std::max(a.at(x, y).x, a.at(x, y).y) <= 2) continue;  // background
            glm::ivec3 d = glm::abs(a.at(x, y) - b.at(x, y));
            sum += d.x + d.y + d.z;
            ++r.pixels;
            if (std::max(d.x, std::max(d.y, d.z)) > 8) ++r.changed;
        }
    if (r.pixels > 0) r.meanCodes = sum / (3.0 * r.pixels);
    return r;
}

TEST(GuiScreenshot, RoughnessChangesTheSpherePixels) {
    Bytes a = loadShot("default"), b = loadShot("glossy");
    ASSERT_EQ(a.rgb.size(), b.rgb.size());
    SphereDifference d = sphereDifference(a, b);
    ASSERT_GT(d.pixels, 0);
    std::printf("roughness change: mean %.2f codes, %.1f%% of the pixels by > 8\n", d.meanCodes,
                100.0 * d.changed / d.pixels);
    // Measured: roughness 0.35 -> 0.05 changes the sphere by 9.6-14 codes on average and 37-70%
    // of its pixels by more than 8 codes (over the raster's revisions); a frame
    // that ignored the setting would give 0.
    EXPECT_GT(d.meanCodes, 4.0);
    EXPECT_GT(d.changed, static_cast<int>(0.15 * d.pixels));
}

// Once the view stood still long enough, the GUI shows the refined frame (the sampled specular
// lobe): the same sphere, its highlights reshaped. Measured against the live frame: mean 2.31
// codes, 8.5% of the sphere's pixels by more than 8 (roughness 0.35 -> 0.05 is 10-14 codes and
// 37-70%), the covered pixels within one of 237571 (a silhouette pixel's shading crossing the
// background threshold). Bounds: a quarter and twice the mean, the coverage to 0.1%.
TEST(GuiScreenshot, StillViewIsRefined) {
    Bytes live = loadShot("default"), refined = loadShot("refined");
    ASSERT_EQ(live.rgb.size(), refined.rgb.size());
    EXPECT_NEAR(sphereCoverage(refined).count / sphereCoverage(live).count, 1.0, 1e-3);
    SphereDifference d = sphereDifference(live, refined);
    ASSERT_GT(d.pixels, 0);
    std::printf("refinement: mean %.2f codes, %.1f%% of the pixels by > 8\n", d.meanCodes,
                100.0 * d.changed / d.pixels);
    EXPECT_GT(d.meanCodes, 0.58);
    EXPECT_LT(d.meanCodes, 4.6);
}

TEST(GuiScreenshot, TracedViewShowsTheSphere) {
    Coverage c = sphereCoverage(loadShot("traced"));
    std::printf("traced sphere: area / disc %.4f, centre (%.2f, %.2f)\n",
                c.count / expectedSphereArea(), c.centerX, c.centerY);
    // Half-resolution film, bilinearly magnified: the outline is ~2 pixels soft. Measured:
    // area / disc = 1.009-1.017, centre within 0.5 px.
    EXPECT_NEAR(c.count / expectedSphereArea(), 1.0, 0.03);
    EXPECT_NEAR(c.centerX, kPanelWidth + 0.5 * (kWidth - kPanelWidth), 2.0);
    EXPECT_NEAR(c.centerY, 0.5 * kHeight, 2.0);
}

// The traced view must show the tracer's film, not the raster image standing in for it: at a
// few samples per pixel its pixels differ from the raster's by Monte Carlo noise.
TEST(GuiScreenshot, TracedViewIsNotTheRasterImage) {
    Bytes raster = loadShot("default"), traced = loadShot("traced");
    ASSERT_EQ(raster.rgb.size(), traced.rgb.size());
    double sum = 0.0, n = 0.0;
    for (int y = 0; y < kHeight; ++y)
        for (int x = kPanelWidth; x < kWidth; ++x) {
            glm::ivec3 r = raster.at(x, y);
            if (std::max(r.x, std::max(r.y, r.z)) <= 2) continue;
            glm::ivec3 d = glm::abs(r - traced.at(x, y));
            sum += d.x + d.y + d.z;
            n += 3.0;
        }
    ASSERT_GT(n, 0.0);
    std::printf("traced vs raster: mean %.2f codes\n", sum / n);
    // Measured: 17-26 codes over the raster's revisions (noise at ~10 spp plus the split-sum
    // error); the raster image itself would give 0.
    EXPECT_GT(sum / n, 4.0);
}

}  // namespace
