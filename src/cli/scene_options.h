// scene_options.h — the scene flags every subcommand that renders a pbr::Scene shares (`pbrview
// render`, `trace`, `compare`): defaults (sphere, red_plastic, studio), then --scene FILE.json,
// then the individual flags, so that a flag always wins over the file.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "cli/material_options.h"
#include "core/scene.h"

namespace pbr::cli {

struct SceneOptions {
    std::string scene, model, env, size, camera, tonemap, background;
    MaterialOptions material;
    float fov = 0.0f, exposure = 0.0f;
    bool fovSet = false, exposureSet = false, noEnergyCompensation = false;

    // Adds --scene, --model, --material, --set, --env, --size, --camera, --fov, --exposure,
    // --tonemap, --background and --no-energy-compensation to `command`. The options object must
    // outlive the parse (keep it in a shared_ptr captured by the callback).
    void add(CLI::App& command);

    // The scene the flags describe; throws pbr::Error naming the flag or file that is wrong.
    Scene build() const;
};

// "AZ,EL,DIST": azimuth and elevation in degrees, distance in scene units.
void parseCameraFlag(const std::string& text, OrbitCamera& camera);

}  // namespace pbr::cli
