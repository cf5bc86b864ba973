// scene_options.cpp — see scene_options.h.
#include "cli/scene_options.h"

#include <charconv>
#include <cmath>
#include <sstream>

#include "core/error.h"

namespace pbr::cli {

namespace {

float parseNumber(const std::string& text, const std::string& what) {
    float v = 0.0f;
    auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (text.empty() || ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(v))
        throw Error(what + ": '" + text + "' is not a number");
    return v;
}

}  // namespace

void parseCameraFlag(const std::string& text, OrbitCamera& camera) {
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

void SceneOptions::add(CLI::App& cmd) {
    cmd.add_option("--scene", scene,
                   "scene JSON file (the renderer-neutral form of src/core/scene.h)");
    cmd.add_option("--model", model,
                   "sphere | sphere-mesh (the same sphere as triangles) | shaderball | "
                   "FILE.gltf|.glb (its materials are replaced)");
    material.add(cmd, "red_plastic");
    cmd.add_option("--env", env,
                   "environment name in assets/env/ (studio, outdoor, sunset, furnace) or a "
                   ".hdr/.exr equirectangular file");
    cmd.add_option("--size", size, "image size WxH (default 512x512)");
    cmd.add_option("--camera", camera,
                   "orbit camera AZ,EL,DIST: azimuth and elevation in degrees, distance");
    cmd.add_option("--fov", fov, "vertical field of view in degrees (default 30)")
        ->each([this](const std::string&) { fovSet = true; });
    cmd.add_option("--exposure", exposure, "exposure in EV (default 0)")
        ->each([this](const std::string&) { exposureSet = true; });
    cmd.add_option("--tonemap", tonemap, "linear | aces | neutral (PNG only)");
    cmd.add_option("--background", background, "env | blur | color:r,g,b (linear) | transparent");
    cmd.add_flag("--no-energy-compensation", noEnergyCompensation,
                 "turn off the Kulla-Conty multiple-scattering term (on by default)");
}

Scene SceneOptions::build() const {
    Scene s = scene.empty() ? defaultScene() : loadSceneFile(scene);
    if (!model.empty()) s.model = model;
    if (!material.material.empty()) s.material = loadMaterial(material.material);
    for (const std::string& assignment : material.overrides)
        applyMaterialOverride(s.material, assignment);
    validateMaterial(s.material, "--set");
    if (!env.empty()) s.environment = env;
    if (!size.empty()) parseSize(size, s.view.width, s.view.height);
    if (!camera.empty()) parseCameraFlag(camera, s.camera);
    if (fovSet) {
        if (!(fov > 0.0f && fov < 180.0f)) throw Error("--fov must be in (0, 180) degrees");
        s.camera.fovYDeg = fov;
    }
    if (exposureSet) {
        if (!std::isfinite(exposure)) throw Error("--exposure must be a finite number of EV");
        s.view.exposureEv = exposure;
    }
    if (!tonemap.empty()) s.view.tonemap = parseTonemap(tonemap);
    if (!background.empty()) s.view.background = parseBackground(background);
    if (noEnergyCompensation) s.energyCompensation = false;
    return s;
}

}  // namespace pbr::cli
