#include "app/scripted_settings.h"

#include <charconv>
#include <cmath>
#include <string>

#include "core/error.h"

namespace pbr::app {

namespace {

float parseFloat(std::string_view key, std::string_view text, float lo, float hi) {
    float value = 0.0f;
    auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(value))
        throw Error("--set " + std::string(key) + ": '" + std::string(text) + "' is not a number");
    if (value < lo || value > hi)
        throw Error("--set " + std::string(key) + ": " + std::string(text) + " is outside [" +
                    std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return value;
}

bool parseBool(std::string_view key, std::string_view text) {
    if (text == "true" || text == "1" || text == "on") return true;
    if (text == "false" || text == "0" || text == "off") return false;
    throw Error("--set " + std::string(key) + ": expected true or false, got '" +
                std::string(text) + "'");
}

}  // namespace

ViewMode parseViewMode(const std::string& name) {
    if (name == "raster") return ViewMode::Raster;
    if (name == "trace") return ViewMode::Traced;
    if (name == "split") return ViewMode::Split;
    if (name == "diff") return ViewMode::Difference;
    throw Error("view '" + name + "': expected raster, trace, split or diff");
}

const char* viewModeName(ViewMode mode) {
    switch (mode) {
        case ViewMode::Raster:
            return "raster";
        case ViewMode::Traced:
            return "trace";
        case ViewMode::Split:
            return "split";
        case ViewMode::Difference:
            return "diff";
    }
    return "raster";
}

AppState defaultAppState() {
    AppState state;
    state.scene = defaultScene();
    return state;
}

void applySetting(AppState& state, std::string_view assignment) {
    size_t eq = assignment.find('=');
    if (eq == std::string_view::npos || eq == 0)
        throw Error("--set '" + std::string(assignment) + "': expected key=value");
    std::string_view key = assignment.substr(0, eq);
    std::string_view value = assignment.substr(eq + 1);
    Scene& scene = state.scene;
    if (key == "exposure") {
        scene.view.exposureEv = parseFloat(key, value, -10.0f, 10.0f);
    } else if (key == "rotation") {
        scene.environmentRotationDeg = parseFloat(key, value, -360.0f, 360.0f);
    } else if (key == "tonemap") {
        scene.view.tonemap = parseTonemap(std::string(value));
    } else if (key == "background") {
        scene.view.background = parseBackground(std::string(value));
    } else if (key == "view") {
        state.mode = parseViewMode(std::string(value));
    } else if (key == "split") {
        state.splitPosition = parseFloat(key, value, 0.0f, 1.0f);
    } else if (key == "azimuth") {
        scene.camera.azimuthDeg = parseFloat(key, value, -360.0f, 360.0f);
    } else if (key == "elevation") {
        scene.camera.elevationDeg = parseFloat(key, value, -89.0f, 89.0f);
    } else if (key == "distance") {
        scene.camera.distance = parseFloat(key, value, 1e-3f, 1e4f);
    } else if (key == "fov") {
        scene.camera.fovYDeg = parseFloat(key, value, 1.0f, 150.0f);
    } else if (key == "thetaI") {
        state.plotThetaIDeg = parseFloat(key, value, 0.0f, 89.0f);
    } else if (key == "energyCompensation") {
        scene.energyCompensation = parseBool(key, value);
    } else if (key == "rasterScale") {
        state.rasterScale = parseFloat(key, value, 0.25f, 1.0f);
    } else if (key == "msaa") {
        float samples = parseFloat(key, value, 1.0f, 4.0f);
        if (samples != 1.0f && samples != 2.0f && samples != 4.0f)
            throw Error("--set msaa: expected 1, 2 or 4");
        state.rasterMsaa = static_cast<int>(samples);
    } else if (key == "adaptive") {
        state.adaptiveQuality = parseBool(key, value);
    } else if (key == "refine") {
        state.refineWhenStill = parseBool(key, value);
    } else if (key == "help") {
        state.showHelp = parseBool(key, value);
    } else if (key == "flip") {
        state.flipDifference = parseBool(key, value);
    } else {
        // Everything else is a material key; applyMaterialOverride names unknown keys.
        applyMaterialOverride(scene.material, assignment);
    }
}

}  // namespace pbr::app
