#include "ibl/ibl_cache.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <system_error>
#include <vector>

#include "bake_sources_hash.h"
#include "core/error.h"
#include "gl/shader_source.h"
#include "image/atomic_write.h"

namespace pbr::ibl {

namespace fs = std::filesystem;

namespace {

// Bump when the file layout below changes (2: the diffuse moment cubes after the irradiance).
constexpr uint32_t kFormatVersion = 2;
constexpr char kMagic[8] = {'P', 'B', 'R', 'V', 'I', 'B', 'L', '\n'};

// The fixed-size header; the payload follows: the equirect's mips 1.. (RGBA32F; mip 0 is the
// caller's image), the prefiltered mips, the irradiance and its two diffuse moment cubes
// (RGBA16F, six faces per level), each
// level tightly packed as glGetTextureImage returns it. The bake's source cube (two thirds of
// the bytes) is left out: nothing samples it after the bake, and every byte read costs llvmpipe
// a fresh page of texture memory.
struct Header {
    char magic[8];
    uint32_t version;
    uint32_t headerBytes;
    uint64_t keyHi, keyLo;
    int32_t width, height, cubeSize, prefilterSize, prefilterLevels, irradianceSize;
    uint64_t payloadBytes;
    uint64_t payloadHashHi, payloadHashLo;
};

// One level of one texture in the payload.
struct Level {
    GLuint texture;
    int level, width, height, depth;  // depth: 1 for the 2D equirect, 6 faces for a cube
    GLenum type;                      // GL_FLOAT (RGBA32F) or GL_HALF_FLOAT (RGBA16F)
    size_t bytes() const {
        return static_cast<size_t>(width) * static_cast<size_t>(height) *
               static_cast<size_t>(depth) * (type == GL_FLOAT ? 16u : 8u);
    }
};

// The payload's levels for maps whose textures exist (allocateEnvironmentTextures).
std::vector<Level> payloadLevels(const EnvironmentMaps& maps) {
    std::vector<Level> levels;
    int equirectLevels = mipCount(std::max(maps.width, maps.height));
    for (int l = 1; l < equirectLevels; ++l)
        levels.push_back({maps.equirect.id(), l, std::max(1, maps.width >> l),
                          std::max(1, maps.height >> l), 1, GL_FLOAT});
    auto cube = [&levels](const gl::Texture& texture, int size, int count) {
        for (int l = 0; l < count; ++l) {
            int s = std::max(1, size >> l);
            levels.push_back({texture.id(), l, s, s, 6, GL_HALF_FLOAT});
        }
    };
    cube(maps.prefiltered, maps.prefilterSize, maps.prefilterLevels);
    cube(maps.irradiance, maps.irradianceSize, 1);
    for (const gl::Texture& moment : maps.diffuseMoments) cube(moment, maps.irradianceSize, 1);
    return levels;
}

size_t payloadBytes(const std::vector<Level>& levels) {
    size_t total = 0;
    for (const Level& level : levels) total += level.bytes();
    return total;
}

void warn(const fs::path& file, const std::string& what) {
    std::fprintf(stderr, "pbrview: warning: IBL cache entry '%s' %s; baking the environment\n",
                 file.c_str(), what.c_str());
}

void hashFile(ContentHasher& hasher, const fs::path& shader) {
    // The text the driver compiles, includes expanded (shader_source.h).
    hasher.add(shader.string());
    hasher.add(gl::loadShaderSource(shader).text);
}

std::string glString(GLenum name) {
    const GLubyte* text = glGetString(name);
    return text ? reinterpret_cast<const char*>(text) : "";
}

// "ibl-" + Hash128::hex() (32 lower-case hex digits) + ".bin": only the names iblCacheEntryPath
// gives, so that a user's own file in the folder (ibl-notes.bin) is never evicted.
bool isEntryName(const std::string& name) {
    const std::string prefix = "ibl-", suffix = ".bin";
    if (name.size() != prefix.size() + 32 + suffix.size() || name.rfind(prefix, 0) != 0 ||
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
        return false;
    return std::all_of(name.begin() + static_cast<std::ptrdiff_t>(prefix.size()),
                       name.end() - static_cast<std::ptrdiff_t>(suffix.size()),
                       [](char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'); });
}

// The temporary name storeIblCacheEntry writes through (image/atomic_write.h): "." + entry name
// + ".tmp-<pid>-<n>".
bool isTempName(const std::string& name) {
    return name.rfind(".ibl-", 0) == 0 && name.find(".tmp-") != std::string::npos;
}

// A store killed between its write and its rename leaves its temporary file behind; one older
// than this is no live writer's (a store takes milliseconds), so eviction deletes it.
constexpr auto kStaleTempAge = std::chrono::hours(1);

// Oldest use first (a hit touches its entry), then deletes beyond the bounds.
void evict(const IblCacheConfig& cache) {
    struct Entry {
        fs::path path;
        fs::file_time_type used;
        std::uintmax_t bytes;
    };
    std::vector<Entry> entries;
    std::error_code ec;
    const fs::file_time_type now = fs::file_time_type::clock::now();
    for (const fs::directory_entry& e : fs::directory_iterator(cache.dir, ec)) {
        const std::string name = e.path().filename().string();
        std::error_code statError;
        // Not followed: a link or a FIFO of that name is not ours to size or delete.
        if (!fs::is_regular_file(e.symlink_status(statError)) || statError) continue;
        const bool entry = isEntryName(name);
        if (!entry && !isTempName(name)) continue;
        // A failed lookup returns file_time_type::min() / uintmax_t(-1), which would sort the
        // file first or wrap `kept`: such a file is skipped.
        std::error_code timeError, sizeError;
        const fs::file_time_type used = e.last_write_time(timeError);
        if (timeError) continue;
        if (!entry) {
            if (now - used > kStaleTempAge) {
                std::error_code ignored;
                fs::remove(e.path(), ignored);
            }
            continue;
        }
        const std::uintmax_t bytes = e.file_size(sizeError);
        if (sizeError) continue;
        entries.push_back({e.path(), used, bytes});
    }
    std::sort(entries.begin(), entries.end(),
              [](const Entry& a, const Entry& b) { return a.used > b.used; });  // newest first
    std::uintmax_t kept = 0;
    for (size_t i = 0; i < entries.size(); ++i) {
        kept += entries[i].bytes;
        // The newest entry stays even when it alone is over maxBytes.
        if (i > 0 && (static_cast<int>(i) >= cache.maxEntries || kept > cache.maxBytes)) {
            std::error_code ignored;
            fs::remove(entries[i].path, ignored);
        }
    }
}

}  // namespace

IblCacheConfig iblCacheFromEnvironment() {
    IblCacheConfig cache;
    const char* off = std::getenv("PBRVIEW_NO_CACHE");
    if (off && *off && std::strcmp(off, "0") != 0) return cache;
    const char* xdg = std::getenv("XDG_CACHE_HOME");
    const char* home = std::getenv("HOME");
    // XDG base directory spec: a relative XDG_CACHE_HOME is invalid and must be ignored.
    if (xdg && *xdg == '/')
        cache.dir = fs::path(xdg) / "pbrview";
    else if (home && *home == '/')
        cache.dir = fs::path(home) / ".cache" / "pbrview";
    return cache;
}

Hash128 iblCacheKey(const Image& equirect, const IblSettings& settings) {
    ContentHasher hasher;
    hasher.add("pbrview IBL cache");
    hasher.addValue(kFormatVersion);
    hasher.add(PBR_IBL_BAKE_SOURCES_HASH);
    hasher.add(glString(GL_VENDOR));
    hasher.add(glString(GL_RENDERER));
    hasher.add(glString(GL_VERSION));
    for (const fs::path& shader : IblBaker::shaderFiles()) hashFile(hasher, shader);
    // Field by field (no struct padding in the key).
    const int ints[] = {settings.cubeSize,
                        settings.prefilterSize,
                        settings.prefilterLevels,
                        settings.prefilterGridSize,
                        settings.exactSourceSize,
                        settings.tailSourceSize,
                        settings.irradianceSize,
                        settings.irradianceSourceSize,
                        settings.hierarchicalTail ? 1 : 0,
                        settings.hierarchicalIrradiance ? 1 : 0};
    hasher.add(ints, sizeof ints);
    const float floats[] = {settings.prefilterExactRoughness, settings.prefilterTailRoughness,
                            settings.tailRefineMargin};
    // A field added to IblSettings changes its size: it must be added to the key above too, or
    // two different bakes would share an entry.
    static_assert(sizeof(IblSettings) == sizeof ints + sizeof floats,
                  "every IblSettings field must be hashed into the IBL cache key");
    hasher.add(floats, sizeof floats);
    const int size[] = {equirect.width, equirect.height};
    hasher.add(size, sizeof size);
    hasher.add(equirect.pixels.data(), equirect.pixels.size() * sizeof(glm::vec4));
    return hasher.finish();
}

fs::path iblCacheEntryPath(const IblCacheConfig& cache, const Hash128& key) {
    return cache.dir / ("ibl-" + key.hex() + ".bin");
}

std::optional<EnvironmentMaps> loadIblCacheEntry(const IblCacheConfig& cache, const Hash128& key,
                                                 const Image& equirect, const IblSettings& settings,
                                                 bool* rejected) {
    if (rejected) *rejected = false;
    if (!cache.enabled()) return std::nullopt;
    const fs::path file = iblCacheEntryPath(cache, key);
    auto reject = [&](const std::string& why) -> std::optional<EnvironmentMaps> {
        warn(file, why);
        if (rejected) *rejected = true;
        return std::nullopt;
    };
    std::error_code ec;
    const fs::file_status status = fs::symlink_status(file, ec);
    if (!fs::exists(status)) return std::nullopt;  // a miss, not an error
    // Opening a FIFO for reading blocks until a writer comes (POSIX open()), and a device or a
    // link may lead anywhere: only a plain file is read.
    if (!fs::is_regular_file(status)) return reject("is not a regular file");
    if (equirect.pixels.size() !=
        static_cast<size_t>(equirect.width) * static_cast<size_t>(equirect.height))
        return std::nullopt;  // bake() refuses such an image; nothing can be cached for it
    // Everything the header may say follows from the caller's image and settings; the file must
    // say exactly that, and be exactly that long, before a byte of its payload is allocated.
    EnvironmentMaps maps = bakeLayout(equirect.width, equirect.height, settings);
    const size_t expected = payloadBytes(payloadLevels(maps));  // no textures yet: ids 0
    const std::uintmax_t fileBytes = fs::file_size(file, ec);
    if (ec) return reject("cannot be sized (" + ec.message() + ")");
    std::ifstream in(file, std::ios::binary);
    if (!in) return reject("cannot be opened");
    Header header{};
    if (!in.read(reinterpret_cast<char*>(&header), sizeof header))
        return reject("is shorter than its header");
    if (std::memcmp(header.magic, kMagic, sizeof kMagic) != 0)
        return reject("is not a pbrview IBL cache file");
    if (header.version != kFormatVersion)
        return reject("has format version " + std::to_string(header.version) + ", not " +
                      std::to_string(kFormatVersion));
    if (header.headerBytes != sizeof(Header))
        return reject("declares a " + std::to_string(header.headerBytes) + "-byte header, not " +
                      std::to_string(sizeof(Header)));
    if (header.keyHi != key.hi || header.keyLo != key.lo)
        return reject("holds another environment's key");
    if (header.width != maps.width || header.height != maps.height ||
        header.cubeSize != maps.cubeSize || header.prefilterSize != maps.prefilterSize ||
        header.prefilterLevels != maps.prefilterLevels ||
        header.irradianceSize != maps.irradianceSize)
        return reject("has sizes that do not match its environment and settings");
    if (header.payloadBytes != expected)
        return reject("declares " + std::to_string(header.payloadBytes) + " payload bytes, not " +
                      std::to_string(expected));
    if (fileBytes != sizeof(Header) + expected)
        return reject(fileBytes < sizeof(Header) + expected ? "is truncated"
                                                            : "has trailing bytes");

    std::vector<char> payload(expected);
    if (!in.read(payload.data(), static_cast<std::streamsize>(expected)))
        return reject("is truncated");
    if (in.peek() != std::char_traits<char>::eof()) return reject("has trailing bytes");
    ContentHasher check;
    check.add(payload.data(), payload.size());
    Hash128 sum = check.finish();
    if (sum.hi != header.payloadHashHi || sum.lo != header.payloadHashLo)
        return reject("is corrupt (checksum mismatch)");

    allocateEnvironmentTextures(maps);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTextureSubImage2D(maps.equirect.id(), 0, 0, 0, equirect.width, equirect.height, GL_RGBA,
                        GL_FLOAT, equirect.pixels.data());
    size_t offset = 0;
    for (const Level& level : payloadLevels(maps)) {
        const char* data = payload.data() + offset;
        if (level.depth == 1)
            glTextureSubImage2D(level.texture, level.level, 0, 0, level.width, level.height,
                                GL_RGBA, level.type, data);
        else  // the six faces of a cube level as layers (GL 4.5 section 8.6)
            glTextureSubImage3D(level.texture, level.level, 0, 0, 0, level.width, level.height, 6,
                                GL_RGBA, level.type, data);
        offset += level.bytes();
    }
    // As bake() leaves it (the renderer also enables it per draw).
    glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    // The entry's time is its last use, which eviction goes by.
    std::error_code ignored;
    fs::last_write_time(file, fs::file_time_type::clock::now(), ignored);
    return maps;
}

void storeIblCacheEntry(const IblCacheConfig& cache, const Hash128& key,
                        const EnvironmentMaps& maps) {
    if (!cache.enabled()) return;
    const fs::path file = iblCacheEntryPath(cache, key);
    std::vector<Level> levels = payloadLevels(maps);
    std::vector<char> payload(payloadBytes(levels));
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    size_t offset = 0;
    for (const Level& level : levels) {
        glGetTextureImage(level.texture, level.level, GL_RGBA, level.type,
                          static_cast<GLsizei>(level.bytes()), payload.data() + offset);
        offset += level.bytes();
    }
    Header header{};
    std::memcpy(header.magic, kMagic, sizeof kMagic);
    header.version = kFormatVersion;
    header.headerBytes = sizeof(Header);
    header.keyHi = key.hi;
    header.keyLo = key.lo;
    header.width = maps.width;
    header.height = maps.height;
    header.cubeSize = maps.cubeSize;
    header.prefilterSize = maps.prefilterSize;
    header.prefilterLevels = maps.prefilterLevels;
    header.irradianceSize = maps.irradianceSize;
    header.payloadBytes = payload.size();
    ContentHasher sum;
    sum.add(payload.data(), payload.size());
    Hash128 hash = sum.finish();
    header.payloadHashHi = hash.hi;
    header.payloadHashLo = hash.lo;

    std::error_code ec;
    fs::create_directories(cache.dir, ec);
    // Through a temporary sibling and a rename: a reader sees the old entry, the new one or
    // none, and two processes storing the same key never share a file.
    try {
        detail::atomicWrite(file, [&](const fs::path& temp) {
            std::ofstream out(temp, std::ios::binary | std::ios::trunc);
            out.write(reinterpret_cast<const char*>(&header), sizeof header);
            out.write(payload.data(), static_cast<std::streamsize>(payload.size()));
            out.close();
            if (!out) throw Error("the write failed (disk full or not writable?)");
        });
    } catch (const Error& e) {
        std::fprintf(stderr, "pbrview: warning: IBL cache entry not stored: %s\n", e.what());
        return;
    }
    evict(cache);
}

EnvironmentMaps bakeThroughCache(const IblCacheConfig& cache,
                                 const std::function<const IblBaker&()>& baker,
                                 const Image& equirect, const IblSettings& settings,
                                 CacheOutcome* outcome) {
    if (!cache.enabled()) {
        if (outcome) *outcome = CacheOutcome::Off;
        return baker().bake(equirect, settings);
    }
    Hash128 key = iblCacheKey(equirect, settings);
    bool rejected = false;
    if (std::optional<EnvironmentMaps> hit =
            loadIblCacheEntry(cache, key, equirect, settings, &rejected)) {
        if (outcome) *outcome = CacheOutcome::Hit;
        return std::move(*hit);
    }
    if (outcome) *outcome = rejected ? CacheOutcome::Rejected : CacheOutcome::Miss;
    EnvironmentMaps maps = baker().bake(equirect, settings);
    storeIblCacheEntry(cache, key, maps);
    return maps;
}

}  // namespace pbr::ibl
