// environment.cpp — named environments from assets/env/ and the checks an equirect map must pass.
#include "image/environment.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "core/error.h"
#include "core/paths.h"
#include "image/image_io.h"
#include "image/io_detail.h"

namespace pbr {

namespace fs = std::filesystem;

namespace {

bool isEnvironmentFile(const fs::path& path) {
    std::string ext = path.extension().string();
    return ext == ".hdr" || ext == ".exr";
}

// A bare name ("studio") is looked up in assets/env/; anything with a folder or an extension is
// a path.
fs::path resolve(const std::string& nameOrPath) {
    fs::path given(nameOrPath);
    if (nameOrPath.find('/') != std::string::npos || given.has_extension()) return given;
    for (const char* ext : {".hdr", ".exr"}) {
        fs::path candidate = assetsDir() / "env" / (nameOrPath + ext);
        if (fs::exists(candidate)) return candidate;
    }
    std::string known;
    for (const std::string& name : environmentNames()) known += (known.empty() ? "" : ", ") + name;
    throw Error("unknown environment '" + nameOrPath + "' (known: " + known +
                "; or give a .hdr/.exr path)");
}

}  // namespace

fs::path environmentPath(const std::string& nameOrPath) {
    return resolve(nameOrPath);
}

Image loadEnvironment(const std::string& nameOrPath) {
    fs::path path = resolve(nameOrPath);
    Image image = loadImage(path);
    const std::string where = detail::quoted(path);
    if (image.width != 2 * image.height) {
        throw Error(where + ": an equirectangular environment must be 2:1, this one is " +
                    std::to_string(image.width) + "x" + std::to_string(image.height));
    }
    if (image.width < 8 || image.width > 16384) {
        throw Error(where + ": environment size " + std::to_string(image.width) + "x" +
                    std::to_string(image.height) + " is outside 8x4 .. 16384x8192");
    }
    for (size_t i = 0; i < image.pixels.size(); ++i) {
        glm::vec4& px = image.pixels[i];
        if (!std::isfinite(px.x) || !std::isfinite(px.y) || !std::isfinite(px.z)) {
            const size_t width = static_cast<size_t>(image.width);
            throw Error(where + ": environment has a NaN or infinite texel at (" +
                        std::to_string(i % width) + ", " + std::to_string(i / width) + ")");
        }
        // Radiance cannot be negative; lossy EXR (DWAA/DWAB) can ring slightly below zero.
        px = glm::vec4(std::max(px.x, 0.0f), std::max(px.y, 0.0f), std::max(px.z, 0.0f), 1.0f);
    }
    return image;
}

std::vector<std::string> environmentNames() {
    std::set<std::string> names;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(assetsDir() / "env", ec)) {
        if (entry.is_regular_file() && isEnvironmentFile(entry.path())) {
            names.insert(entry.path().stem().string());
        }
    }
    return {names.begin(), names.end()};
}

}  // namespace pbr
