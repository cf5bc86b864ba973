// scene.h — the renderer-neutral scene description: what `pbrview render`, `pbrview trace`,
// `pbrview compare` and the GUI all take, from flags or from one JSON file (--scene).
//
// JSON form (every key optional):
//   { "model": "sphere" | "sphere-mesh" | "shaderball" | "path/to/file.glb",
//     "material": "red_plastic" | { ...material JSON... },
//     "set": ["roughness=0.3", ...],
//     "environment": "studio" | "path/to/file.hdr|.exr", "environmentRotation": degrees,
//     "camera": { "azimuth": 0, "elevation": 0, "distance": 4.2, "fov": 30, "target": [0,0,0] },
//     "size": [512, 512], "exposure": 0, "tonemap": "linear" | "aces" | "neutral",
//     "background": "env" | "blur" | "transparent" | [r, g, b],
//     "energyCompensation": true }
#pragma once

#include <string>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "core/camera.h"
#include "core/material_io.h"

namespace pbr {

enum class BackgroundKind { Environment, Blurred, Color, Transparent };

struct Background {
    BackgroundKind kind = BackgroundKind::Environment;
    glm::vec3 color{0.0f};  // linear, for BackgroundKind::Color
};

struct View {
    int width = 512;
    int height = 512;
    float exposureEv = 0.0f;
    int tonemap = shading::TONEMAP_NEUTRAL;
    Background background;
};

struct Scene {
    std::string model = "sphere";
    Material material;  // red_plastic by default (defaultScene())
    std::string environment = "studio";
    float environmentRotationDeg = 0.0f;
    OrbitCamera camera;
    View view;
    bool energyCompensation = true;
};

// Sphere, red plastic, the default studio environment, distance 4.2, fov 30, 512x512.
Scene defaultScene();

// Applies the JSON form over `scene`; throws pbr::Error naming `origin`.
void applySceneJson(Scene& scene, const nlohmann::json& json, const std::string& origin);
Scene loadSceneFile(const std::string& path);
nlohmann::json sceneToJson(const Scene& scene);

// Parsers shared by the CLI flags and the JSON form; each throws pbr::Error on bad text.
int parseTonemap(const std::string& name);
const char* tonemapName(int tonemap);
Background parseBackground(const std::string& text);
void parseSize(const std::string& text, int& width, int& height);  // "WxH"

// Largest image side accepted anywhere (keeps a typo from allocating gigabytes).
constexpr int kMaxImageSide = 16384;

}  // namespace pbr
