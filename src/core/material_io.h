// material_io.h — Material <-> JSON, presets by name, and `key=value` overrides.
//
// JSON form: an object whose keys are exactly the Material field names (material.glsl), every key
// optional (missing ones keep their defaults): "baseColor": [r, g, b] (linear), the scalars as
// numbers, "model": "disney" | "lambert". Unknown keys and out-of-range values are errors.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/shading.h"

namespace pbr {

using shading::Material;

// One scalar parameter: its JSON/CLI name, valid range and a one-line description (the UI's
// slider range and tooltip come from here too).
struct MaterialParameter {
    const char* name;
    float Material::*field;
    float min;
    float max;
    const char* description;
};

// The scalar parameters in Burley's order (baseColor and model are handled separately).
const std::vector<MaterialParameter>& materialParameters();

// Throws pbr::Error naming `origin` (a file name or "--set") and the offending key.
Material materialFromJson(const nlohmann::json& json, const std::string& origin);
nlohmann::json materialToJson(const Material& material);

// Applies one `key=value` override; baseColor takes `r,g,b`, model takes disney|lambert.
void applyMaterialOverride(Material& material, std::string_view assignment);

// Names of the presets in assets/materials/, sorted.
std::vector<std::string> materialPresetNames();

// A preset name (assets/materials/<name>.json) or a path to a .json file.
Material loadMaterial(const std::string& presetOrPath);

// Throws pbr::Error if any parameter is outside its range.
void validateMaterial(const Material& material, const std::string& origin);

}  // namespace pbr
