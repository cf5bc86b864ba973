#include "core/scene.h"

#include <charconv>
#include <fstream>
#include <sstream>

#include "core/error.h"

namespace pbr {

namespace {

float numberField(const nlohmann::json& json, const char* key, const std::string& origin) {
    const nlohmann::json& value = json.at(key);
    if (!value.is_number()) throw Error(origin + ": '" + key + "' must be a number");
    return value.get<float>();
}

std::string stringField(const nlohmann::json& value, const char* key, const std::string& origin) {
    if (!value.is_string()) throw Error(origin + ": '" + key + "' must be a string");
    return value.get<std::string>();
}

void checkCamera(const OrbitCamera& camera, const std::string& origin) {
    if (!(camera.distance > 0.0f)) throw Error(origin + ": camera distance must be > 0");
    if (!(camera.fovYDeg > 0.0f && camera.fovYDeg < 180.0f))
        throw Error(origin + ": fov must be in (0, 180) degrees");
    if (!(camera.elevationDeg >= -90.0f && camera.elevationDeg <= 90.0f))
        throw Error(origin + ": camera elevation must be in [-90, 90] degrees");
}

}  // namespace

Scene defaultScene() {
    Scene scene;
    scene.material = loadMaterial("red_plastic");
    return scene;
}

int parseTonemap(const std::string& name) {
    if (name == "linear") return shading::TONEMAP_LINEAR;
    if (name == "aces") return shading::TONEMAP_ACES;
    if (name == "neutral") return shading::TONEMAP_NEUTRAL;
    throw Error("tone mapper '" + name + "' is unknown (use linear, aces or neutral)");
}

const char* tonemapName(int tonemap) {
    switch (tonemap) {
        case shading::TONEMAP_LINEAR:
            return "linear";
        case shading::TONEMAP_ACES:
            return "aces";
        default:
            return "neutral";
    }
}

Background parseBackground(const std::string& text) {
    Background background;
    if (text == "env") return background;
    if (text == "blur") {
        background.kind = BackgroundKind::Blurred;
        return background;
    }
    if (text == "transparent") {
        background.kind = BackgroundKind::Transparent;
        return background;
    }
    const std::string prefix = "color:";
    if (text.rfind(prefix, 0) == 0) {
        std::stringstream parts(text.substr(prefix.size()));
        std::string part;
        int c = 0;
        while (std::getline(parts, part, ',')) {
            float v = 0.0f;
            auto [ptr, ec] = std::from_chars(part.data(), part.data() + part.size(), v);
            if (c >= 3 || ec != std::errc() || ptr != part.data() + part.size() || v < 0.0f)
                throw Error("background '" + text + "': expected color:r,g,b with values >= 0");
            background.color[c++] = v;
        }
        if (c != 3) throw Error("background '" + text + "': expected color:r,g,b");
        background.kind = BackgroundKind::Color;
        return background;
    }
    throw Error("background '" + text + "' is unknown (use env, blur, color:r,g,b or transparent)");
}

void parseSize(const std::string& text, int& width, int& height) {
    size_t x = text.find('x');
    auto parsePart = [&](std::string_view part) {
        int v = 0;
        auto [ptr, ec] = std::from_chars(part.data(), part.data() + part.size(), v);
        if (ec != std::errc() || ptr != part.data() + part.size() || v < 1 || v > kMaxImageSide)
            throw Error("size '" + text +
                        "': expected WxH with 1 <= W, H <= " + std::to_string(kMaxImageSide));
        return v;
    };
    if (x == std::string::npos) throw Error("size '" + text + "': expected WxH, e.g. 512x512");
    std::string_view view(text);
    width = parsePart(view.substr(0, x));
    height = parsePart(view.substr(x + 1));
}

void applySceneJson(Scene& scene, const nlohmann::json& json, const std::string& origin) {
    if (!json.is_object()) throw Error(origin + ": a scene must be a JSON object");
    for (const auto& [key, value] : json.items()) {
        if (key == "model") {
            scene.model = stringField(value, "model", origin);
        } else if (key == "material") {
            scene.material = value.is_string() ? loadMaterial(value.get<std::string>())
                                               : materialFromJson(value, origin + " (material)");
        } else if (key == "set") {
            if (!value.is_array()) throw Error(origin + ": 'set' must be an array of strings");
            for (const auto& item : value)
                applyMaterialOverride(scene.material, stringField(item, "set", origin));
        } else if (key == "environment") {
            scene.environment = stringField(value, "environment", origin);
        } else if (key == "environmentRotation") {
            scene.environmentRotationDeg = numberField(json, "environmentRotation", origin);
        } else if (key == "camera") {
            if (!value.is_object()) throw Error(origin + ": 'camera' must be an object");
            for (const auto& [ckey, cvalue] : value.items()) {
                if (ckey == "azimuth")
                    scene.camera.azimuthDeg = numberField(value, "azimuth", origin);
                else if (ckey == "elevation")
                    scene.camera.elevationDeg = numberField(value, "elevation", origin);
                else if (ckey == "distance")
                    scene.camera.distance = numberField(value, "distance", origin);
                else if (ckey == "fov")
                    scene.camera.fovYDeg = numberField(value, "fov", origin);
                else if (ckey == "target") {
                    if (!cvalue.is_array() || cvalue.size() != 3)
                        throw Error(origin + ": camera target must be [x, y, z]");
                    for (int c = 0; c < 3; ++c)
                        scene.camera.target[c] = cvalue[static_cast<size_t>(c)].get<float>();
                } else {
                    throw Error(origin + ": unknown camera key '" + ckey +
                                "' (known: azimuth, elevation, distance, fov, target)");
                }
            }
            checkCamera(scene.camera, origin);
        } else if (key == "size") {
            if (!value.is_array() || value.size() != 2 || !value[0].is_number_integer() ||
                !value[1].is_number_integer())
                throw Error(origin + ": 'size' must be [width, height]");
            parseSize(
                std::to_string(value[0].get<int>()) + "x" + std::to_string(value[1].get<int>()),
                scene.view.width, scene.view.height);
        } else if (key == "exposure") {
            scene.view.exposureEv = numberField(json, "exposure", origin);
        } else if (key == "tonemap") {
            scene.view.tonemap = parseTonemap(stringField(value, "tonemap", origin));
        } else if (key == "background") {
            if (value.is_array()) {
                if (value.size() != 3)
                    throw Error(origin + ": background colour must be [r, g, b]");
                scene.view.background.kind = BackgroundKind::Color;
                for (int c = 0; c < 3; ++c)
                    scene.view.background.color[c] = value[static_cast<size_t>(c)].get<float>();
            } else {
                scene.view.background = parseBackground(stringField(value, "background", origin));
            }
        } else if (key == "energyCompensation") {
            if (!value.is_boolean())
                throw Error(origin + ": 'energyCompensation' must be true or false");
            scene.energyCompensation = value.get<bool>();
        } else {
            throw Error(origin + ": unknown scene key '" + key + "'");
        }
    }
}

Scene loadSceneFile(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw Error(path + ": cannot open scene file");
    nlohmann::json json;
    try {
        json = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
        throw Error(path + ": malformed JSON: " + e.what());
    }
    Scene scene = defaultScene();
    try {
        applySceneJson(scene, json, path);
    } catch (const nlohmann::json::exception& e) {
        throw Error(path + ": " + e.what());
    }
    return scene;
}

nlohmann::json sceneToJson(const Scene& scene) {
    nlohmann::json json;
    json["model"] = scene.model;
    json["material"] = materialToJson(scene.material);
    json["environment"] = scene.environment;
    json["environmentRotation"] = scene.environmentRotationDeg;
    json["camera"] = {
        {"azimuth", scene.camera.azimuthDeg},
        {"elevation", scene.camera.elevationDeg},
        {"distance", scene.camera.distance},
        {"fov", scene.camera.fovYDeg},
        {"target", {scene.camera.target.x, scene.camera.target.y, scene.camera.target.z}}};
    json["size"] = {scene.view.width, scene.view.height};
    json["exposure"] = scene.view.exposureEv;
    json["tonemap"] = tonemapName(scene.view.tonemap);
    switch (scene.view.background.kind) {
        case BackgroundKind::Environment:
            json["background"] = "env";
            break;
        case BackgroundKind::Blurred:
            json["background"] = "blur";
            break;
        case BackgroundKind::Transparent:
            json["background"] = "transparent";
            break;
        case BackgroundKind::Color: {
            const glm::vec3& c = scene.view.background.color;
            json["background"] = {c.x, c.y, c.z};
            break;
        }
    }
    json["energyCompensation"] = scene.energyCompensation;
    return json;
}

}  // namespace pbr
