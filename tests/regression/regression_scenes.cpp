// regression_scenes.cpp — see regression_scenes.h.
#include "regression_scenes.h"

#include <fstream>
#include <set>

#include "core/error.h"
#include "image/image_io.h"

namespace pbr::regression {

std::vector<RegressionScene> loadRegressionScenes(const std::filesystem::path& path) {
    std::ifstream in(path);
    if (!in) throw Error("'" + path.string() + "': cannot open the scene list");
    nlohmann::json list;
    try {
        list = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
        throw Error("'" + path.string() + "': not valid JSON: " + e.what());
    }
    const nlohmann::json defaults = list.value("defaults", nlohmann::json::object());
    if (!list.contains("scenes") || !list["scenes"].is_array())
        throw Error("'" + path.string() + "': expected a \"scenes\" array");
    std::vector<RegressionScene> scenes;
    std::set<std::string> names;
    for (const nlohmann::json& entry : list["scenes"]) {
        nlohmann::json merged = defaults;
        merged.merge_patch(entry);
        if (!merged.contains("name") || !merged["name"].is_string())
            throw Error("'" + path.string() + "': a scene has no \"name\"");
        RegressionScene s{merged["name"].get<std::string>(), defaultScene(), 0.0, {}};
        const std::string origin = path.string() + " scene '" + s.name + "'";
        if (!names.insert(s.name).second) throw Error(origin + ": the name is used twice");
        if (!merged.contains("flipTolerance") || !merged["flipTolerance"].is_number())
            throw Error(origin + ": needs a numeric \"flipTolerance\"");
        s.flipTolerance = merged["flipTolerance"].get<double>();
        if (merged.contains("material") && merged["material"].is_string())
            s.preset = merged["material"].get<std::string>();
        if (merged.contains("refine")) {
            if (!merged["refine"].is_boolean())
                throw Error(origin + ": \"refine\" must be true or false");
            s.refine = merged["refine"].get<bool>();
        }
        // Keys of the list itself, not of the scene.
        for (const char* key : {"name", "flipTolerance", "why", "refine"}) merged.erase(key);
        applySceneJson(s.scene, merged, origin);
        scenes.push_back(std::move(s));
    }
    return scenes;
}

void writeRegressionPng(const Image& image, const Scene& scene, const std::filesystem::path& path) {
    savePng(image, path, scene.view.exposureEv, scene.view.tonemap);
}

}  // namespace pbr::regression
