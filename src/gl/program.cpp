#include "gl/program.h"

#include <glm/gtc/type_ptr.hpp>

#include "core/error.h"
#include "gl/shader_source.h"

namespace pbr::gl {

namespace {

std::string infoLog(GLuint object, bool isProgram) {
    GLint length = 0;
    if (isProgram)
        glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length);
    else
        glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<size_t>(length > 0 ? length : 1), '\0');
    if (isProgram)
        glGetProgramInfoLog(object, length, nullptr, log.data());
    else
        glGetShaderInfoLog(object, length, nullptr, log.data());
    log.resize(log.find('\0') == std::string::npos ? log.size() : log.find('\0'));
    return log;
}

}  // namespace

GLuint compileShader(GLenum type, const std::filesystem::path& path,
                     const std::vector<std::string>& defines) {
    ShaderSource source = loadShaderSource(path, defines);
    GLuint shader = glCreateShader(type);
    const char* text = source.text.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        std::string log = rewriteShaderLog(infoLog(shader, false), source.files);
        glDeleteShader(shader);
        throw Error("shader " + source.files.front() + " does not compile:\n" + log, 1);
    }
    return shader;
}

Program::Program(const std::vector<ShaderStage>& stages, const std::vector<std::string>& defines) {
    std::vector<GLuint> shaders;
    try {
        for (const ShaderStage& stage : stages)
            shaders.push_back(compileShader(stage.type, stage.path, defines));
    } catch (...) {
        for (GLuint s : shaders) glDeleteShader(s);
        throw;
    }
    id_ = glCreateProgram();
    for (GLuint s : shaders) glAttachShader(id_, s);
    glLinkProgram(id_);
    for (GLuint s : shaders) glDeleteShader(s);
    GLint ok = 0;
    glGetProgramiv(id_, GL_LINK_STATUS, &ok);
    if (!ok) {
        std::string names;
        for (const ShaderStage& stage : stages) {
            if (!names.empty()) names += ' ';
            names += stage.path.string();
        }
        std::string log = infoLog(id_, true);
        glDeleteProgram(id_);
        id_ = 0;
        std::string message = "program (";
        message += names;
        message += ") does not link:\n";
        message += log;
        throw Error(message, 1);
    }
}

Program::~Program() {
    if (id_) glDeleteProgram(id_);
}

Program& Program::operator=(Program&& other) noexcept {
    if (this != &other) {
        if (id_) glDeleteProgram(id_);
        id_ = other.id_;
        other.id_ = 0;
    }
    return *this;
}

void Program::set(const char* name, const glm::mat4& m) const {
    glUniformMatrix4fv(location(name), 1, GL_FALSE, glm::value_ptr(m));
}

void Program::set(const char* name, const glm::mat3& m) const {
    glUniformMatrix3fv(location(name), 1, GL_FALSE, glm::value_ptr(m));
}

}  // namespace pbr::gl
