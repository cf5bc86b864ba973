// diffFiles(): the exit statuses 0-4 on small files written here, the JSON object, and the heat
// map (written atomically: a failed write leaves no file behind).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "core/shading.h"
#include "diff/diff_files.h"
#include "diff/heatmap.h"
#include "image/image_io.h"

namespace pbr::diff {
namespace {

namespace fs = std::filesystem;

class DiffFiles : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("pbr_diff_test_" +
                std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
        Image grey(16, 16, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
        Image brighter = grey;
        for (glm::vec4& p : brighter.pixels) p.x = 0.55f;
        saveExr(grey, path("ref.exr"));
        saveExr(brighter, path("test.exr"));
        saveExr(Image(8, 16, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f)), path("small.exr"));
        savePng(grey, path("ref.png"), 0.0f, shading::TONEMAP_LINEAR);
        std::ofstream(path("corrupt.png")) << "not a png";
    }
    void TearDown() override { fs::remove_all(dir_); }

    std::string path(const char* name) const { return (dir_ / name).string(); }

    // Runs diffFiles with stdout captured.
    int run(DiffFilesOptions options, std::string* out = nullptr) {
        std::FILE* capture = std::tmpfile();
        std::FILE* sink = std::tmpfile();
        int code = diffFiles(options, capture, sink);
        if (out) {
            std::rewind(capture);
            char buffer[4096];
            size_t n;
            while ((n = std::fread(buffer, 1, sizeof buffer, capture)) > 0) out->append(buffer, n);
        }
        std::fclose(capture);
        std::fclose(sink);
        return code;
    }

    DiffFilesOptions options(const char* test, const char* ref) const {
        DiffFilesOptions o;
        o.testPath = path(test);
        o.referencePath = path(ref);
        return o;
    }

    fs::path dir_;
};

TEST_F(DiffFiles, ExitStatuses) {
    EXPECT_EQ(run(options("ref.exr", "ref.exr")), kExitPass);
    EXPECT_EQ(run(options("test.exr", "ref.exr")), kExitFail);  // differs, no --fail given
    DiffFilesOptions o = options("test.exr", "ref.exr");
    o.settings.metric = Metric::RelMae;
    o.settings.fail = 0.05;  // relMAE = 0.05 / 1.5 = 0.0333
    EXPECT_EQ(run(o), kExitPass);
    o.settings.warn = 0.01;
    EXPECT_EQ(run(o), kExitWarn);
    EXPECT_EQ(run(options("small.exr", "ref.exr")), kExitSizeMismatch);
    EXPECT_EQ(run(options("missing.exr", "ref.exr")), kExitUnreadable);
    EXPECT_EQ(run(options("ref.png", "corrupt.png")), kExitUnreadable);
    // PNG and EXR of the same grey agree to 8-bit sRGB quantisation; LDR vs HDR choice by suffix.
    DiffFilesOptions mixed = options("ref.png", "ref.exr");
    mixed.settings.metric = Metric::RelMae;
    mixed.settings.fail = 0.01;  // 0.5 -> byte 188 -> 0.50289: relMAE 0.0058 (measured)
    EXPECT_EQ(run(mixed), kExitPass);
}

TEST_F(DiffFiles, JsonHasEveryMetric) {
    DiffFilesOptions o = options("test.exr", "ref.exr");
    o.json = true;
    std::string out;
    EXPECT_EQ(run(o, &out), kExitFail);
    nlohmann::json j = nlohmann::json::parse(out);
    EXPECT_EQ(j["status"], "fail");
    EXPECT_EQ(j["exit_code"], 2);
    EXPECT_EQ(j["flip"]["mode"], "hdr");  // EXR input
    EXPECT_TRUE(j["flip"].contains("exposures"));
    EXPECT_NEAR(j["relmae"].get<double>(), 0.05 / 1.5, 1e-6);
    EXPECT_NEAR(j["rmse"].get<double>(), 0.05 / std::sqrt(3.0), 1e-6);
    EXPECT_NEAR(j["max_error"]["value"].get<double>(), 0.05, 1e-6);
    for (const char* key : {"psnr_db", "covered_pixels", "percent_over_fail", "thresholds"})
        EXPECT_TRUE(j.contains(key)) << key;

    DiffFilesOptions same = options("ref.exr", "ref.exr");
    same.json = true;
    std::string sameOut;
    EXPECT_EQ(run(same, &sameOut), kExitPass);
    EXPECT_TRUE(nlohmann::json::parse(sameOut)["psnr_db"].is_null());  // +inf

    DiffFilesOptions missing = options("missing.exr", "ref.exr");
    missing.json = true;
    std::string missingOut;
    EXPECT_EQ(run(missing, &missingOut), kExitUnreadable);
    nlohmann::json m = nlohmann::json::parse(missingOut);
    EXPECT_EQ(m["status"], "unreadable");
    EXPECT_NE(m["error"].get<std::string>().find("missing.exr"), std::string::npos);
}

TEST_F(DiffFiles, HeatmapIsMagmaAndAtomic) {
    DiffFilesOptions o = options("test.exr", "ref.exr");
    o.heatmapPath = path("heat.png");
    EXPECT_EQ(run(o), kExitFail);
    Image heat = loadImage(o.heatmapPath);
    ASSERT_EQ(heat.width, 16);
    ASSERT_EQ(heat.height, 16);
    // The bytes written are a magma entry: decode back to sRGB and find it in the table.
    glm::vec3 srgb = shading::srgbEncode(glm::vec3(heat.at(8, 8)));
    float best = 1.0f;
    for (int i = 0; i < 256; ++i) best = std::min(best, glm::length(srgb - magmaSrgb(i)));
    EXPECT_LT(best, 2.0f / 255.0f);  // 8-bit rounding of each channel: < 0.5/255 each
    // Only the inputs and the heat map are in the folder: no temporary left over.
    int files = 0;
    for (const auto& entry : fs::directory_iterator(dir_)) files += entry.is_regular_file();
    EXPECT_EQ(files, 6);

    // An impossible destination fails the run and leaves nothing.
    o.heatmapPath = (dir_ / "no_such_folder" / "heat.png").string();
    EXPECT_EQ(run(o), kExitFail);
    EXPECT_FALSE(fs::exists(o.heatmapPath));
}

TEST(Heatmap, EndsOfTheScale) {
    Image h = flipHeatmap({0.0f, 1.0f}, 2, 1);
    glm::vec3 low = shading::srgbEncode(glm::vec3(h.at(0, 0)));
    glm::vec3 high = shading::srgbEncode(glm::vec3(h.at(1, 0)));
    // magma[0] = (0.001462, 0.000466, 0.013866), magma[255] = (0.987053, 0.991438, 0.749504)
    EXPECT_NEAR(low.z, 0.013866f, 1e-4f);
    EXPECT_NEAR(high.x, 0.987053f, 1e-4f);
    EXPECT_NEAR(high.z, 0.749504f, 1e-4f);
    EXPECT_EQ(h.at(0, 0).w, 1.0f);
}

TEST(Heatmap, MagmaGetsMonotonicallyBrighter) {
    // Magma is designed perceptually monotonic; a typo in the table would break this.
    float previous = -1.0f;
    for (int i = 0; i < 256; ++i) {
        float y = shading::luminance(shading::srgbDecode(magmaSrgb(i)));
        EXPECT_GT(y, previous) << "entry " << i;
        previous = y;
    }
}

}  // namespace
}  // namespace pbr::diff
