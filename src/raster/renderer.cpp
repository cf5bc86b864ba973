#include "raster/renderer.h"

#include <algorithm>
#include <cmath>
#include <future>
#include <iterator>
#include <string>
#include <utility>

#include "core/camera.h"
#include "core/error.h"
#include "ibl/ms_texture.h"
#include "image/environment.h"
#include "raster/closed_mesh.h"
#include "raster/sphere_impostor.h"

namespace pbr::raster {

namespace fades {
using glm::vec2;
#include "raster/lobe_fades.glsl"
}  // namespace fades

struct Renderer::Target {
    int width = 0, height = 0, samples = 0;
    bool sphere = false;            // the multisampled target is 1x1 and has no depth
    gl::Renderbuffer color, depth;  // multisampled
    gl::Framebuffer msaa;
    gl::Texture resolved;  // RGBA32F
    gl::Framebuffer resolve;
};

namespace {

template <typename T>
gl::Buffer uploadBuffer(const std::vector<T>& data) {
    gl::Buffer buffer = gl::createBuffer();
    glNamedBufferStorage(buffer.id(), static_cast<GLsizeiptr>(data.size() * sizeof(T)),
                         data.empty() ? nullptr : data.data(), 0);
    return buffer;
}

// makeBsdfParams depends on the material alone: it runs here once per draw, from the same shared
// source (src/core/shading.h) the fragment shader used to run per fragment (with its E_avg
// table lookup), and the shader reads the result as a uniform.
const char* const kBsdfParamFields[] = {"model",
                                        "diffuseColor",
                                        "sheenColor",
                                        "perceptualRoughness",
                                        "subsurface",
                                        "specularF0",
                                        "specularWeight",
                                        "alphaX",
                                        "alphaY",
                                        "clearcoat",
                                        "clearcoatAlpha",
                                        "transmissionWeight",
                                        "transmissionColor",
                                        "eta",
                                        "energyCompensation",
                                        "msRoughness",
                                        "msEavgLoss",
                                        "msFresnel",
                                        "msRow.y0",
                                        "msRow.y1",
                                        "msRow.ty",
                                        "diffuseStrategyAlbedo",
                                        "msStrategyAlbedo",
                                        "specularF0Luminance"};

void setBsdfParams(const gl::Program& program, const shading::BsdfParams& p) {
    program.set("uParams.model", p.model);
    program.set("uParams.diffuseColor", p.diffuseColor);
    program.set("uParams.sheenColor", p.sheenColor);
    program.set("uParams.perceptualRoughness", p.perceptualRoughness);
    program.set("uParams.subsurface", p.subsurface);
    program.set("uParams.specularF0", p.specularF0);
    program.set("uParams.specularWeight", p.specularWeight);
    program.set("uParams.alphaX", p.alphaX);
    program.set("uParams.alphaY", p.alphaY);
    program.set("uParams.clearcoat", p.clearcoat);
    program.set("uParams.clearcoatAlpha", p.clearcoatAlpha);
    program.set("uParams.transmissionWeight", p.transmissionWeight);
    program.set("uParams.transmissionColor", p.transmissionColor);
    program.set("uParams.eta", p.eta);
    program.set("uParams.energyCompensation", p.energyCompensation ? 1 : 0);
    program.set("uParams.msRoughness", p.msRoughness);
    program.set("uParams.msEavgLoss", p.msEavgLoss);
    program.set("uParams.msFresnel", p.msFresnel);
    // The path tracer's per-material terms (bsdf.glsl): the shading reads none of them, but the
    // struct it passes whole keeps them active uniforms.
    program.set("uParams.msRow.y0", p.msRow.y0);
    program.set("uParams.msRow.y1", p.msRow.y1);
    program.set("uParams.msRow.ty", p.msRow.ty);
    program.set("uParams.diffuseStrategyAlbedo", p.diffuseStrategyAlbedo);
    program.set("uParams.msStrategyAlbedo", p.msStrategyAlbedo);
    program.set("uParams.specularF0Luminance", p.specularF0Luminance);
}

// A BsdfParams field that the shader reads but setBsdfParams does not upload would read 0: fail
// when the program is built instead (a field added to bsdf.glsl must be added to both lists above).
void checkBsdfParamsUploaded(const gl::Program& program) {
    GLint count = 0;
    glGetProgramiv(program.id(), GL_ACTIVE_UNIFORMS, &count);
    const std::string prefix = "uParams.";
    for (GLint i = 0; i < count; ++i) {
        char name[256];
        GLsizei length = 0;
        GLint size = 0;
        GLenum type = 0;
        glGetActiveUniform(program.id(), static_cast<GLuint>(i), sizeof(name), &length, &size,
                           &type, name);
        std::string uniform(name, static_cast<size_t>(length));
        if (uniform.rfind(prefix, 0) != 0) continue;
        std::string field = uniform.substr(prefix.size());
        if (std::find(std::begin(kBsdfParamFields), std::end(kBsdfParamFields), field) ==
            std::end(kBsdfParamFields))
            throw Error("raster/surface_shading.glsl reads BsdfParams." + field +
                            ", which Renderer does not upload (src/raster/renderer.cpp)",
                        1);
    }
}

// Texture units of the shading pass.
enum Unit : GLuint {
    kMsTable,
    kDfg,
    kCoat,
    kPrefiltered,
    kIrradiance,
    kEquirect,
    kDiffuseMoments  // two units, EnvironmentMaps::diffuseMoments
};
const char* const kDiffuseMomentUniforms[2] = {"uIrradianceMoment", "uHorizonMoment"};

// The roughness level the "blur" background shows.
constexpr float kBlurRoughness = 0.5f;

}  // namespace

Renderer::Renderer(const ibl::LutSettings& lutSettings)
    : msTable_(ibl::uploadMsTable()),
      luts_(ibl::makeLuts(lutSettings, msTable_.id())),
      emptyVao_(gl::createVertexArray()) {}

Renderer::~Renderer() = default;

const gl::Program& Renderer::backgroundProgram(BackgroundKind kind) const {
    const int mode = static_cast<int>(kind);
    auto it = backgroundVariants_.find(mode);
    if (it != backgroundVariants_.end()) return it->second;
    gl::Program program({{GL_VERTEX_SHADER, "raster/background.vert"},
                         {GL_FRAGMENT_SHADER, "raster/background.frag"}},
                        {"BACKGROUND_MODE " + std::to_string(mode)});
    // Texture units are fixed per program: bound once here, not in every draw().
    program.use();
    program.set("uEquirect", static_cast<int>(kEquirect));
    program.set("uPrefiltered", static_cast<int>(kPrefiltered));
    return backgroundVariants_.emplace(mode, std::move(program)).first->second;
}

const gl::Program& Renderer::shadingProgram(const shading::BsdfParams& p, bool sphere,
                                            bool envRotated, bool refine) const {
    // A lobe whose weight is exactly 0 is compiled out (surface_shading.glsl sets it to that
    // same 0, so the image does not change): llvmpipe runs both sides of a branch for a SIMD
    // batch, and the unused transmission, clearcoat, sheen and subsurface code was a third of
    // the shading. A roughness slider crosses a fade's start at most twice (a compile each).
    const bool lambert = p.model == shading::MATERIAL_MODEL_LAMBERT;
    const bool isotropic = p.alphaX == p.alphaY;
    std::vector<std::string> defines;
    if (lambert) defines.push_back("PBR_LAMBERT");
    if (!lambert && p.transmissionWeight == 0.0f) defines.push_back("PBR_NO_TRANSMISSION");
    if (!lambert && p.clearcoat == 0.0f) defines.push_back("PBR_NO_CLEARCOAT");
    if (!lambert && p.diffuseColor == glm::vec3(0.0f)) defines.push_back("PBR_NO_DIFFUSE");
    if (!lambert && p.sheenColor == glm::vec3(0.0f)) defines.push_back("PBR_NO_SHEEN");
    if (!lambert && p.subsurface == 0.0f) defines.push_back("PBR_NO_SUBSURFACE");
    if (!lambert && !p.energyCompensation) defines.push_back("PBR_NO_ENERGY_COMPENSATION");
    // The elliptical GGX lobe's own taps (ibl_shading.glsl): isotropic lobes keep the old read.
    if (!lambert && !isotropic) defines.push_back("PBR_ANISOTROPIC");
    // Rough-lobe reads whose fade (smoothstep) has not started at this roughness.
    if (!lambert && p.perceptualRoughness <= fades::kGrazingFade.x)
        defines.push_back("PBR_NO_GRAZING_LOBE");
    if (!lambert && p.perceptualRoughness <= fades::kRoughLobeFade.x)
        defines.push_back("PBR_NO_ROUGH_LOBE");
    // The sharp lobes' equirect taps (ibl_shading.glsl): the reflected lobe's minor alpha is at
    // least min(alphaX, alphaY) times its narrowing q = mix(NoV, 1, fade) (the pixel's footprint
    // only widens it), a transmitted lobe's at least sqrt(alphaX alphaY); the factor 2 keeps
    // float rounding in the shader's eigenvalues far from the fade's end. q is taken at
    // kSharpGrazingNoV, not 0: red_plastic then loses the taps on its rim (NoV < 0.047), the
    // frame's CPU time -9%; car_paint (bound 0.012, inside the factor 2) loses none. Reference
    // table: only red_plastic furnace 0.0019 -> 0.0020. Taking brushed_steel and copper too
    // (min(alphaX, alphaY) >= 0.06) raised their furnace cells by 0.0014 and 0.0016.
    const float narrowing = glm::smoothstep(fades::kNarrowingFade.x, fades::kNarrowingFade.y,
                                            std::sqrt(std::sqrt(p.alphaX * p.alphaY)));
    const float minorAlphaFloor =
        std::min(p.alphaX, p.alphaY) * glm::mix(fades::kSharpGrazingNoV, 1.0f, narrowing);
    if (!lambert && minorAlphaFloor >= 2.0f * fades::kSharpAlpha.y)
        defines.push_back("PBR_NO_SHARP_LOBE");
    // One DFG read for the specular and diffuse albedos, E = A + B for the multiple-scattering
    // lobe (ibl_shading.glsl): isotropic, and msRoughness (sqrt(sqrt(alphaX alphaY))) the
    // roughness itself up to float rounding (not where GGX_ALPHA_MIN raised the alphas).
    if (!lambert && isotropic && std::abs(p.msRoughness - p.perceptualRoughness) <= 1e-6f)
        defines.push_back("PBR_ISOTROPIC");
    // The default rotation, 0, skips every lookup's rotateY (ibl_shading.glsl's envDirection); a
    // rotation slider crosses 0 rarely (a compile each way, cached).
    if (!envRotated) defines.push_back("PBR_NO_ENV_ROTATION");
    if (!lambert && refine) defines.push_back("PBR_REFINE");
    std::string key = sphere ? "sphere " : "mesh ";
    for (const std::string& define : defines) key += define + " ";
    auto it = shadingVariants_.find(key);
    if (it != shadingVariants_.end()) return it->second;
    // Compiled on first use and kept: llvmpipe takes about a second per program, so a material
    // edit pays it once per combination of used lobes, never per slider step.
    gl::Program program = sphere ? gl::Program({{GL_VERTEX_SHADER, "raster/sphere.vert"},
                                                {GL_FRAGMENT_SHADER, "raster/sphere.frag"}},
                                               defines)
                                 : gl::Program({{GL_VERTEX_SHADER, "raster/mesh.vert"},
                                                {GL_FRAGMENT_SHADER, "raster/pbr.frag"}},
                                               defines);
    program.use();
    program.set("uMsTable", static_cast<int>(kMsTable));
    program.set("uDfgLut", static_cast<int>(kDfg));
    program.set("uCoatLut", static_cast<int>(kCoat));
    program.set("uPrefiltered", static_cast<int>(kPrefiltered));
    program.set("uIrradiance", static_cast<int>(kIrradiance));
    program.set("uEquirect", static_cast<int>(kEquirect));
    for (int i = 0; i < 2; ++i)
        program.set(kDiffuseMomentUniforms[i], static_cast<int>(kDiffuseMoments) + i);
    checkBsdfParamsUploaded(program);
    return shadingVariants_.emplace(key, std::move(program)).first->second;
}

void Renderer::setEnvironment(const Image& equirect, const ibl::IblSettings& settings) {
    auto baker = [this]() -> const ibl::IblBaker& {
        if (!baker_) baker_ = std::make_unique<ibl::IblBaker>();
        return *baker_;
    };
    environment_ = ibl::bakeThroughCache(iblCache_, baker, equirect, settings, &iblCacheOutcome_);
    hasEnvironment_ = true;
}

void Renderer::setSphere() {
    sphere_ = true;
    for (gl::Buffer* buffer : {&positions_, &normals_, &uvs_, &tangents_, &indices_})
        buffer->reset();
    meshVao_.reset();
    indexCount_ = 0;
    boundsCenter_ = glm::vec3(0.0f);
    boundsRadius_ = 1.0f;
    closed_ = true;
}

void Renderer::loadModel(const std::string& nameOrPath) {
    if (isAnalyticSphere(nameOrPath))
        setSphere();
    else
        setModel(pbr::loadModel(nameOrPath));
}

void Renderer::setModel(const Mesh& mesh) {
    if (mesh.indices.empty() || mesh.positions.empty()) throw Error("model has no triangles");
    sphere_ = false;
    positions_ = uploadBuffer(mesh.positions);
    normals_ = uploadBuffer(mesh.normals);
    std::vector<glm::vec2> uvs = mesh.uvs;
    uvs.resize(mesh.positions.size(), glm::vec2(0.0f));
    uvs_ = uploadBuffer(uvs);
    std::vector<glm::vec4> tangents = mesh.tangents;
    tangents.resize(mesh.positions.size(), glm::vec4(1.0f, 0.0f, 0.0f, 1.0f));
    tangents_ = uploadBuffer(tangents);
    indices_ = uploadBuffer(mesh.indices);
    indexCount_ = static_cast<GLsizei>(mesh.indices.size());
    meshVao_ = gl::createVertexArray();
    GLuint vao = meshVao_.id();
    const GLuint buffers[] = {positions_.id(), normals_.id(), uvs_.id(), tangents_.id()};
    const GLint sizes[] = {3, 3, 2, 4};
    for (GLuint i = 0; i < 4; ++i) {
        glVertexArrayVertexBuffer(
            vao, i, buffers[i], 0,
            static_cast<GLsizei>(static_cast<size_t>(sizes[i]) * sizeof(float)));
        glVertexArrayAttribFormat(vao, i, sizes[i], GL_FLOAT, GL_FALSE, 0);
        glVertexArrayAttribBinding(vao, i, i);
        glEnableVertexArrayAttrib(vao, i);
    }
    glVertexArrayElementBuffer(vao, indices_.id());
    glm::vec3 lo, hi;
    meshBounds(mesh, lo, hi);
    boundsCenter_ = 0.5f * (lo + hi);
    boundsRadius_ = std::max(0.5f * glm::length(hi - lo), 1e-6f);
    closed_ = isClosedOutward(mesh);
}

void Renderer::draw(const Scene& scene, const FrameTargets& targets, int width, int height,
                    RefinePass refine) const {
    if (!ready()) throw Error("raster: draw() needs an environment and a model", 1);
    CameraFrame frame = cameraFrame(scene.camera, width, height);
    const DepthRange depth = depthRange(frame, boundsCenter_, boundsRadius_);
    glm::mat4 viewProjection = projectionMatrix(frame, depth.zNear, depth.zFar) * viewMatrix(frame);

    glBindFramebuffer(GL_FRAMEBUFFER, targets.multisampled);
    if (sphere_) {
        // The impostor computes each sample's coverage itself and shades once per pixel, as MSAA
        // does, so it writes the resolved pixel directly: its shading times the covered fraction
        // of the multisampled target's samples. The box resolve of those samples gave the same
        // (measured bit-identical: 16 regression PNGs, the sunset gold scene's EXR), at the cost
        // of per-sample writes, a multisampled clear and a blit (the blit alone was ~18 ms CPU
        // of the 720p frame on llvmpipe).
        const SamplePattern pattern = boundSamplePattern();
        glBindFramebuffer(GL_FRAMEBUFFER, targets.resolved);
        drawModel(scene, frame, viewProjection, false, width, height, &pattern, refine);
    } else {
        // Back faces of a closed mesh are hidden from an eye outside it; with the bounding
        // sphere wholly in front of the near plane (zNear not clamped) no clipping opens the
        // mesh.
        drawModel(scene, frame, viewProjection, closed_ && depth.wholeInFront, width, height,
                  nullptr, refine);
        // The resolve averages the samples: radiance box-filtered, alpha = covered fraction.
        glBlitNamedFramebuffer(targets.multisampled, targets.resolved, 0, 0, width, height, 0, 0,
                               width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
        glBindFramebuffer(GL_FRAMEBUFFER, targets.resolved);
    }
    if (scene.view.background.kind != BackgroundKind::Transparent)
        drawBackground(scene, frame, viewProjection, width, height);
    glBindVertexArray(0);
}

void Renderer::drawModel(const Scene& scene, const CameraFrame& frame,
                         const glm::mat4& viewProjection, bool cullBackFaces, int width, int height,
                         const SamplePattern* spherePattern, RefinePass refine) const {
    glViewport(0, 0, width, height);
    glDisable(GL_BLEND);
    glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    // Uncovered samples (pixels, for the sphere) stay (0, 0, 0, 0): after the resolve (or as
    // the sphere writes them), alpha is the coverage and the radiance is premultiplied by it, as
    // the background's composite needs.
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, width, height);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    GLbitfield clear = GL_COLOR_BUFFER_BIT;
    // The sphere impostor is one convex hull whose fragments write each covered pixel once
    // (sphere.frag discards the uncovered ones): it needs no depth test, so no depth clear or
    // depth writes. A mesh hides its own far side by depth.
    if (!sphere_) {
        glClearDepth(1.0);
        clear |= GL_DEPTH_BUFFER_BIT;
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
        glDepthMask(GL_TRUE);
    } else {
        glDisable(GL_DEPTH_TEST);
    }
    glClear(clear);
    glDisable(GL_SCISSOR_TEST);

    const shading::BsdfParams params =
        shading::makeBsdfParams(scene.material, scene.energyCompensation);
    const gl::Program& shading =
        shadingProgram(params, sphere_, scene.environmentRotationDeg != 0.0f, refine.passes > 0);
    shading.use();
    if (refine.passes > 0) {
        shading.set("uRefinePass", static_cast<unsigned>(refine.pass));
        shading.set("uRefinePasses", static_cast<unsigned>(refine.passes));
        shading.set("uRefineSamples",
                    static_cast<unsigned>(std::max(kRefineSamples / refine.passes, 1)));
    }
    shading.set("uViewProjection", viewProjection);
    shading.set("uEye", frame.eye);
    setBsdfParams(shading, params);
    shading.set("uClearcoatGloss", scene.material.clearcoatGloss);
    shading.set("uEnvRotation", glm::radians(scene.environmentRotationDeg));
    shading.set("uPrefilteredMaxLod", static_cast<float>(environment_.prefilterLevels - 1));
    glBindTextureUnit(kMsTable, msTable_.id());
    glBindTextureUnit(kDfg, luts_.dfg.id());
    glBindTextureUnit(kCoat, luts_.coat.id());
    glBindTextureUnit(kPrefiltered, environment_.prefiltered.id());
    glBindTextureUnit(kIrradiance, environment_.irradiance.id());
    glBindTextureUnit(kEquirect, environment_.equirect.id());
    for (GLuint i = 0; i < 2; ++i)
        glBindTextureUnit(kDiffuseMoments + i, environment_.diffuseMoments[i].id());
    // Culling a closed mesh's back faces (drawMesh) took 57% off the UV sphere's frame.
    if (sphere_)
        drawSphere(shading, *spherePattern, frame, viewProjection, width, height);
    else
        drawMesh(cullBackFaces);
    glDisable(GL_DEPTH_TEST);
}

void Renderer::drawBackground(const Scene& scene, const CameraFrame& frame,
                              const glm::mat4& viewProjection, int width, int height) const {
    // The box-filter resolve is linear, so compositing the background behind the resolved
    // model, model + (1 - alpha) background (premultiplied "over", Porter and Duff 1984), gives
    // the pixel that the background written into each uncovered sample and resolved gave, up
    // to float rounding: its fragment shader ran once per pixel, at the centre, then too. One
    // blended write per pixel instead of a depth test and a write per uncovered sample (when
    // the sphere still went through the resolve, its 720p frame went 113 -> 99 ms CPU on
    // llvmpipe). Alpha stays the coverage.
    glViewport(0, 0, width, height);
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFuncSeparate(GL_ONE_MINUS_DST_ALPHA, GL_ONE, GL_ZERO, GL_ONE);
    const gl::Program& background = backgroundProgram(scene.view.background.kind);
    background.use();
    background.set("uBlurLod", std::sqrt(kBlurRoughness) *
                                   static_cast<float>(environment_.prefilterLevels - 1));
    background.set("uColor", scene.view.background.color);
    // The map is looked up at rotateY(d, -rotation) (equirect.glsl); rotateY is linear, so it
    // turns the affine rays' three vectors once here instead of every fragment's direction.
    const float toMap = -glm::radians(scene.environmentRotationDeg);
    const WindowRays rays = windowRays(frame, width, height);
    background.set("uRayBase", shading::rotateY(rays.base, toMap));
    background.set("uRayDx", shading::rotateY(rays.dx, toMap));
    background.set("uRayDy", shading::rotateY(rays.dy, toMap));
    glBindTextureUnit(kPrefiltered, environment_.prefiltered.id());
    glBindTextureUnit(kEquirect, environment_.equirect.id());
    // Behind the sphere only where its coverage is not whole: the pixels it covers entirely
    // are a third of the 720p view's at the default distance.
    const BackgroundCover cover =
        sphere_ ? backgroundCover(frame, viewProjection, width, height) : wholeViewportCover();
    glUniform2fv(background.location("uCover"), cover.vertexCount, &cover.vertices[0].x);
    glDisable(GL_CULL_FACE);
    glBindVertexArray(emptyVao_.id());
    glDrawArrays(GL_TRIANGLES, 0, cover.vertexCount);
    glDisable(GL_BLEND);
}

void Renderer::drawMesh(bool cullBackFaces) const {
    if (cullBackFaces) {
        glEnable(GL_CULL_FACE);
        glFrontFace(GL_CCW);
        glCullFace(GL_BACK);
    } else {
        glDisable(GL_CULL_FACE);
    }
    glBindVertexArray(meshVao_.id());
    glDrawElements(GL_TRIANGLES, indexCount_, GL_UNSIGNED_INT, nullptr);
    glDisable(GL_CULL_FACE);
}

SamplePattern boundSamplePattern() {
    SamplePattern pattern;
    GLint samples = 0;
    glGetIntegerv(GL_SAMPLES, &samples);
    pattern.count = std::clamp(samples, 1, SamplePattern::kMaxSamples);
    if (pattern.count > 1)
        for (int i = 0; i < pattern.count; ++i)
            glGetMultisamplefv(GL_SAMPLE_POSITION, static_cast<GLuint>(i), &pattern.positions[i].x);
    return pattern;
}

void Renderer::drawSphere(const gl::Program& shading, const SamplePattern& pattern,
                          const CameraFrame& frame, const glm::mat4& viewProjection, int width,
                          int height) const {
    const SphereImpostor impostor = sphereImpostor(frame, viewProjection, width, height);
    glUniform4fv(shading.location("uHullCorners"), impostor.hullCornerCount,
                 &impostor.hullCorners[0].x);
    shading.set("uRayBase", impostor.rayBase);
    shading.set("uRayDx", impostor.rayDx);
    shading.set("uRayDy", impostor.rayDy);
    shading.set("uQuadMissDiscriminant", impostor.quadMissDiscriminant);
    shading.set("uQuadHitDiscriminant", impostor.quadHitDiscriminant);
    shading.set("uSampleCount", pattern.count);
    glUniform2fv(shading.location("uSamplePositions"), pattern.count, &pattern.positions[0].x);
    glDisable(GL_CULL_FACE);
    glBindVertexArray(emptyVao_.id());
    glDrawArrays(GL_TRIANGLE_FAN, 0, impostor.hullCornerCount);
}

Image Renderer::render(const Scene& scene, const RenderSettings& settings) {
    const int outWidth = scene.view.width, outHeight = scene.view.height;
    if (outWidth < 1 || outHeight < 1 || outWidth > kMaxImageSide || outHeight > kMaxImageSide)
        throw Error("raster: image size " + std::to_string(outWidth) + "x" +
                    std::to_string(outHeight) + " is out of range");
    const int ss = std::clamp(settings.supersample, 1, 4);
    const int width = outWidth * ss, height = outHeight * ss;
    GLint maxSamples = 1;
    glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
    const int samples =
        std::clamp(settings.msaaSamples, 1, std::clamp(maxSamples, 1, SamplePattern::kMaxSamples));
    if (!target_ || target_->width != width || target_->height != height ||
        target_->samples != samples || target_->sphere != sphere_) {
        target_ = std::make_unique<Target>();
        target_->width = width;
        target_->height = height;
        target_->samples = samples;
        target_->sphere = sphere_;
        // One sample is storage of 0 samples: Mesa rounds a count of 1 up to the next one it
        // supports (4 on llvmpipe), as the GUI's display pass also avoids.
        const int storageSamples = samples > 1 ? samples : 0;
        // The sphere impostor reads only the multisampled target's sample pattern: one pixel
        // holds it. llvmpipe fills a renderbuffer's storage when it is allocated (the full-size
        // target was 20 MB at 512x512, 295 MB with its depth at 2560x1440, paid in page faults).
        const int msWidth = sphere_ ? 1 : width, msHeight = sphere_ ? 1 : height;
        target_->color = gl::createRenderbuffer();
        glNamedRenderbufferStorageMultisample(target_->color.id(), storageSamples, GL_RGBA32F,
                                              msWidth, msHeight);
        target_->msaa = gl::createFramebuffer();
        glNamedFramebufferRenderbuffer(target_->msaa.id(), GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                       target_->color.id());
        if (!sphere_) {
            target_->depth = gl::createRenderbuffer();
            glNamedRenderbufferStorageMultisample(target_->depth.id(), storageSamples,
                                                  GL_DEPTH_COMPONENT24, width, height);
            glNamedFramebufferRenderbuffer(target_->msaa.id(), GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                                           target_->depth.id());
        }
        target_->resolved = gl::createTexture(GL_TEXTURE_2D);
        glTextureStorage2D(target_->resolved.id(), 1, GL_RGBA32F, width, height);
        target_->resolve = gl::createFramebuffer();
        glNamedFramebufferTexture(target_->resolve.id(), GL_COLOR_ATTACHMENT0,
                                  target_->resolved.id(), 0);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, target_->msaa.id());
    gl::checkFramebuffer("the render target");
    glBindFramebuffer(GL_FRAMEBUFFER, target_->resolve.id());
    gl::checkFramebuffer("the resolve target");
    Scene frameScene = scene;
    frameScene.view.width = width;
    frameScene.view.height = height;
    std::vector<glm::vec4> pixels(static_cast<size_t>(width) * static_cast<size_t>(height));
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    const int passes = std::max(settings.refinePasses, 0);
    if (passes == 0) {
        draw(frameScene, {target_->msaa.id(), target_->resolve.id()}, width, height);
        glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, pixels.data());
    } else {
        // The passes' mean, summed in double: 64 float passes would round each sum's last bits.
        std::vector<glm::dvec4> sum(pixels.size(), glm::dvec4(0.0));
        for (int pass = 0; pass < passes; ++pass) {
            draw(frameScene, {target_->msaa.id(), target_->resolve.id()}, width, height,
                 RefinePass{pass, passes});
            glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, pixels.data());
            for (size_t k = 0; k < pixels.size(); ++k) sum[k] += glm::dvec4(pixels[k]);
        }
        for (size_t k = 0; k < pixels.size(); ++k)
            pixels[k] = glm::vec4(sum[k] / static_cast<double>(passes));
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);

    // GL row 0 is the bottom; pbr::Image row 0 is the top. Box filter ss x ss blocks.
    Image image(outWidth, outHeight);
    const float norm = 1.0f / static_cast<float>(ss * ss);
    for (int y = 0; y < outHeight; ++y)
        for (int x = 0; x < outWidth; ++x) {
            glm::vec4 sum(0.0f);
            for (int j = 0; j < ss; ++j)
                for (int i = 0; i < ss; ++i)
                    sum += pixels[static_cast<size_t>(height - 1 - (y * ss + j)) * width +
                                  static_cast<size_t>(x * ss + i)];
            image.at(x, y) = sum * norm;
        }
    return image;
}

