// renderer.h — the forward rasterizer: a pbr::Scene (material, camera, view, background,
// environment rotation) shaded with split-sum IBL into linear radiance + coverage.
//
// Costs are split by how often they change: the constructor compiles the programs and builds
// the environment-independent LUTs; setEnvironment() runs the IBL precompute (once per map);
// setModel() uploads a mesh (setSphere() selects the built-in sphere, which needs no upload: it is
// ray-cast per fragment, the exact sphere the path tracer traces); draw()/render() are per frame
// and recompute nothing (a material or camera slider only changes uniforms, except that a lobe
// weight leaving or reaching 0 selects another specialisation of the shading program, compiled once
// on first use).
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>

#include "core/camera.h"
#include "core/mesh.h"
#include "core/scene.h"
#include "gl/context.h"
#include "gl/gl_objects.h"
#include "gl/program.h"
#include "ibl/environment_maps.h"
#include "ibl/ibl_cache.h"
#include "ibl/luts.h"
#include "image/image.h"

namespace pbr::raster {

struct RenderSettings {
    // Samples per pixel of the multisampled target (clamped to GL_MAX_SAMPLES; llvmpipe has 4).
    int msaaSamples = 4;
    // Renders at supersample x the size and box-filters down, so that edges and coverage get
    // msaaSamples * supersample^2 samples, like the path tracer's box-filtered primary rays.
    int supersample = 1;
    // renderRaster reads and stores the baked environment in the on-disk IBL cache
    // (ibl/ibl_cache.h) unless this is false or $PBRVIEW_NO_CACHE is set.
    bool iblCache = true;
    // 0: the live frame, the split sum. P > 0: the refined frame, the mean of P passes that
    // sample the exact specular and clearcoat lobes, kRefineSamples in all, instead of their
    // split-sum reads (shaders/raster/refined_specular.glsl), as the GUI shows once the view
    // stands still. The image is the same for every P (to float rounding); more passes are
    // smaller draws.
    int refinePasses = 0;
};

// The refinement's samples per pixel and lobe, its passes headless (16 samples each) and in the
// GUI (4 each, one pass a frame: app.cpp).
constexpr int kRefineSamples = 1024;
constexpr int kRefinePasses = 64;
constexpr int kGuiRefinePasses = 256;

// Which pass of a refinement one draw() is (passes 0: the live split-sum frame); each samples
// kRefineSamples / passes directions.
struct RefinePass {
    int pass = 0;
    int passes = 0;
};

// The framebuffers of one draw(). `resolved` (at least width x height) has one sample per pixel
// and a float colour attachment. `multisampled` (any sample count, one included) holds a mesh
// (then at least width x height, with a depth attachment); the sphere impostor only reads its
// sample positions (any size) and writes `resolved`.
struct FrameTargets {
    GLuint multisampled = 0;
    GLuint resolved = 0;
};

// A framebuffer's sample positions in [0, 1)^2 of the pixel (one sample at the centre without
// MSAA): the rays the sphere impostor tests for coverage. At most 32, the length of
// sphere.frag's uSamplePositions.
struct SamplePattern {
    static constexpr int kMaxSamples = 32;
    int count = 1;
    glm::vec2 positions[kMaxSamples] = {glm::vec2(0.5f)};
};
// The bound draw framebuffer's pattern (glGetMultisamplefv).
SamplePattern boundSamplePattern();

class Renderer {
  public:
    // Needs a current OpenGL 4.5 context (gl::Context::makeCurrent) for its whole life.
    explicit Renderer(const ibl::LutSettings& lutSettings = {});
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // The IBL precompute for an equirectangular map (pbr::loadEnvironment).
    // Goes through the IBL cache given by setIblCache (default: ibl::iblCacheFromEnvironment()).
    void setEnvironment(const Image& equirect, const ibl::IblSettings& settings = {});
    void setIblCache(const ibl::IblCacheConfig& cache) { iblCache_ = cache; }
    // What the last setEnvironment did (Hit: no precompute program was built or run).
    ibl::CacheOutcome lastIblCacheOutcome() const { return iblCacheOutcome_; }
    void setModel(const Mesh& mesh);
    // The built-in "sphere" as the exact unit sphere of shaders/shared/sphere.glsl, drawn as a
    // ray-cast impostor: a hull around its silhouette whose fragments intersect each MSAA
    // sample's camera ray with the sphere (coverage and the tracer's shading frame).
    void setSphere();
    // The model a Scene names: setSphere() for the built-in sphere (isAnalyticSphere), else
    // setModel(pbr::loadModel(nameOrPath)). Throws pbr::Error as loadModel does.
    void loadModel(const std::string& nameOrPath);
    bool ready() const { return hasEnvironment_ && (sphere_ || indexCount_ > 0); }

