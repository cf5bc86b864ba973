// environment.h — equirectangular HDR environments (equirect.glsl gives the mapping).
#pragma once

#include <string>
#include <vector>

#include "image/image.h"

namespace pbr {

// A name from assets/env/ (file stem: "studio", "outdoor", "furnace", ...) or a path to a
// .hdr/.exr file. Throws pbr::Error for unknown names, unreadable files, or maps that are not
// 2:1, smaller than 8x4 or larger than 16384x8192.
Image loadEnvironment(const std::string& nameOrPath);

// The names available in assets/env/, sorted.
std::vector<std::string> environmentNames();

}  // namespace pbr
