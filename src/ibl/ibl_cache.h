// ibl_cache.h — the on-disk cache of baked environments (issue 3: "cache nothing on disk unless
// it is keyed by content and versioned"). A bake is ~215 ms of llvmpipe work plus ~130 ms of LLVM
// compilation on its first draw; reading its textures back from a file is a few milliseconds.
//
// Key: a 128-bit hash (content_hash.h) of the decoded equirect pixels and size, every
// IblSettings field, the resolved text of the bake's shaders (IblBaker::shaderFiles(), includes
// expanded: any shader edit misses), the bake's C++ sources (hashed at build time), the file
// format version, and GL_VENDOR / GL_RENDERER / GL_VERSION (another driver gives other bits).
// Entries are written through a temporary file and a rename, and read defensively: a short,
// corrupt or mismatched file is reported in one warning line and the environment is re-baked.
// Bounded: after each store the oldest entries (by last use) beyond maxEntries or maxBytes are
// deleted.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>

#include "ibl/content_hash.h"
#include "ibl/environment_maps.h"
#include "image/image.h"

namespace pbr::ibl {

struct IblCacheConfig {
    std::filesystem::path dir;  // empty: caching is off
    int maxEntries = 8;
    // With the default IblSettings a 512 x 256 map's entry is 1,784,320 bytes (~1.78 MB: its
    // RGBA32F mips 1.. 0.70 MB, the 128^2..4^2 prefiltered chain 1.05 MB, the irradiance and its
    // two diffuse moment cubes 12 KB each), a 1k x 512 one 3,881,472 bytes (~3.88 MB, its
    // mips 2.8 MB; the 3,856,896 measured before the moments plus 2 x 12,288).
    std::uintmax_t maxBytes = std::uintmax_t{128} << 20;
    bool enabled() const { return !dir.empty(); }
};

// Off when $PBRVIEW_NO_CACHE is set to anything but "" or "0"; otherwise
// $XDG_CACHE_HOME/pbrview when XDG_CACHE_HOME is an absolute path (XDG base directory spec),
// else $HOME/.cache/pbrview; off when neither is known.
IblCacheConfig iblCacheFromEnvironment();
inline IblCacheConfig iblCacheOff() {
    return {};
}

// The key of `equirect` baked with `settings` by the driver of the current context.
Hash128 iblCacheKey(const Image& equirect, const IblSettings& settings);

// What bakeThroughCache did.
enum class CacheOutcome { Off, Hit, Miss, Rejected };  // Rejected: unreadable entry, re-baked

// The entry's file in `cache` (it may not exist).
std::filesystem::path iblCacheEntryPath(const IblCacheConfig& cache, const Hash128& key);

// Loads the entry for `key` into new textures; nullopt when there is none or (after a warning
// on stderr) when it cannot be used: not a regular file, or a header other than what
// bake(equirect, settings) would have written (sizes, key, length; checked before the payload is
// allocated). Needs a current context.
std::optional<EnvironmentMaps> loadIblCacheEntry(const IblCacheConfig& cache, const Hash128& key,
                                                 const Image& equirect, const IblSettings& settings,
                                                 bool* rejected = nullptr);

// Writes `maps` as the entry for `key`, atomically, then evicts. A failure (read-only disk, no
// space) is one warning: the cache never fails a render.
void storeIblCacheEntry(const IblCacheConfig& cache, const Hash128& key,
                        const EnvironmentMaps& maps);

// Loads `equirect`'s bake from the cache or bakes it (asking `baker` for the baker only then,
// so a hit compiles no precompute program) and stores it.
EnvironmentMaps bakeThroughCache(const IblCacheConfig& cache,
                                 const std::function<const IblBaker&()>& baker,
                                 const Image& equirect, const IblSettings& settings = {},
                                 CacheOutcome* outcome = nullptr);

}  // namespace pbr::ibl
