#include "core/material_io.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/paths.h"

namespace pbr {

namespace {

std::string trim(std::string_view s) {
    size_t begin = s.find_first_not_of(" \t");
    size_t end = s.find_last_not_of(" \t");
    return begin == std::string_view::npos ? std::string()
                                           : std::string(s.substr(begin, end - begin + 1));
}

float parseFloat(const std::string& text, const std::string& what) {
    float value = 0.0f;
    auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(value))
        throw Error(what + ": '" + text + "' is not a finite number");
    return value;
}

const MaterialParameter* findParameter(std::string_view name) {
    for (const MaterialParameter& p : materialParameters())
        if (name == p.name) return &p;
    return nullptr;
}

std::string knownKeys() {
    std::string keys = "baseColor";
    for (const MaterialParameter& p : materialParameters()) keys += std::string(", ") + p.name;
    return keys + ", model";
}

int parseModel(const std::string& name, const std::string& origin) {
    if (name == "disney") return shading::MATERIAL_MODEL_DISNEY;
    if (name == "lambert") return shading::MATERIAL_MODEL_LAMBERT;
    throw Error(origin + ": model '" + name + "' is unknown (use disney or lambert)");
}

}  // namespace

const std::vector<MaterialParameter>& materialParameters() {
    static const std::vector<MaterialParameter> parameters = {
        {"metallic", &Material::metallic, 0.0f, 1.0f,
         "0 dielectric, 1 metal (baseColor becomes F0)"},
        {"roughness", &Material::roughness, 0.0f, 1.0f,
         "perceptual roughness; GGX alpha = roughness^2"},
        {"specular", &Material::specular, 0.0f, 1.0f,
         "dielectric F0 = 0.08 * specular (0.5 = ior 1.5)"},
        {"specularTint", &Material::specularTint, 0.0f, 1.0f,
         "tints dielectric specular toward the base hue"},
        {"anisotropic", &Material::anisotropic, 0.0f, 1.0f,
         "stretches the highlight along the tangent"},
        {"sheen", &Material::sheen, 0.0f, 1.0f, "grazing sheen for cloth"},
        {"sheenTint", &Material::sheenTint, 0.0f, 1.0f, "tints sheen toward the base hue"},
        {"clearcoat", &Material::clearcoat, 0.0f, 1.0f,
         "strength of a glossy ior-1.5 coat over the base"},
        {"clearcoatGloss", &Material::clearcoatGloss, 0.0f, 1.0f,
         "coat glossiness: 0 satin, 1 gloss"},
        {"subsurface", &Material::subsurface, 0.0f, 1.0f,
         "flattens diffuse like sub-surface scattering"},
        {"transmission", &Material::transmission, 0.0f, 1.0f, "blend toward a rough glass BTDF"},
        {"ior", &Material::ior, 1.0f, 3.0f, "index of refraction of the transmissive part"},
    };
    return parameters;
}

void validateMaterial(const Material& material, const std::string& origin) {
    for (int c = 0; c < 3; ++c) {
        float v = material.baseColor[c];
        if (!(v >= 0.0f && v <= 1.0f))
            throw Error(origin + ": baseColor components must be in [0, 1], got " +
                        std::to_string(v));
    }
    for (const MaterialParameter& p : materialParameters()) {
        float v = material.*p.field;
        if (!(v >= p.min && v <= p.max)) {
            std::ostringstream msg;
            msg << origin << ": " << p.name << " = " << v << " is outside [" << p.min << ", "
                << p.max << "]";
            throw Error(msg.str());
        }
    }
    if (material.model != shading::MATERIAL_MODEL_DISNEY &&
        material.model != shading::MATERIAL_MODEL_LAMBERT)
        throw Error(origin + ": model must be disney or lambert");
}

