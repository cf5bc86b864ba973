#include "raster/renderer.h"

#include <algorithm>
#include <cmath>

#include "core/camera.h"
#include "core/error.h"
#include "ibl/ms_texture.h"
#include "image/environment.h"

namespace pbr::raster {

struct Renderer::Target {
    int width = 0, height = 0, samples = 0;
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

void setMaterial(const gl::Program& program, const Material& m) {
    program.set("uMaterial.baseColor", m.baseColor);
    program.set("uMaterial.metallic", m.metallic);
    program.set("uMaterial.roughness", m.roughness);
    program.set("uMaterial.specular", m.specular);
    program.set("uMaterial.specularTint", m.specularTint);
    program.set("uMaterial.anisotropic", m.anisotropic);
    program.set("uMaterial.sheen", m.sheen);
    program.set("uMaterial.sheenTint", m.sheenTint);
    program.set("uMaterial.clearcoat", m.clearcoat);
    program.set("uMaterial.clearcoatGloss", m.clearcoatGloss);
    program.set("uMaterial.subsurface", m.subsurface);
    program.set("uMaterial.transmission", m.transmission);
    program.set("uMaterial.ior", m.ior);
    program.set("uMaterial.model", m.model);
}

// Texture units of the shading pass.
enum Unit : GLuint { kMsTable, kDfg, kCoat, kPrefiltered, kIrradiance, kEquirect };

// The roughness level the "blur" background shows.
constexpr float kBlurRoughness = 0.5f;

}  // namespace

Renderer::Renderer(const ibl::LutSettings& lutSettings)
    : background_({{GL_VERTEX_SHADER, "ibl/fullscreen.vert"},
                   {GL_FRAGMENT_SHADER, "raster/background.frag"}}),
      msTable_(ibl::uploadMsTable()),
      luts_(ibl::computeLutsGpu(lutSettings, msTable_.id())),
      baker_(std::make_unique<ibl::IblBaker>()),
      emptyVao_(gl::createVertexArray()) {
    // Texture units are fixed per program: bound once here, not in every draw().
    background_.use();
    background_.set("uEquirect", static_cast<int>(kEquirect));
    background_.set("uPrefiltered", static_cast<int>(kPrefiltered));
    glUseProgram(0);
}

const gl::Program& Renderer::shadingProgram(const Material& material) const {
    // Conservative flags: the shader still tests the BsdfParams weights, so a variant with a
    // feature compiled in gives the same image when its weight is 0.
    const bool coat = material.clearcoat > 0.0f;
    const bool transmission = material.transmission > 0.0f && material.metallic < 1.0f;
    const size_t index = (coat ? 1u : 0u) | (transmission ? 2u : 0u);
    std::unique_ptr<gl::Program>& program = shading_[index];
    if (!program) {
        std::vector<std::string> defines;
        if (!coat) defines.push_back("PBR_IBL_NO_CLEARCOAT");
        if (!transmission) defines.push_back("PBR_IBL_NO_TRANSMISSION");
        program = std::make_unique<gl::Program>(
            std::vector<gl::ShaderStage>{{GL_VERTEX_SHADER, "raster/mesh.vert"},
                                         {GL_FRAGMENT_SHADER, "raster/pbr.frag"}},
            defines);
        program->use();
        program->set("uMsTable", static_cast<int>(kMsTable));
        program->set("uDfgLut", static_cast<int>(kDfg));
        program->set("uCoatLut", static_cast<int>(kCoat));
        program->set("uPrefiltered", static_cast<int>(kPrefiltered));
        program->set("uIrradiance", static_cast<int>(kIrradiance));
        program->set("uEquirect", static_cast<int>(kEquirect));
    }
    return *program;
}

Renderer::~Renderer() = default;

void Renderer::setEnvironment(const Image& equirect, const ibl::IblSettings& settings) {
    environment_ = baker_->bake(equirect, settings);
    hasEnvironment_ = true;
}

void Renderer::setModel(const Mesh& mesh) {
    if (mesh.indices.empty() || mesh.positions.empty()) throw Error("model has no triangles");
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
}

void Renderer::draw(const Scene& scene, int width, int height) const {
    if (!ready()) throw Error("raster: draw() needs an environment and a model", 1);
    CameraFrame frame = cameraFrame(scene.camera, width, height);
    // Depth range from the model's bounding sphere: tight planes keep 24-bit depth precise.
    float centerDistance = glm::length(boundsCenter_ - frame.eye);
    float zFar = centerDistance + 1.01f * boundsRadius_;
    float zNear = std::max(centerDistance - 1.01f * boundsRadius_, 1e-4f * zFar);
    glm::mat4 viewProjection = projectionMatrix(frame, zNear, zFar) * viewMatrix(frame);
    float rotation = glm::radians(scene.environmentRotationDeg);

    glViewport(0, 0, width, height);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT);

