// program.h — a linked GLSL program built from files under shaders/ (shader_source.h).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <glad/gl.h>
#include <glm/glm.hpp>

namespace pbr::gl {

struct ShaderStage {
    GLenum type;                 // GL_VERTEX_SHADER, GL_FRAGMENT_SHADER, ...
    std::filesystem::path path;  // relative to shaders/ or absolute
};

class Program {
  public:
    Program() = default;
    // Compiles and links; throws pbr::Error (exit 1: a broken shader is a bug, not bad input)
    // whose message holds the driver log with original file names and lines.
    Program(const std::vector<ShaderStage>& stages, const std::vector<std::string>& defines = {});
    ~Program();
    Program(Program&& other) noexcept : id_(other.id_) { other.id_ = 0; }
    Program& operator=(Program&& other) noexcept;
    Program(const Program&) = delete;
    Program& operator=(const Program&) = delete;

    GLuint id() const { return id_; }
    void use() const { glUseProgram(id_); }
    GLint location(const char* name) const { return glGetUniformLocation(id_, name); }
    // Setters for the program in use (silently ignore uniforms the compiler removed).
    void set(const char* name, int value) const { glUniform1i(location(name), value); }
    void set(const char* name, unsigned value) const { glUniform1ui(location(name), value); }
    void set(const char* name, float value) const { glUniform1f(location(name), value); }
    void set(const char* name, glm::vec2 v) const { glUniform2f(location(name), v.x, v.y); }
    void set(const char* name, glm::vec3 v) const { glUniform3f(location(name), v.x, v.y, v.z); }
    void set(const char* name, const glm::mat4& m) const;
    void set(const char* name, const glm::mat3& m) const;

  private:
    GLuint id_ = 0;
};

// Compiles one stage (exposed for the tests that check every file under shaders/ compiles).
// Returns the shader object; throws pbr::Error with the rewritten log on failure.
GLuint compileShader(GLenum type, const std::filesystem::path& path,
                     const std::vector<std::string>& defines = {});

}  // namespace pbr::gl
