#include "app/display_pass.h"

#include <algorithm>
#include <tuple>

namespace pbr::app {

namespace {

void uploadImage(gl::Texture& texture, int& width, int& height, const Image& image) {
    if (!texture || width != image.width || height != image.height) {
        texture = gl::createTexture(GL_TEXTURE_2D);
        glTextureStorage2D(texture.id(), 1, GL_RGBA32F, image.width, image.height);
        glTextureParameteri(texture.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTextureParameteri(texture.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTextureParameteri(texture.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTextureParameteri(texture.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        width = image.width;
        height = image.height;
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTextureSubImage2D(texture.id(), 0, 0, 0, image.width, image.height, GL_RGBA, GL_FLOAT,
                        image.pixels.data());
}

}  // namespace

DisplayPass::DisplayPass()
    : program_(
          {{GL_VERTEX_SHADER, "ibl/fullscreen.vert"}, {GL_FRAGMENT_SHADER, "app/display.frag"}}),
      emptyVao_(gl::createVertexArray()) {
    GLint maxSamples = 0;
    glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
    // At most the ray-cast sphere's coverage pattern (raster::SamplePattern).
    maxSamples_ = std::clamp(static_cast<int>(maxSamples), 1, raster::SamplePattern::kMaxSamples);
}

raster::FrameTargets DisplayPass::beginRaster(int width, int height, int samples) {
    samples = std::clamp(samples, 1, maxSamples_);
    if (width != rasterWidth_ || height != rasterHeight_ || samples != samples_ || !msFbo_) {
        samples_ = samples;
        msColor_ = gl::createRenderbuffer();
        glNamedRenderbufferStorageMultisample(msColor_.id(), samples_ > 1 ? samples_ : 0,
                                              GL_RGBA16F, width, height);
        msDepth_ = gl::createRenderbuffer();
        glNamedRenderbufferStorageMultisample(msDepth_.id(), samples_ > 1 ? samples_ : 0,
                                              GL_DEPTH_COMPONENT24, width, height);
        msFbo_ = gl::createFramebuffer();
        glNamedFramebufferRenderbuffer(msFbo_.id(), GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                       msColor_.id());
        glNamedFramebufferRenderbuffer(msFbo_.id(), GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                                       msDepth_.id());
        resolved_ = gl::createTexture(GL_TEXTURE_2D);
        glTextureStorage2D(resolved_.id(), 1, GL_RGBA16F, width, height);
        // Linear: a reduced-resolution raster view is magnified to the window.
        glTextureParameteri(resolved_.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTextureParameteri(resolved_.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTextureParameteri(resolved_.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTextureParameteri(resolved_.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        resolveFbo_ = gl::createFramebuffer();
        glNamedFramebufferTexture(resolveFbo_.id(), GL_COLOR_ATTACHMENT0, resolved_.id(), 0);
        displayed_ = gl::createTexture(GL_TEXTURE_2D);
        glTextureStorage2D(displayed_.id(), 1, GL_RGBA8, width, height);
        displayFbo_ = gl::createFramebuffer();
        glNamedFramebufferTexture(displayFbo_.id(), GL_COLOR_ATTACHMENT0, displayed_.id(), 0);
        // The pass is the multisampled target's resolve, which needs the same format
        // (GL 4.5 sec. 18.3.1); the mean is float: 256 passes into a half-float mean would band.
        for (auto [texture, fbo, format] :
             {std::tuple{&refinePass_, &refinePassFbo_, GLenum(GL_RGBA16F)},
              std::tuple{&accumulated_, &accumulateFbo_, GLenum(GL_RGBA32F)}}) {
            *texture = gl::createTexture(GL_TEXTURE_2D);
            glTextureStorage2D(texture->id(), 1, format, width, height);
            glTextureParameteri(texture->id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
            glTextureParameteri(texture->id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
            glTextureParameteri(texture->id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
            glTextureParameteri(texture->id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
            *fbo = gl::createFramebuffer();
            glNamedFramebufferTexture(fbo->id(), GL_COLOR_ATTACHMENT0, texture->id(), 0);
        }
        rasterWidth_ = width;
        rasterHeight_ = height;
    }
    glBindFramebuffer(GL_FRAMEBUFFER, msFbo_.id());
    gl::checkFramebuffer("gui raster target");
    glBindFramebuffer(GL_FRAMEBUFFER, resolveFbo_.id());
    gl::checkFramebuffer("gui resolved raster target");
    return {msFbo_.id(), resolveFbo_.id()};
}

void DisplayPass::endRaster() {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    ++rasterGeneration_;
    showAccumulated_ = false;
}

raster::FrameTargets DisplayPass::beginRefinePass() {
    glBindFramebuffer(GL_FRAMEBUFFER, refinePassFbo_.id());
    gl::checkFramebuffer("gui refinement pass target");
    return {msFbo_.id(), refinePassFbo_.id()};
}

void DisplayPass::accumulateRefinePass(int pass, bool show) {
    // mean_k = mean_(k-1) + (frame - mean_(k-1)) / (k + 1): blending with the constant alpha
    // 1 / (k + 1) (pass 0 copies).
    glBindFramebuffer(GL_FRAMEBUFFER, accumulateFbo_.id());
    ViewRect target;
    target.width = rasterWidth_;
    target.height = rasterHeight_;
    draw(target, kCopyMode, 0.0f, 0.0f, 0, pass > 0 ? 1.0f / static_cast<float>(pass + 1) : 1.0f,
         refinePass_.id());
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (show) {
        showAccumulated_ = true;
        ++rasterGeneration_;
    }
}

bool DisplayPass::toneMapRaster(float exposureEv, int tonemap) {
    if (displayedGeneration_ == rasterGeneration_ && displayedExposure_ == exposureEv &&
        displayedTonemap_ == tonemap)
        return false;
    glBindFramebuffer(GL_FRAMEBUFFER, displayFbo_.id());
    ViewRect target;
    target.width = rasterWidth_;
    target.height = rasterHeight_;
    draw(target, 0, 0.0f, exposureEv, tonemap);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    displayedGeneration_ = rasterGeneration_;
    displayedExposure_ = exposureEv;
    displayedTonemap_ = tonemap;
    return true;
}

void DisplayPass::blitRaster(const ViewRect& rect) const {
    glBlitNamedFramebuffer(
        displayFbo_.id(), 0, 0, 0, rasterWidth_, rasterHeight_, rect.x, rect.y, rect.x + rect.width,
        rect.y + rect.height, GL_COLOR_BUFFER_BIT,
        rasterWidth_ == rect.width && rasterHeight_ == rect.height ? GL_NEAREST : GL_LINEAR);
}

void DisplayPass::uploadTraced(const Image& image) {
    uploadImage(traced_, tracedWidth_, tracedHeight_, image);
}

void DisplayPass::uploadHeat(const Image& image) {
    uploadImage(heat_, heatWidth_, heatHeight_, image);
}

void DisplayPass::display(const ViewRect& rect, ViewMode mode, float splitX, float exposureEv,
                          int tonemap, bool tracedFresh, bool heatFresh) const {
    int shaderMode = 0;
    bool traced = tracedFresh && hasTraced();
    if (mode == ViewMode::Traced && traced) shaderMode = 1;
    if (mode == ViewMode::Split && traced) shaderMode = 2;
    if (mode == ViewMode::Difference && heatFresh && hasHeat()) shaderMode = 3;
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    draw(rect, shaderMode, splitX, exposureEv, tonemap);
}

void DisplayPass::draw(const ViewRect& rect, int shaderMode, float splitX, float exposureEv,
                       int tonemap, float blend, GLuint source) const {
    glViewport(rect.x, rect.y, rect.width, rect.height);
    glDisable(GL_DEPTH_TEST);
    if (blend < 1.0f) {
        glEnable(GL_BLEND);
        glBlendColor(0.0f, 0.0f, 0.0f, blend);
        glBlendEquation(GL_FUNC_ADD);
        glBlendFunc(GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA);
    } else {
        glDisable(GL_BLEND);
    }
    glDepthMask(GL_FALSE);
    program_.use();
    program_.set("uMode", shaderMode);
    program_.set("uRaster", 0);
    program_.set("uTraced", 1);
    program_.set("uHeat", 2);
    program_.set("uSplitX", splitX);
    program_.set("uOrigin", glm::vec2(static_cast<float>(rect.x), static_cast<float>(rect.y)));
    program_.set("uSize",
                 glm::vec2(static_cast<float>(rect.width), static_cast<float>(rect.height)));
    program_.set("uExposureEv", exposureEv);
    program_.set("uTonemap", tonemap);
    if (source == 0) source = showAccumulated_ ? accumulated_.id() : resolved_.id();
    glBindTextureUnit(0, source);
    glBindTextureUnit(1, traced_.id());
    glBindTextureUnit(2, heat_.id());
    glBindVertexArray(emptyVao_.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
}

}  // namespace pbr::app
