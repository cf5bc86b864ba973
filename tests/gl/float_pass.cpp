#include "float_pass.h"

#include <cstddef>

namespace pbr::test {

gl::Texture uploadFloatTexture(const std::vector<glm::vec4>& texels, int size) {
    gl::Texture texture = gl::createTexture(GL_TEXTURE_2D);
    glTextureStorage2D(texture.id(), 1, GL_RGBA32F, size, size);
    glTextureSubImage2D(texture.id(), 0, 0, 0, size, size, GL_RGBA, GL_FLOAT, texels.data());
    return texture;
}

std::vector<std::vector<glm::vec4>> drawToFloatTargets(int size, int targets, const char* what) {
    std::vector<gl::Texture> textures;
    std::vector<GLenum> buffers;
    gl::Framebuffer fbo = gl::createFramebuffer();
    for (int i = 0; i < targets; ++i) {
        textures.push_back(gl::createTexture(GL_TEXTURE_2D));
        glTextureStorage2D(textures.back().id(), 1, GL_RGBA32F, size, size);
        buffers.push_back(GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i));
        glNamedFramebufferTexture(fbo.id(), buffers.back(), textures.back().id(), 0);
    }
    glNamedFramebufferDrawBuffers(fbo.id(), targets, buffers.data());
    glBindFramebuffer(GL_FRAMEBUFFER, fbo.id());
    gl::checkFramebuffer(what);
    gl::VertexArray vao = gl::createVertexArray();
    glBindVertexArray(vao.id());
    glViewport(0, 0, size, size);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    std::vector<std::vector<glm::vec4>> out(static_cast<size_t>(targets));
    for (size_t i = 0; i < out.size(); ++i) {
        out[i].resize(static_cast<size_t>(size) * static_cast<size_t>(size));
        glGetTextureImage(textures[i].id(), 0, GL_RGBA, GL_FLOAT,
                          static_cast<GLsizei>(out[i].size() * sizeof(glm::vec4)), out[i].data());
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glBindVertexArray(0);
    return out;
}

}  // namespace pbr::test
