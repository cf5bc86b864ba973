// material_options.h — the --material / --set flags every subcommand that takes a material shares.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/material_io.h"

namespace pbr::cli {

struct MaterialOptions {
    std::string material;  // preset name or .json path; empty = the command's default
    std::vector<std::string> overrides;

    void add(CLI::App& command, const std::string& defaultPreset);
    Material resolve() const;

  private:
    std::string defaultPreset_;
};

}  // namespace pbr::cli
