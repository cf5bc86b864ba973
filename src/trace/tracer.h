// tracer.h — the reference path tracer's public API: a progressive film that renders the same
// Scene as the rasterizer, and a one-shot call.
//
// Film: box filter (each sample jitters uniformly over its pixel), camera and pixel centres from
// core/camera.h. rgb = mean radiance of the primary rays (background included where they miss),
// a = coverage = the fraction of primary rays that hit the model. Backgrounds: env and blur both
// show the sharp environment (the tracer has no blurred copy), color:r,g,b a constant,
// transparent rgb 0.
//
// Sampling: sample s of pixel (x, y) takes its numbers from PathSampler(hashSeed(seed, y * W + x),
// s) (path_sampler.h: Owen-scrambled Sobol for the first bounce, PCG32 after), and every pixel
// accumulates its samples in order, so the image is bit-identical for any thread count and any
// split of the samples into passes.
#pragma once

#include <memory>
#include <vector>

#include "core/scene.h"
#include "image/image.h"
#include "trace/environment_map.h"
#include "trace/geometry.h"
#include "trace/trace_options.h"

namespace pbr::trace {

class ProgressiveTracer {
  public:
    explicit ProgressiveTracer(TraceOptions options = {});
    ~ProgressiveTracer();
    ProgressiveTracer(const ProgressiveTracer&) = delete;
    ProgressiveTracer& operator=(const ProgressiveTracer&) = delete;

    // Restarts with `scene`, loading its environment and model by name (cached: a reset that keeps
    // the same environment and model does not reload or rebuild them). "sphere" is traced as the
    // analytic sphere. Throws pbr::Error for bad input.
    void reset(const Scene& scene);
    // Restarts with already-built inputs (the GUI and the tests); `geometry` may be shared.
    void reset(const Scene& scene, std::shared_ptr<const EnvironmentMap> environment,
               std::shared_ptr<const TraceGeometry> geometry);

    void setOptions(const TraceOptions& options) { options_ = options; }
    const TraceOptions& options() const { return options_; }

    // Adds `samplesPerPixel` samples to every pixel (all worker threads; blocks until done).
    void addSamples(int samplesPerPixel);
    int samplesPerPixel() const { return samples_; }

    // The current estimate (rgb = mean radiance, a = coverage).
    Image image() const;
    // Per-pixel sample variance of the luminance of one sample (for error bars); 0 before two
    // samples.
    std::vector<float> luminanceVariance() const;

  private:
    struct Pixel {
        double rgb[3];
        double luminance;  // sum of per-sample luminance, in double for the variance
        double luminanceSquared;
        double coverage;
    };
    void renderRows(int sampleBegin, int sampleEnd);

    TraceOptions options_;
    Scene scene_;
    std::shared_ptr<const EnvironmentMap> environment_;
    std::shared_ptr<const TraceGeometry> geometry_;
    std::string environmentName_, modelName_;  // what the cached inputs were loaded from
    std::vector<Pixel> film_;
    int samples_ = 0;
};

// Renders `scene` at options.spp (or until options.timeLimitSeconds), with the progress bar if
// options.progress. Loads the environment and model by name.
Image renderTrace(const Scene& scene, const TraceOptions& options);

// The number of worker threads `threads` (0 = hardware) resolves to.
int resolveThreadCount(int threads);

// Which build of the tile loop this CPU runs (tracer.cpp, PBR_TRACE_KERNEL): "x86-64-v3" or
// "baseline", for benchmark reports; on an AVX-512 CPU also the QMC points' build
// (SampleBlock::fill): "x86-64-v3 (QMC points: x86-64-v4)".
const char* tracerKernelIsa();

}  // namespace pbr::trace
