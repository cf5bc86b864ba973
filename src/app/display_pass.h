// display_pass.h — the GPU side of the view: the raster targets the Renderer draws into
// (multisampled, and the float texture it resolves and composites into), the textures of the traced
// film and the heat map, and the pass that tone maps them into the window
// (shaders/app/display.frag).
#pragma once

#include <cstdint>

#include "app/app_state.h"
#include "gl/gl_objects.h"
#include "gl/program.h"
#include "image/image.h"
#include "raster/renderer.h"

namespace pbr::app {

struct ViewRect {
    int x = 0, y = 0;  // lower-left corner in framebuffer pixels (GL convention)
    int width = 1, height = 1;
};

class DisplayPass {
  public:
    DisplayPass();  // needs a current context

    // The raster target of `width` x `height` with `samples` MSAA samples (1 = none; clamped to
    // GL_MAX_SAMPLES) and its resolved texture, reallocated when either changes, for the
    // Renderer's draw() (which resolves into the texture display() reads).
    raster::FrameTargets beginRaster(int width, int height, int samples);
    // After the Renderer's draw(): the resolved texture holds a new frame.
    void endRaster();
    // The targets of one refinement pass (raster::RefinePass) over the raster target's size: the
    // same multisampled one, resolved into a texture of its own, so that the live frame stays
    // on show until the refinement is worth showing.
    raster::FrameTargets beginRefinePass();
    // After the Renderer's draw() of pass `pass`: folds it into the running mean of the passes
    // so far; `show`: the view shows that mean from now on. The next endRaster() (a new live
    // frame) shows the live frame again.
    void accumulateRefinePass(int pass, bool show);

    void uploadTraced(const Image& image);
    void uploadHeat(const Image& image);
    bool hasTraced() const { return tracedWidth_ > 0; }
    bool hasHeat() const { return heatWidth_ > 0; }

    // Raster view fast path (llvmpipe): tone map the raster target once, at its own size, into
    // an 8-bit texture (when it or the display settings changed), and blit that to the window
    // every frame. Returns whether it tone mapped.
    bool toneMapRaster(float exposureEv, int tonemap);
    void blitRaster(const ViewRect& rect) const;

    // Draws the view into the window's default framebuffer over `rect`. Without a fresh traced
    // film (or heat map) the raster image stands in for it.
    void display(const ViewRect& rect, ViewMode mode, float splitX, float exposureEv, int tonemap,
                 bool tracedFresh, bool heatFresh) const;

  private:
    // The display program over `rect` of the bound draw framebuffer (display.frag's uMode);
    // blend < 1: blended over the framebuffer's content with that weight.
    // `source`: the texture read as the raster image (0: the live frame or the refined mean).
    void draw(const ViewRect& rect, int shaderMode, float splitX, float exposureEv, int tonemap,
              float blend = 1.0f, GLuint source = 0) const;
    // display.frag's mode that writes the raster target's linear radiance and coverage as they
    // are (the refinement's accumulation).
    static constexpr int kCopyMode = 4;

    gl::Program program_;
    gl::VertexArray emptyVao_;
    gl::Framebuffer msFbo_, resolveFbo_;
    gl::Renderbuffer msColor_, msDepth_;
    gl::Texture resolved_, traced_, heat_, displayed_;
    gl::Framebuffer displayFbo_;
    // A refinement pass's resolved frame and the passes' running mean.
    gl::Texture refinePass_, accumulated_;
    gl::Framebuffer refinePassFbo_, accumulateFbo_;
    bool showAccumulated_ = false;
    // What displayed_ holds: the raster target's generation and the display settings.
    uint64_t rasterGeneration_ = 0, displayedGeneration_ = 0;
    float displayedExposure_ = 0.0f;
    int displayedTonemap_ = -1;
    int rasterWidth_ = 0, rasterHeight_ = 0, samples_ = 0, maxSamples_ = 4;
    int tracedWidth_ = 0, tracedHeight_ = 0, heatWidth_ = 0, heatHeight_ = 0;
};

}  // namespace pbr::app