Material materialFromJson(const nlohmann::json& json, const std::string& origin) {
    if (!json.is_object()) throw Error(origin + ": a material must be a JSON object");
    Material material = shading::makeDefaultMaterial();
    for (const auto& [key, value] : json.items()) {
        if (key == "baseColor") {
            if (!value.is_array() || value.size() != 3 ||
                !std::all_of(value.begin(), value.end(),
                             [](const auto& v) { return v.is_number(); }))
                throw Error(origin + ": baseColor must be an array of three numbers");
            for (int c = 0; c < 3; ++c)
                material.baseColor[c] = value[static_cast<size_t>(c)].get<float>();
        } else if (key == "model") {
            if (!value.is_string()) throw Error(origin + ": model must be a string");
            material.model = parseModel(value.get<std::string>(), origin);
        } else if (key == "name" || key == "description") {
            // Free-text labels a preset may carry.
        } else if (const MaterialParameter* p = findParameter(key)) {
            if (!value.is_number()) throw Error(origin + ": " + key + " must be a number");
            material.*p->field = value.get<float>();
        } else {
            throw Error(origin + ": unknown material key '" + key + "' (known: " + knownKeys() +
                        ")");
        }
    }
    validateMaterial(material, origin);
    return material;
}

nlohmann::json materialToJson(const Material& material) {
    nlohmann::json json;
    json["baseColor"] = {material.baseColor.x, material.baseColor.y, material.baseColor.z};
    for (const MaterialParameter& p : materialParameters()) json[p.name] = material.*p.field;
    json["model"] = material.model == shading::MATERIAL_MODEL_LAMBERT ? "lambert" : "disney";
    return json;
}

void applyMaterialOverride(Material& material, std::string_view assignment) {
    const std::string origin = "--set " + std::string(assignment);
    size_t eq = assignment.find('=');
    if (eq == std::string_view::npos) throw Error(origin + ": expected key=value");
    std::string key = trim(assignment.substr(0, eq));
    std::string value = trim(assignment.substr(eq + 1));
    if (key == "baseColor") {
        std::stringstream parts(value);
        std::string part;
        int c = 0;
        while (std::getline(parts, part, ',')) {
            if (c >= 3) throw Error(origin + ": baseColor takes r,g,b");
            material.baseColor[c++] = parseFloat(trim(part), origin);
        }
        if (c == 1)
            material.baseColor = glm::vec3(material.baseColor.x);
        else if (c != 3)
            throw Error(origin + ": baseColor takes r,g,b");
    } else if (key == "model") {
        material.model = parseModel(value, origin);
    } else if (const MaterialParameter* p = findParameter(key)) {
        material.*p->field = parseFloat(value, origin);
    } else {
        throw Error(origin + ": unknown material key '" + key + "' (known: " + knownKeys() + ")");
    }
    validateMaterial(material, origin);
}

std::vector<std::string> materialPresetNames() {
    std::vector<std::string> names;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(assetsDir() / "materials", ec))
        if (entry.path().extension() == ".json") names.push_back(entry.path().stem().string());
    std::sort(names.begin(), names.end());
    return names;
}

Material loadMaterial(const std::string& presetOrPath) {
    std::filesystem::path path = presetOrPath;
    bool looksLikePath = presetOrPath.find('/') != std::string::npos || path.extension() == ".json";
    if (!looksLikePath) {
        path = assetsDir() / "materials" / (presetOrPath + ".json");
        if (!std::filesystem::exists(path)) {
            std::string known;
            for (const std::string& name : materialPresetNames()) known += " " + name;
            throw Error("unknown material preset '" + presetOrPath + "' (presets:" + known +
                        "; or give a path to a .json file)");
        }
    }
    std::ifstream in(path);
    if (!in) throw Error(path.string() + ": cannot open material file");
    nlohmann::json json;
    try {
        json = nlohmann::json::parse(in);
    } catch (const nlohmann::json::parse_error& e) {
        throw Error(path.string() + ": malformed JSON: " + e.what());
    }
    return materialFromJson(json, path.string());
}

}  // namespace pbr
