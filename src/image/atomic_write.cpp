#include "image/atomic_write.h"

#include <unistd.h>

#include <atomic>
#include <exception>
#include <string>
#include <system_error>

#include "core/error.h"
#include "image/io_detail.h"

namespace pbr::detail {

namespace fs = std::filesystem;

namespace {

// Unique within the process (counter) and across processes (pid), so parallel writers of the
// same target never share a temporary file.
fs::path temporarySibling(const fs::path& path) {
    static std::atomic<unsigned> counter{0};
    std::string name(1, '.');
    name.append(path.filename().string())
        .append(".tmp-")
        .append(std::to_string(::getpid()))
        .append("-")
        .append(std::to_string(counter++));
    return path.parent_path() / name;
}

void removeQuietly(const fs::path& path) {
    std::error_code ignored;
    fs::remove(path, ignored);
}

}  // namespace

void atomicWrite(const fs::path& path, const std::function<void(const fs::path&)>& write) {
    if (path.filename().empty()) throw Error(quoted(path) + ": not a file name");
    fs::path folder = path.parent_path().empty() ? fs::path(".") : path.parent_path();
    std::error_code ec;
    if (!fs::is_directory(folder, ec)) {
        throw Error("cannot write " + quoted(path) + ": folder " + quoted(folder) +
                    " does not exist");
    }
    fs::path temp = temporarySibling(path);
    try {
        write(temp);
    } catch (const std::exception& e) {
        removeQuietly(temp);
        throw Error("cannot write " + quoted(path) + ": " + e.what());
    }
    fs::rename(temp, path, ec);
    if (ec) {
        removeQuietly(temp);
        throw Error("cannot write " + quoted(path) + ": " + ec.message());
    }
}

}  // namespace pbr::detail
