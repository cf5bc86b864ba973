// atomic_write.h — internal to src/image and the IBL cache's entries: write a file through a
// temporary sibling and rename it into place, so readers never see a half-written file and a
// failure leaves nothing behind.
#pragma once

#include <filesystem>
#include <functional>

namespace pbr::detail {

// Calls write(tempPath) with a fresh temporary path in path's folder, then renames it onto path.
// If write throws or the rename fails, the temporary file is removed and a pbr::Error naming
// path is thrown; path itself is never touched.
void atomicWrite(const std::filesystem::path& path,
                 const std::function<void(const std::filesystem::path&)>& write);

}  // namespace pbr::detail
