// environment.h — equirectangular HDR environments (equirect.glsl gives the mapping).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "image/image.h"

namespace pbr {

// A name from assets/env/ (file stem: "studio", "outdoor", "furnace", ...) or a path to a
// .hdr/.exr file. Throws pbr::Error for unknown names, unreadable files, or maps that are not
// 2:1, smaller than 8x4 or larger than 16384x8192.
Image loadEnvironment(const std::string& nameOrPath);

// The file a name or path stands for (as loadEnvironment resolves it; not read or checked).
// Throws pbr::Error for unknown names.
std::filesystem::path environmentPath(const std::string& nameOrPath);

// The names available in assets/env/, sorted.
std::vector<std::string> environmentNames();

}  // namespace pbr
