// `pbrview render` and `pbrview ibl` from the outside: outputs, flags, and bad input (message,
// exit 2, no file written).
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "image/image_io.h"
#include "raster_test_util.h"

namespace pbr::test {
namespace {

namespace fs = std::filesystem;

class RenderCli : public ::testing::Test {
  protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = fs::temp_directory_path() /
               (std::string("pbrview-raster-cli-") + info->name() + "-" + std::to_string(getpid()));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    // Runs pbrview with `args`; returns its exit status, stderr in lastError_.
    int run(const std::string& args, const std::string& env = "") {
        fs::path err = dir_ / "stderr.txt";
        std::string command = env + " '" + pbrviewExecutable() + "' " + args + " > /dev/null 2> '" +
                              err.string() + "'";
        int status = std::system(command.c_str());
        std::ifstream in(err);
        lastError_.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }

    fs::path dir_;
    std::string lastError_;
};

TEST_F(RenderCli, WritesPngAndExr) {
    ASSERT_EQ(0, run("render --size 48x32 --out " + path("a.png"))) << lastError_;
    Image png = loadImage(path("a.png"));
    EXPECT_EQ(png.width, 48);
    EXPECT_EQ(png.height, 32);
    ASSERT_EQ(0, run("render --size 48x32 --background transparent --out " + path("a.exr")))
        << lastError_;
    Image exr = loadImage(path("a.exr"));
    // Linear radiance with alpha = coverage: 1 at the centre, 0 in the corner, and the corner's
    // radiance 0 with a transparent background.
    EXPECT_FLOAT_EQ(exr.at(24, 16).a, 1.0f);
    EXPECT_FLOAT_EQ(exr.at(0, 0).a, 0.0f);
    EXPECT_EQ(exr.at(0, 0).r, 0.0f);
    EXPECT_GT(exr.at(24, 16).r, exr.at(24, 16).g);  // red plastic
}

TEST_F(RenderCli, EveryFlagIsAccepted) {
    std::ofstream(path("scene.json")) << R"({"model": "shaderball", "size": [40, 30]})";
    ASSERT_EQ(0, run("render --scene " + path("scene.json") +
                     " --model sphere --material chrome --set roughness=0.3 --env outdoor"
                     " --size 32x32 --camera 30,10,5 --fov 40 --exposure 1 --tonemap aces"
                     " --background color:0.1,0.2,0.3 --backend osmesa --out " +
                     path("b.png")))
        << lastError_;
    EXPECT_EQ(loadImage(path("b.png")).width, 32);
    ASSERT_EQ(0, run("render --scene " + path("scene.json") + " --out " + path("c.png")))
        << lastError_;
    EXPECT_EQ(loadImage(path("c.png")).width, 40);
}

TEST_F(RenderCli, EglSurfacelessMatchesOSMesa) {
    ASSERT_EQ(0, run("render --size 32x32 --out " + path("o.exr"))) << lastError_;
    ASSERT_EQ(0, run("render --size 32x32 --backend egl --out " + path("e.exr"),
                     "EGL_PLATFORM=surfaceless"))
        << lastError_;
    // Both reach llvmpipe here; the same driver gives the same image.
    EXPECT_LT(meanAbsDifference(loadImage(path("o.exr")), loadImage(path("e.exr"))), 1e-6);
}

TEST_F(RenderCli, BadInputExitsTwoWithoutOutput) {
    std::ofstream(path("corrupt.hdr")) << "#?RADIANCE\nthis is not an image";
    std::ofstream(path("corrupt.glb")) << "glTF but not really";
    std::ofstream(path("bad.json")) << "{ not json";
    const std::string cases[] = {
        "--env " + path("missing.hdr"),
        "--env " + path("corrupt.hdr"),
        "--env nosuchenv",
        "--model " + path("missing.glb"),
        "--model " + path("corrupt.glb"),
        "--material no_such_preset",
        "--set roughness=7",
        "--set nosuchkey=1",
        "--size 0x10",
        "--size 20000x20",
        "--size abc",
        "--camera 1,2",
        "--camera 0,95,4",
        "--fov 0",
        "--tonemap filmic",
        "--background purple",
        "--backend vulkan",
        "--scene " + path("bad.json"),
        "--scene " + path("missing.json"),
    };
    for (const std::string& flags : cases) {
        std::string size = flags.find("--size") == std::string::npos ? " --size 16x16" : "";
        EXPECT_EQ(2, run("render " + flags + size + " --out " + path("x.png"))) << flags << "\n"
                                                                                << lastError_;
        EXPECT_FALSE(fs::exists(path("x.png"))) << flags;
        EXPECT_NE(lastError_.find("error"), std::string::npos) << flags << ": " << lastError_;
    }
    EXPECT_EQ(2, run("render --out " + path("x.jpg")));
    EXPECT_NE(lastError_.find(".png or .exr"), std::string::npos) << lastError_;
    EXPECT_EQ(2, run("render --out " + path("no/such/dir/x.png")));
    EXPECT_FALSE(fs::exists(dir_ / "no"));
    // Nothing half-written anywhere (atomic writes leave no temporary files behind).
    for (const auto& entry : fs::directory_iterator(dir_))
        EXPECT_EQ(entry.path().extension() != ".png", true) << entry.path();
}

TEST_F(RenderCli, IblExportsTheDocumentedFiles) {
    ASSERT_EQ(0, run("ibl --env furnace --out " + path("ibl"))) << lastError_;
    for (const char* name :
         {"dfg.exr", "diffuse.exr", "clearcoat.exr", "coat_attenuation.exr", "energy.exr",
          "specular_m0_px.exr", "specular_m5_nz.exr", "irradiance_py.exr",
          "irradiance_moment_ny.exr", "horizon_moment_pz.exr", "sh.json"})
        EXPECT_TRUE(fs::exists(dir_ / "ibl" / name)) << name;
    // Orientation: x = NoV, y = roughness from the top. At roughness ~0 (top row) and NoV ~1
    // (right) a mirror reflects F0: scale ~1, bias ~0; at the top-left grazing corner the bias
    // (Schlick's (1 - VoH)^5) dominates.
    Image dfg = loadImage(dir_ / "ibl" / "dfg.exr");
    ASSERT_EQ(dfg.width, 32);
    glm::vec4 topRight = dfg.at(31, 0), topLeft = dfg.at(0, 0), bottomRight = dfg.at(31, 31);
    EXPECT_GT(topRight.r, 0.95f);
    EXPECT_LT(topRight.g, 0.01f);
    EXPECT_GT(topLeft.g, topRight.g);
    EXPECT_LT(bottomRight.r + bottomRight.g, topRight.r + topRight.g);  // rough GGX loses energy
    // The coat's Fw-weighted albedos: Fw(LoH) <= 1, so the Burley part (G) is at most the
    // Burley albedo (diffuse.exr R); Fw vanishes for a sharp lobe seen head-on (top right) and
    // grows toward grazing (top left).
    Image attenuation = loadImage(dir_ / "ibl" / "coat_attenuation.exr");
    Image diffuse = loadImage(dir_ / "ibl" / "diffuse.exr");
    ASSERT_EQ(attenuation.width, 32);
    for (size_t k = 0; k < attenuation.pixels.size(); ++k) {
        EXPECT_GE(attenuation.pixels[k].g, 0.0f) << k;
        EXPECT_LE(attenuation.pixels[k].g, diffuse.pixels[k].r + 1e-6f) << k;
    }
    EXPECT_LT(attenuation.at(31, 0).r, 0.01f);
    EXPECT_GT(attenuation.at(0, 0).r, attenuation.at(31, 0).r);
    EXPECT_EQ(2, run("ibl --env " + path("missing.hdr") + " --out " + path("ibl2")));
}

}  // namespace
}  // namespace pbr::test