Image renderRaster(const Scene& scene, gl::Backend backend, const RenderSettings& settings,
                   const StageHook& onStage) {
    auto stage = [&onStage](const char* name, bool gl) {
        if (!onStage) return;
        // Finishing each step costs llvmpipe the overlap of consecutive passes: only when timed.
        if (gl) glFinish();
        onStage(name);
    };
    // The inputs load on a second thread while this one creates the context (llvmpipe's
    // libraries take as long to load as the files); a bad file is refused before any GL work
    // is done with it, and before anything is written.
    // The built-in sphere is ray-cast: it loads no mesh.
    std::future<std::pair<Mesh, Image>> inputs = std::async(std::launch::async, [&scene] {
        return std::pair<Mesh, Image>(
            isAnalyticSphere(scene.model) ? Mesh{} : loadModel(scene.model),
            loadEnvironment(scene.environment));
    });
    std::unique_ptr<gl::Context> context = gl::createHeadlessContext(backend);
    stage("context", false);
    auto [mesh, environment] = inputs.get();
    stage("load", false);
    Renderer renderer;
    if (!settings.iblCache) renderer.setIblCache(ibl::iblCacheOff());
    stage("renderer", true);
    renderer.setEnvironment(environment);
    stage("ibl", true);
    if (isAnalyticSphere(scene.model))
        renderer.setSphere();
    else
        renderer.setModel(mesh);
    Image image = renderer.render(scene, settings);
    stage("frame", false);
    return image;
}

}  // namespace pbr::raster
