// `pbrview render`: one headless rasterizer frame (split-sum IBL) to PNG or EXR, through OSMesa
// or EGL. The scene comes from the defaults (sphere, red_plastic, studio), then --scene FILE.json,
// then the individual flags, so a flag always wins over the file.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "cli/command.h"
#include "cli/material_options.h"
#include "core/error.h"
#include "core/scene.h"
#include "image/image_io.h"
#include "raster/renderer.h"

namespace pbr::cli {

namespace {

struct RenderOptions {
    std::string scene, model, env, size, camera, tonemap, background, out;
    std::string backend = "osmesa";
    MaterialOptions material;
    float fov = 0.0f, exposure = 0.0f;
    bool fovSet = false, exposureSet = false, noEnergyCompensation = false;
    int supersample = 1;
};

float parseNumber(const std::string& text, const std::string& what) {
    float v = 0.0f;
    auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (text.empty() || ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(v))
        throw Error(what + ": '" + text + "' is not a number");
    return v;
}

// "AZ,EL,DIST" in degrees, degrees, scene units.
void parseCamera(const std::string& text, OrbitCamera& camera) {
    std::stringstream parts(text);
    std::string part;
    float v[3] = {0.0f, 0.0f, 0.0f};
    int n = 0;
    while (std::getline(parts, part, ',')) {
        if (n >= 3) throw Error("--camera '" + text + "': expected AZ,EL,DIST");
        v[n++] = parseNumber(part, "--camera");
    }
    if (n != 3) throw Error("--camera '" + text + "': expected AZ,EL,DIST");
    if (!(v[1] >= -90.0f && v[1] <= 90.0f))
        throw Error("--camera '" + text + "': elevation must be in [-90, 90] degrees");
    if (!(v[2] > 0.0f)) throw Error("--camera '" + text + "': distance must be > 0");
    camera.azimuthDeg = v[0];
    camera.elevationDeg = v[1];
    camera.distance = v[2];
}

Scene buildScene(const RenderOptions& o) {
    Scene scene = o.scene.empty() ? defaultScene() : loadSceneFile(o.scene);
    if (!o.model.empty()) scene.model = o.model;
    if (!o.material.material.empty()) scene.material = loadMaterial(o.material.material);
    for (const std::string& assignment : o.material.overrides)
        applyMaterialOverride(scene.material, assignment);
    validateMaterial(scene.material, "--set");
    if (!o.env.empty()) scene.environment = o.env;
    if (!o.size.empty()) parseSize(o.size, scene.view.width, scene.view.height);
    if (!o.camera.empty()) parseCamera(o.camera, scene.camera);
    if (o.fovSet) {
        if (!(o.fov > 0.0f && o.fov < 180.0f)) throw Error("--fov must be in (0, 180) degrees");
        scene.camera.fovYDeg = o.fov;
    }
    if (o.exposureSet) {
        if (!std::isfinite(o.exposure)) throw Error("--exposure must be a finite number of EV");
        scene.view.exposureEv = o.exposure;
    }
    if (!o.tonemap.empty()) scene.view.tonemap = parseTonemap(o.tonemap);
    if (!o.background.empty()) scene.view.background = parseBackground(o.background);
    if (o.noEnergyCompensation) scene.energyCompensation = false;
    return scene;
}

void run(const RenderOptions& o) {
    // Everything that can be refused is checked before any GL work or file write.
    std::filesystem::path out(o.out);
    std::string ext = out.extension().string();
    if (ext != ".png" && ext != ".exr")
        throw Error("--out '" + o.out + "': the file name must end in .png or .exr");
    gl::Backend backend = gl::parseBackend(o.backend);
    Scene scene = buildScene(o);
    raster::RenderSettings settings;
    settings.supersample = o.supersample;
    Image image = raster::renderRaster(scene, backend, settings);
    saveRender(image, out, scene.view);
}

void setup(CLI::App& app) {
    auto options = std::make_shared<RenderOptions>();
    CLI::App* cmd = app.add_subcommand(
        "render",
        "Render one frame with the rasterizer (split-sum IBL) headless, to PNG or EXR.\n"
        "Default scene: sphere, red_plastic, the studio environment, camera 0,0,4.2, fov 30,\n"
        "512x512, neutral tone mapping. Flags override --scene. EXR: linear Rec.709 radiance,\n"
        "alpha = coverage. PNG: exposure, tone map and sRGB encode (shaders/shared/tonemap.glsl),\n"
        "opaque unless --background transparent (then alpha = coverage).");
    cmd->add_option("--scene", options->scene,
                    "scene JSON file (the renderer-neutral form of src/core/scene.h)");
    cmd->add_option("--model", options->model,
                    "sphere | shaderball | FILE.gltf|.glb (its materials are replaced)");
    options->material.add(*cmd, "red_plastic");
    cmd->add_option("--env", options->env,
                    "environment name in assets/env/ (studio, outdoor, sunset, furnace) or a "
                    ".hdr/.exr equirectangular file");
    cmd->add_option("--size", options->size, "image size WxH (default 512x512)");
    cmd->add_option("--camera", options->camera,
                    "orbit camera AZ,EL,DIST: azimuth and elevation in degrees, distance");
    cmd->add_option("--fov", options->fov, "vertical field of view in degrees (default 30)")
        ->each([options](const std::string&) { options->fovSet = true; });
    cmd->add_option("--exposure", options->exposure, "exposure in EV (default 0)")
        ->each([options](const std::string&) { options->exposureSet = true; });
    cmd->add_option("--tonemap", options->tonemap, "linear | aces | neutral (PNG only)");
    cmd->add_option("--background", options->background,
                    "env | blur | color:r,g,b (linear) | transparent");
    cmd->add_option("--backend", options->backend,
                    "osmesa (default; llvmpipe) | egl (set EGL_PLATFORM=surfaceless for "
                    "llvmpipe without a GPU)");
    cmd->add_flag("--no-energy-compensation", options->noEnergyCompensation,
                  "turn off the Kulla-Conty multiple-scattering term (on by default)");
    cmd->add_option("--supersample", options->supersample,
                    "render at N x the size and box-filter down (1..4, default 1; 4x MSAA always)")
        ->check(CLI::Range(1, 4));
    cmd->add_option("--out", options->out, "output FILE.png or FILE.exr (written atomically)")
        ->required();
    cmd->callback([options] { run(*options); });
}

}  // namespace

PBR_REGISTER_COMMAND(render, 10, setup);

}  // namespace pbr::cli
