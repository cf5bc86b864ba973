// reference_set.cpp — see reference_set.h.
#include "reference_set.h"

#include <fstream>
#include <limits>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/material_io.h"
#include "diff/diff_metrics.h"

namespace pbr::reference {

const std::vector<std::string>& referenceEnvironments() {
    static const std::vector<std::string> names = {"studio", "outdoor", "furnace"};
    return names;
}

Scene canonicalScene(const std::string& preset, const std::string& environment) {
    Scene scene = defaultScene();
    scene.model = "sphere";
    scene.material = loadMaterial(preset);
    scene.environment = environment;
    scene.camera.azimuthDeg = 0.0f;
    scene.camera.elevationDeg = 0.0f;
    scene.camera.distance = 4.2f;
    scene.camera.fovYDeg = 30.0f;
    scene.view.width = 128;
    scene.view.height = 128;
    return scene;
}

std::filesystem::path referencePath(const std::filesystem::path& dir, const std::string& preset,
                                    const std::string& environment) {
    return dir / (preset + "_" + environment + ".exr");
}

Budgets loadBudgets(const std::filesystem::path& path) {
    std::ifstream in(path);
    if (!in) throw Error("'" + path.string() + "': cannot open the budgets");
    nlohmann::json json;
    try {
        json = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
        throw Error("'" + path.string() + "': not valid JSON: " + e.what());
    }
    Budgets budgets;
    if (!json.contains("budgets") || !json["budgets"].is_object())
        throw Error("'" + path.string() + "': expected a \"budgets\" object");
    for (const auto& [preset, perEnv] : json["budgets"].items()) {
        for (const std::string& env : referenceEnvironments()) {
            if (!perEnv.contains(env) || !perEnv[env].contains("relMae") ||
                !perEnv[env]["relMae"].is_number())
                throw Error("'" + path.string() + "': preset '" + preset +
                            "' has no numeric relMae for '" + env + "'");
            budgets[preset][env] = Budget{perEnv[env]["relMae"].get<double>(),
                                          perEnv[env].value("note", std::string())};
        }
    }
    return budgets;
}

double coveredRelMae(const Image& test, const Image& reference) {
    diff::DiffSettings settings;
    settings.metric = diff::Metric::RelMae;
    settings.mask = diff::MaskMode::Alpha;
    settings.fail = std::numeric_limits<double>::infinity();
    return diff::compareImages(test, reference, settings).relMae;
}

}  // namespace pbr::reference
