#include "core/paths.h"

#include <cstdlib>

namespace pbr {

std::filesystem::path dataDir() {
    if (const char* env = std::getenv("PBRVIEW_DATA_DIR"); env && *env) return env;
    return PBRVIEW_SOURCE_DIR;
}

std::filesystem::path assetsDir() {
    return dataDir() / "assets";
}
std::filesystem::path shadersDir() {
    return dataDir() / "shaders";
}

}  // namespace pbr
