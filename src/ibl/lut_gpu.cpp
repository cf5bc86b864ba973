#include "gl/program.h"
#include "ibl/luts.h"

namespace pbr::ibl {

gl::Texture createLutTexture(int size) {
    gl::Texture texture = gl::createTexture(GL_TEXTURE_2D);
    glTextureStorage2D(texture.id(), 1, GL_RGBA32F, size, size);
    glTextureParameteri(texture.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(texture.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(texture.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(texture.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    return texture;
}

GpuLuts computeLutsGpu(const LutSettings& settings, GLuint msTable) {
    GpuLuts luts;
    luts.size = settings.size;
    luts.dfg = createLutTexture(settings.size);
    luts.coat = createLutTexture(settings.size);
    gl::Program program(
        {{GL_VERTEX_SHADER, "ibl/fullscreen.vert"}, {GL_FRAGMENT_SHADER, "ibl/lut.frag"}});
    gl::Framebuffer fbo = gl::createFramebuffer();
    glNamedFramebufferTexture(fbo.id(), GL_COLOR_ATTACHMENT0, luts.dfg.id(), 0);
    glNamedFramebufferTexture(fbo.id(), GL_COLOR_ATTACHMENT1, luts.coat.id(), 0);
    const GLenum buffers[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
    glNamedFramebufferDrawBuffers(fbo.id(), 2, buffers);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo.id());
    gl::checkFramebuffer("the lookup tables");
    gl::VertexArray vao = gl::createVertexArray();
    glBindVertexArray(vao.id());
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glViewport(0, 0, settings.size, settings.size);
    program.use();
    program.set("uSize", settings.size);
    program.set("uSampleCount", settings.samples);
    program.set("uMsTable", 0);
    glBindTextureUnit(0, msTable);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glBindVertexArray(0);
    return luts;
}

}  // namespace pbr::ibl
