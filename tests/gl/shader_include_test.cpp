// The shader loader: #include resolution, compile errors reported at the original file and line
// through the includes, every stage under shaders/ compiles, and both headless backends start.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/error.h"
#include "gl/context.h"
#include "gl/program.h"
#include "gl/shader_source.h"

namespace pbr::test {
namespace {

namespace fs = std::filesystem;

class ShaderFiles : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("pbrview-shader-include-" + std::to_string(getpid()));
        fs::create_directories(dir_ / "lib");
        context_ = gl::createHeadlessContext(gl::Backend::OSMesa);
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path write(const std::string& name, const std::string& text) {
        std::ofstream(dir_ / name) << text;
        return dir_ / name;
    }
    // The pbr::Error message of compiling `path` as a fragment shader ("" if it compiles).
    std::string compileError(const fs::path& path) {
        try {
            GLuint shader = gl::compileShader(GL_FRAGMENT_SHADER, path);
            glDeleteShader(shader);
        } catch (const Error& e) {
            return e.what();
        }
        return "";
    }
    fs::path dir_;
    std::unique_ptr<gl::Context> context_;
};

const char* const kMain =
    "#include \"lib/inc.glsl\"\n"   // line 1
    "out vec4 fragColor;\n"         // line 2
    "void main() {\n"               // line 3
    "    fragColor = vec4(f());\n"  // line 4
    "}\n";

TEST_F(ShaderFiles, ErrorInIncludedFileNamesThatFileAndLine) {
    write("lib/inc.glsl", "// a helper\nfloat f() {\n    return undefinedName;\n}\n");
    std::string error = compileError(write("main.frag", kMain));
    EXPECT_NE(error.find("lib/inc.glsl:3"), std::string::npos) << error;
}

TEST_F(ShaderFiles, ErrorAfterAnIncludeNamesTheIncludingFileAndLine) {
    write("lib/inc.glsl", "float f() { return 1.0; }\n");
    std::string error = compileError(write("main.frag",
                                           "#include \"lib/inc.glsl\"\n"
                                           "out vec4 fragColor;\n"
                                           "void main() {\n"
                                           "    fragColor = vec4(f()) + notDeclared;\n"
                                           "}\n"));
    EXPECT_NE(error.find("main.frag:4"), std::string::npos) << error;
    EXPECT_EQ(error.find("inc.glsl:4"), std::string::npos) << error;
}

TEST_F(ShaderFiles, MissingIncludeAndCycleAreReported) {
    std::string missing = compileError(write("main.frag", kMain));
    EXPECT_NE(missing.find("main.frag:1: cannot open shader file"), std::string::npos) << missing;
    write("lib/inc.glsl", "#include \"../main.frag\"\n");
    std::string cycle = compileError(dir_ / "main.frag");
    EXPECT_NE(cycle.find("include cycle"), std::string::npos) << cycle;
}

TEST_F(ShaderFiles, EveryRasterAndIblStageCompiles) {
    int count = 0;
    for (const char* folder : {"raster", "ibl"})
        for (const auto& entry : fs::directory_iterator(fs::path(PBR_SHADERS_DIR) / folder)) {
            std::string ext = entry.path().extension().string();
            if (ext != ".frag" && ext != ".vert") continue;
            GLenum type = ext == ".frag" ? GL_FRAGMENT_SHADER : GL_VERTEX_SHADER;
            EXPECT_NO_THROW(glDeleteShader(gl::compileShader(type, entry.path()))) << entry.path();
            ++count;
        }
    EXPECT_GE(count, 8);
}

TEST(Backends, EglSurfacelessGivesACoreContext) {
    setenv("EGL_PLATFORM", "surfaceless", 1);
    auto context = gl::createHeadlessContext(gl::Backend::Egl);
    EXPECT_NE(context->description().find("4.5"), std::string::npos) << context->description();
}

TEST(Backends, UnknownBackendIsBadInput) {
    try {
        gl::parseBackend("vulkan");
        FAIL();
    } catch (const Error& e) {
        EXPECT_EQ(e.exitCode(), kExitBadInput);
        EXPECT_NE(std::string(e.what()).find("osmesa or egl"), std::string::npos);
    }
}

}  // namespace
}  // namespace pbr::test