    // One frame over (0, 0, width, height) of the caller's two framebuffers: a mesh into
    // targets.multisampled (cleared to transparent: linear radiance premultiplied by coverage)
    // and its samples averaged into targets.resolved, or the sphere impostor straight into
    // targets.resolved with the coverage of targets.multisampled's sample pattern; there the
    // background composited behind it at one sample per pixel, out = model + (1 - alpha)
    // background, alpha = coverage (nothing for the transparent background). Leaves
    // targets.resolved bound; tone mapping is the caller's.
    // `refine`: a pass of a refinement, whose frames the caller averages.
    void draw(const Scene& scene, const FrameTargets& targets, int width, int height,
              RefinePass refine = {}) const;

    // Renders scene.view.width x height into an internal float target and reads it back: linear
    // Rec.709 radiance, alpha = coverage, row 0 at the top. Throws pbr::Error if not ready().
    Image render(const Scene& scene, const RenderSettings& settings = {});

    const ibl::EnvironmentMaps& environment() const { return environment_; }
    const ibl::GpuLuts& luts() const { return luts_; }
    GLuint msTableTexture() const { return msTable_.id(); }

  private:
    // The shading program specialised for the lobes `p` uses, for meshes or the sphere impostor
    // (compiled on first use, cached); `envRotated`: the scene's environment rotation is not 0.
    // `refine`: the refinement's variant (PBR_REFINE).
    const gl::Program& shadingProgram(const shading::BsdfParams& p, bool sphere, bool envRotated,
                                      bool refine) const;
    // The passes of draw(): the model into the bound framebuffer (a mesh into the multisampled
    // one, the sphere impostor into the single-sample one), then the background behind the
    // resolved model in the single-sample one. `spherePattern`: the samples whose coverage the
    // sphere impostor computes (the sphere only).
    void drawModel(const Scene& scene, const CameraFrame& frame, const glm::mat4& viewProjection,
                   bool cullBackFaces, int width, int height, const SamplePattern* spherePattern,
                   RefinePass refine) const;
    void drawBackground(const Scene& scene, const CameraFrame& frame,
                        const glm::mat4& viewProjection, int width, int height) const;
    void drawMesh(bool cullBackFaces) const;
    void drawSphere(const gl::Program& shading, const SamplePattern& pattern,
                    const CameraFrame& frame, const glm::mat4& viewProjection, int width,
                    int height) const;

    // The background program for one BackgroundKind other than Transparent (likewise cached).
    const gl::Program& backgroundProgram(BackgroundKind kind) const;

    mutable std::map<std::string, gl::Program> shadingVariants_;
    mutable std::map<int, gl::Program> backgroundVariants_;
    gl::Texture msTable_;
    ibl::GpuLuts luts_;
    std::unique_ptr<ibl::IblBaker> baker_;  // built on the first environment the cache misses
    ibl::IblCacheConfig iblCache_ = ibl::iblCacheFromEnvironment();
    ibl::CacheOutcome iblCacheOutcome_ = ibl::CacheOutcome::Off;
    ibl::EnvironmentMaps environment_;
    bool hasEnvironment_ = false;
    gl::VertexArray meshVao_, emptyVao_;
    gl::Buffer positions_, normals_, uvs_, tangents_, indices_;
    GLsizei indexCount_ = 0;
    glm::vec3 boundsCenter_{0.0f};
    float boundsRadius_ = 1.0f;
    bool closed_ = false;  // isClosedOutward: back faces may be culled
    bool sphere_ = false;  // setSphere: the impostor instead of the mesh
    // The offscreen targets of render(), kept while the size stays.
    struct Target;
    std::unique_ptr<Target> target_;
};

// Called by renderRaster after each of its steps ("context", "load", "renderer", "ibl", "frame")
// with the step's name; when one is given, the GL steps are finished (glFinish) before it is
// called, so that a timer sees each step's own work.
using StageHook = std::function<void(const char* stage)>;

// One shot: a headless context of `backend`, the scene's model and environment loaded
// (pbr::loadModel, pbr::loadEnvironment), one render. Throws pbr::Error on bad input.
Image renderRaster(const Scene& scene, gl::Backend backend = gl::Backend::OSMesa,
                   const RenderSettings& settings = {}, const StageHook& onStage = {});

}  // namespace pbr::raster