    // Background: covers every pixel, alpha 0.
    glDisable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);
    background_.use();
    background_.set("uBlurLod", std::sqrt(kBlurRoughness) *
                                    static_cast<float>(environment_.prefilterLevels - 1));
    background_.set("uEnvRotation", rotation);
    background_.set("uMode", static_cast<int>(scene.view.background.kind));
    background_.set("uColor", scene.view.background.color);
    background_.set("uInverseViewProjection", glm::inverse(viewProjection));
    background_.set("uViewport", glm::vec2(static_cast<float>(width), static_cast<float>(height)));
    background_.set("uEye", frame.eye);
    glBindTextureUnit(kEquirect, environment_.equirect.id());
    glBindTextureUnit(kPrefiltered, environment_.prefiltered.id());
    glBindVertexArray(emptyVao_.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);

    // Model.
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    const gl::Program& shading = shadingProgram(scene.material);
    shading.use();
    shading.set("uViewProjection", viewProjection);
    shading.set("uEye", frame.eye);
    shading.set("uEnergyCompensation", scene.energyCompensation ? 1 : 0);
    setMaterial(shading, scene.material);
    shading.set("uEnvRotation", rotation);
    shading.set("uPrefilteredMaxLod", static_cast<float>(environment_.prefilterLevels - 1));
    glBindTextureUnit(kMsTable, msTable_.id());
    glBindTextureUnit(kDfg, luts_.dfg.id());
    glBindTextureUnit(kCoat, luts_.coat.id());
    glBindTextureUnit(kIrradiance, environment_.irradiance.id());
    glBindTextureUnit(kEquirect, environment_.equirect.id());
    glBindVertexArray(meshVao_.id());
    glDrawElements(GL_TRIANGLES, indexCount_, GL_UNSIGNED_INT, nullptr);
    glBindVertexArray(0);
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
    const int samples = std::clamp(settings.msaaSamples, 1, std::max(1, maxSamples));
    if (!target_ || target_->width != width || target_->height != height ||
        target_->samples != samples) {
        target_ = std::make_unique<Target>();
        target_->width = width;
        target_->height = height;
        target_->samples = samples;
        target_->color = gl::createRenderbuffer();
        glNamedRenderbufferStorageMultisample(target_->color.id(), samples, GL_RGBA32F, width,
                                              height);
        target_->depth = gl::createRenderbuffer();
        glNamedRenderbufferStorageMultisample(target_->depth.id(), samples, GL_DEPTH_COMPONENT24,
                                              width, height);
        target_->msaa = gl::createFramebuffer();
        glNamedFramebufferRenderbuffer(target_->msaa.id(), GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                       target_->color.id());
        glNamedFramebufferRenderbuffer(target_->msaa.id(), GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                                       target_->depth.id());
        target_->resolved = gl::createTexture(GL_TEXTURE_2D);
        glTextureStorage2D(target_->resolved.id(), 1, GL_RGBA32F, width, height);
        target_->resolve = gl::createFramebuffer();
        glNamedFramebufferTexture(target_->resolve.id(), GL_COLOR_ATTACHMENT0,
                                  target_->resolved.id(), 0);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, target_->msaa.id());
    gl::checkFramebuffer("the render target");
    Scene frameScene = scene;
    frameScene.view.width = width;
    frameScene.view.height = height;
    draw(frameScene, width, height);
    // The resolve averages the samples: radiance box-filtered, alpha = covered fraction.
    glBlitNamedFramebuffer(target_->msaa.id(), target_->resolve.id(), 0, 0, width, height, 0, 0,
                           width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, target_->resolve.id());
    std::vector<glm::vec4> pixels(static_cast<size_t>(width) * static_cast<size_t>(height));
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, pixels.data());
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

Image renderRaster(const Scene& scene, gl::Backend backend, const RenderSettings& settings) {
    // Load the inputs first: a bad file fails before any GL work.
    Mesh mesh = loadModel(scene.model);
    Image environment = loadEnvironment(scene.environment);
    std::unique_ptr<gl::Context> context = gl::createHeadlessContext(backend);
    Renderer renderer;
    renderer.setEnvironment(environment);
    renderer.setModel(mesh);
    return renderer.render(scene, settings);
}

}  // namespace pbr::raster
