#include "cli/material_options.h"

namespace pbr::cli {

void MaterialOptions::add(CLI::App& command, const std::string& defaultPreset) {
    defaultPreset_ = defaultPreset;
    command.add_option("--material", material,
                       "material preset name (assets/materials/<name>.json) or a .json file; "
                       "default " +
                           defaultPreset);
    command.add_option("--set", overrides,
                       "override one material parameter, key=value (baseColor=r,g,b; "
                       "model=disney|lambert); repeatable, applied in order");
}

Material MaterialOptions::resolve() const {
    Material m = loadMaterial(material.empty() ? defaultPreset_ : material);
    for (const std::string& assignment : overrides) applyMaterialOverride(m, assignment);
    return m;
}

}  // namespace pbr::cli
