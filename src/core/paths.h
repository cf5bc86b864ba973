// paths.h — where pbrview finds shaders/ and assets/ at run time.
#pragma once

#include <filesystem>
#include <string>

namespace pbr {

// The folder holding shaders/ and assets/: $PBRVIEW_DATA_DIR if set, else the source tree the
// binary was built from.
std::filesystem::path dataDir();
std::filesystem::path assetsDir();
std::filesystem::path shadersDir();

}  // namespace pbr
