// The on-disk IBL cache (src/ibl/ibl_cache.h): a hit is bit-identical to a fresh bake, a damaged
// entry is refused and re-baked, another environment, settings or shader text misses, and the
// folder stays bounded. Every test uses its own temporary folder as the cache, never ~/.cache.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <future>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "core/paths.h"
#include "gl/context.h"
#include "ibl/ibl_cache.h"
#include "image/environment.h"
#include "raster/renderer.h"
#include "temp_dir.h"

namespace pbr::test {
namespace {

namespace fs = std::filesystem;

// Small sizes keep each bake near 50 ms on llvmpipe; the cache does not care about sizes.
ibl::IblSettings smallSettings() {
    ibl::IblSettings s;
    s.cubeSize = 64;
    s.prefilterSize = 32;
    s.prefilterLevels = 4;
    s.exactSourceSize = 16;
    s.tailSourceSize = 16;
    s.irradianceSize = 8;
    s.irradianceSourceSize = 16;
    return s;
}

// The raw texels of every level of `texture` (RGBA of `type`; a cube gives all six faces).
std::vector<char> texels(GLuint texture, GLenum type) {
    std::vector<char> all;
    GLint levels = 0;
    glGetTextureParameteriv(texture, GL_TEXTURE_IMMUTABLE_LEVELS, &levels);
    for (GLint level = 0; level < levels; ++level) {
        GLint w = 0, h = 0, d = 0;
        glGetTextureLevelParameteriv(texture, level, GL_TEXTURE_WIDTH, &w);
        glGetTextureLevelParameteriv(texture, level, GL_TEXTURE_HEIGHT, &h);
        GLint target = 0;
        glGetTextureParameteriv(texture, GL_TEXTURE_TARGET, &target);
        d = target == GL_TEXTURE_CUBE_MAP ? 6 : 1;
        size_t bytes = static_cast<size_t>(w) * h * d * (type == GL_FLOAT ? 16 : 8);
        size_t at = all.size();
        all.resize(at + bytes);
        glGetTextureImage(texture, level, GL_RGBA, type, static_cast<GLsizei>(bytes),
                          all.data() + at);
    }
    return all;
}

// What the renderer samples of a bake.
struct Snapshot {
    std::vector<char> equirect, prefiltered, irradiance;
    bool operator==(const Snapshot& o) const {
        return equirect == o.equirect && prefiltered == o.prefiltered && irradiance == o.irradiance;
    }
};
Snapshot snapshot(const ibl::EnvironmentMaps& maps) {
    return {texels(maps.equirect.id(), GL_FLOAT), texels(maps.prefiltered.id(), GL_HALF_FLOAT),
            texels(maps.irradiance.id(), GL_HALF_FLOAT)};
}

class IblCache : public ::testing::Test {
  protected:
    void SetUp() override {
        context_ = gl::createHeadlessContext(gl::Backend::OSMesa);
        baker_ = std::make_unique<ibl::IblBaker>();
        env_ = loadEnvironment("studio");
        cache_.dir = dir_.path() / "pbrview";
    }
    // bakeThroughCache, counting the bakes it asked for.
    ibl::EnvironmentMaps through(const Image& env, const ibl::IblSettings& settings,
                                 ibl::CacheOutcome& outcome) {
        auto baker = [this]() -> const ibl::IblBaker& {
            ++bakes_;
            return *baker_;
        };
        return ibl::bakeThroughCache(cache_, baker, env, settings, &outcome);
    }
    fs::path entry(const Image& env, const ibl::IblSettings& settings) {
        return ibl::iblCacheEntryPath(cache_, ibl::iblCacheKey(env, settings));
    }

    TempDir dir_;
    std::unique_ptr<gl::Context> context_;
    std::unique_ptr<ibl::IblBaker> baker_;
    Image env_;
    ibl::IblCacheConfig cache_;
    int bakes_ = 0;
};

TEST_F(IblCache, HitIsBitIdenticalToAFreshBakeAndBakesNothing) {
    const ibl::IblSettings settings = smallSettings();
    Snapshot fresh = snapshot(baker_->bake(env_, settings));
    ibl::CacheOutcome outcome{};
    Snapshot missed = snapshot(through(env_, settings, outcome));
    EXPECT_EQ(outcome, ibl::CacheOutcome::Miss);
    EXPECT_EQ(bakes_, 1);
    EXPECT_TRUE(fs::is_regular_file(entry(env_, settings)));
    ibl::EnvironmentMaps hit = through(env_, settings, outcome);
    EXPECT_EQ(outcome, ibl::CacheOutcome::Hit);
    EXPECT_EQ(bakes_, 1) << "a hit must not bake";
    EXPECT_EQ(hit.prefilterLevels, settings.prefilterLevels);
    EXPECT_EQ(hit.prefilterSize, settings.prefilterSize);
    EXPECT_EQ(hit.irradianceSize, settings.irradianceSize);
    EXPECT_TRUE(missed == fresh);
    EXPECT_TRUE(snapshot(hit) == fresh) << "a cache hit must give the baked bits";
    // No temporary file is left beside the entry.
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(cache_.dir))
        names.push_back(e.path().filename().string());
    EXPECT_EQ(names.size(), 1u);
}

TEST_F(IblCache, RenderFromAHitIsBitIdenticalToAFreshOne) {
    Scene scene = defaultScene();
    scene.view.width = 96;
    scene.view.height = 96;
    // The default scene as users see it: its model by name (the built-in sphere is ray-cast).
    auto renderWith = [&](const ibl::IblCacheConfig& cache, ibl::CacheOutcome& outcome) {
        raster::Renderer renderer;
        renderer.setIblCache(cache);
        renderer.setEnvironment(env_);
        outcome = renderer.lastIblCacheOutcome();
        renderer.loadModel(scene.model);
        return renderer.render(scene);
    };
    ibl::CacheOutcome outcome{};
    Image fresh = renderWith(ibl::iblCacheOff(), outcome);
    EXPECT_EQ(outcome, ibl::CacheOutcome::Off);
    renderWith(cache_, outcome);
    EXPECT_EQ(outcome, ibl::CacheOutcome::Miss);
    Image cached = renderWith(cache_, outcome);
    EXPECT_EQ(outcome, ibl::CacheOutcome::Hit);
    ASSERT_EQ(cached.pixels.size(), fresh.pixels.size());
    size_t differ = 0;
    for (size_t i = 0; i < fresh.pixels.size(); ++i) differ += cached.pixels[i] != fresh.pixels[i];
    EXPECT_EQ(differ, 0u);
}

TEST_F(IblCache, DamagedEntriesAreRefusedWithAWarningAndRebaked) {
    const ibl::IblSettings settings = smallSettings();
    Snapshot fresh = snapshot(baker_->bake(env_, settings));
    ibl::CacheOutcome outcome{};
    through(env_, settings, outcome);
    const fs::path file = entry(env_, settings);
    const std::vector<unsigned char> good = readBytes(file);
    ASSERT_GT(good.size(), 1000u);

    struct Damage {
        const char* what;
        std::vector<unsigned char> bytes;
    };
    std::vector<Damage> damages;
    damages.push_back({"empty", {}});
    damages.push_back({"truncated in the header", {good.begin(), good.begin() + 20}});
    damages.push_back({"truncated in the payload", {good.begin(), good.end() - 1000}});
    std::vector<unsigned char> flipped = good;
    flipped[good.size() / 2] ^= 0x10;
    damages.push_back({"one payload bit flipped", flipped});
    std::vector<unsigned char> magic = good;
    magic[0] = 'X';
    damages.push_back({"wrong magic", magic});
    std::vector<unsigned char> version = good;
    version[8] ^= 0x7f;  // Header::version, right after the 8-byte magic
    damages.push_back({"another format version", version});
    std::vector<unsigned char> longer = good;
    longer.push_back(0);
    damages.push_back({"trailing bytes", longer});

    for (const Damage& damage : damages) {
        writeBytes(file, damage.bytes);
        int bakesBefore = bakes_;
        ::testing::internal::CaptureStderr();
        ibl::EnvironmentMaps maps = through(env_, settings, outcome);
        std::string err = ::testing::internal::GetCapturedStderr();
        EXPECT_EQ(outcome, ibl::CacheOutcome::Rejected) << damage.what;
        EXPECT_EQ(bakes_, bakesBefore + 1) << damage.what;
        EXPECT_NE(err.find(file.filename().string()), std::string::npos) << damage.what << err;
        EXPECT_TRUE(snapshot(maps) == fresh) << damage.what;
        // The re-bake replaced the damaged entry.
        EXPECT_EQ(readBytes(file), good) << damage.what;
    }
    // A good entry under another key's name holds the wrong key: refused too.
    ibl::IblSettings other = settings;
    other.prefilterGridSize += 2;
    writeBytes(entry(env_, other), good);
    ::testing::internal::CaptureStderr();
    through(env_, other, outcome);
    std::string err = ::testing::internal::GetCapturedStderr();
    EXPECT_EQ(outcome, ibl::CacheOutcome::Rejected);
    EXPECT_NE(err.find("key"), std::string::npos) << err;
}

TEST_F(IblCache, AnotherEnvironmentSettingOrShaderMisses) {
    const ibl::IblSettings settings = smallSettings();
    const ibl::Hash128 key = ibl::iblCacheKey(env_, settings);
    EXPECT_EQ(ibl::iblCacheKey(env_, settings), key) << "the key must be deterministic";

    Image touched = env_;
    touched.at(17, 33).y = std::nextafter(touched.at(17, 33).y, 1e9f);  // one ulp of one texel
    EXPECT_NE(ibl::iblCacheKey(touched, settings), key);
    ibl::IblSettings grid = settings;
    grid.prefilterGridSize += 1;
    EXPECT_NE(ibl::iblCacheKey(env_, grid), key);
    ibl::IblSettings rough = settings;
    rough.prefilterExactRoughness = std::nextafter(rough.prefilterExactRoughness, 1.0f);
    EXPECT_NE(ibl::iblCacheKey(env_, rough), key);

    ibl::CacheOutcome outcome{};
    through(env_, settings, outcome);
    EXPECT_EQ(outcome, ibl::CacheOutcome::Miss);
    through(touched, settings, outcome);
    EXPECT_EQ(outcome, ibl::CacheOutcome::Miss) << "another map must not hit";
    through(env_, grid, outcome);
    EXPECT_EQ(outcome, ibl::CacheOutcome::Miss) << "other settings must not hit";

    // The shaders' text, includes resolved: a copy of shaders/ with one comment added to a file
    // that prefilter.frag includes gives another key.
    TempDir data;
    fs::copy(shadersDir(), data / "shaders", fs::copy_options::recursive);
    {
        std::ofstream append(data / "shaders" / "shared" / "microfacet.glsl", std::ios::app);
        append << "\n// edited\n";
    }
    const char* old = std::getenv("PBRVIEW_DATA_DIR");
    std::string saved = old ? old : "";
    setenv("PBRVIEW_DATA_DIR", data.path().c_str(), 1);
    ibl::Hash128 edited = ibl::iblCacheKey(env_, settings);
    if (old)
        setenv("PBRVIEW_DATA_DIR", saved.c_str(), 1);
    else
        unsetenv("PBRVIEW_DATA_DIR");
    EXPECT_NE(edited, key) << "an edited shader must miss";
}

TEST_F(IblCache, StaysWithinItsEntryBound) {
    const ibl::IblSettings settings = smallSettings();
    ibl::EnvironmentMaps maps = baker_->bake(env_, settings);
    cache_.maxEntries = 2;
    // Four keys stored one after another; each is then aged, older than every later one, and
    // each store keeps the two newest (by last use).
    std::vector<fs::path> files;
    for (uint64_t k = 0; k < 4; ++k) {
        ibl::Hash128 key{k, 42};
        ibl::storeIblCacheEntry(cache_, key, maps);
        files.push_back(ibl::iblCacheEntryPath(cache_, key));
        fs::last_write_time(files.back(), fs::file_time_type::clock::now() -
                                              std::chrono::hours(10 - static_cast<int>(k)));
    }
    ibl::storeIblCacheEntry(cache_, {7, 42}, maps);
    EXPECT_FALSE(fs::exists(files[0]));
    EXPECT_FALSE(fs::exists(files[1]));
    EXPECT_FALSE(fs::exists(files[2]));
    EXPECT_TRUE(fs::exists(files[3]));
    EXPECT_TRUE(fs::exists(ibl::iblCacheEntryPath(cache_, {7, 42})));

    // And by bytes: a bound below two entries keeps only the newest.
    fs::last_write_time(ibl::iblCacheEntryPath(cache_, {7, 42}),
                        fs::file_time_type::clock::now() - std::chrono::hours(1));
    cache_.maxEntries = 8;
    cache_.maxBytes = fs::file_size(files[3]) + 1;
    ibl::storeIblCacheEntry(cache_, {8, 42}, maps);
    EXPECT_FALSE(fs::exists(files[3]));
    EXPECT_FALSE(fs::exists(ibl::iblCacheEntryPath(cache_, {7, 42})));
    EXPECT_TRUE(fs::exists(ibl::iblCacheEntryPath(cache_, {8, 42})));
}

// Header fields (ibl_cache.cpp's Header): magic[8], version, headerBytes, keyHi, keyLo, then six
// int32 sizes from offset 32 and the uint64 payload size at 56.
constexpr size_t kPrefilterSizeAt = 44, kPrefilterLevelsAt = 48, kIrradianceSizeAt = 52,
                 kPayloadBytesAt = 56;
template <typename T>
void poke(std::vector<unsigned char>& bytes, size_t at, T value) {
    std::memcpy(bytes.data() + at, &value, sizeof value);
}
template <typename T>
T peek(const std::vector<unsigned char>& bytes, size_t at) {
    T value{};
    std::memcpy(&value, bytes.data() + at, sizeof value);
    return value;
}
// RGBA16F bytes of a cube of face `size` with `levels` mips.
uint64_t cubeBytes(int size, int levels) {
    uint64_t total = 0;
    for (int l = 0; l < levels; ++l) total += uint64_t(size >> l) * uint64_t(size >> l) * 6 * 8;
    return total;
}

TEST_F(IblCache, HugeDeclaredSizesAreRefusedBeforeAnyAllocation) {
    const ibl::IblSettings settings = smallSettings();
    ibl::CacheOutcome outcome{};
    through(env_, settings, outcome);
    const fs::path file = entry(env_, settings);
    const std::vector<unsigned char> good = readBytes(file);
    ASSERT_GT(good.size(), 80u);
    ASSERT_EQ(peek<int32_t>(good, kPrefilterSizeAt), settings.prefilterSize);
    ASSERT_EQ(peek<int32_t>(good, kIrradianceSizeAt), settings.irradianceSize);

    // A self-consistent header under the right key that claims 16384^2 cubes: its payload size
    // agrees with its sizes (~30 GB), so only the comparison with what bake() would write, or the
    // file's real length, stops the read from allocating it.
    std::vector<unsigned char> huge = good;
    const uint64_t payload = peek<uint64_t>(good, kPayloadBytesAt) -
                             cubeBytes(settings.prefilterSize, settings.prefilterLevels) -
                             cubeBytes(settings.irradianceSize, 1) + cubeBytes(16384, 15) +
                             cubeBytes(16384, 1);
    ASSERT_GT(payload, uint64_t{28} << 30);  // 30,065,470,112 bytes with smallSettings()
    poke<int32_t>(huge, kPrefilterSizeAt, 16384);
    poke<int32_t>(huge, kPrefilterLevelsAt, 15);
    poke<int32_t>(huge, kIrradianceSizeAt, 16384);
    poke<uint64_t>(huge, kPayloadBytesAt, payload);
    // And one that keeps the right sizes but declares a huge payload.
    std::vector<unsigned char> declared = good;
    poke<uint64_t>(declared, kPayloadBytesAt, payload);

    for (const auto& [what, bytes, message] : {std::tuple{"huge sizes", huge, "sizes"},
                                               std::tuple{"huge payload", declared, "declares"}}) {
        writeBytes(file, bytes);
        ::testing::internal::CaptureStderr();
        ibl::EnvironmentMaps maps = through(env_, settings, outcome);
        std::string err = ::testing::internal::GetCapturedStderr();
        EXPECT_EQ(outcome, ibl::CacheOutcome::Rejected) << what;
        EXPECT_NE(err.find(message), std::string::npos) << what << ": " << err;
        EXPECT_EQ(maps.prefilterSize, settings.prefilterSize) << what;
        EXPECT_EQ(readBytes(file), good) << what << ": the re-bake replaces the entry";
    }
}

TEST_F(IblCache, HeaderSizeMismatchHasItsOwnMessage) {
    const ibl::IblSettings settings = smallSettings();
    ibl::CacheOutcome outcome{};
    through(env_, settings, outcome);
    const fs::path file = entry(env_, settings);
    std::vector<unsigned char> bytes = readBytes(file);
    poke<uint32_t>(bytes, 12, 96);  // Header::headerBytes
    writeBytes(file, bytes);
    ::testing::internal::CaptureStderr();
    through(env_, settings, outcome);
    std::string err = ::testing::internal::GetCapturedStderr();
    EXPECT_EQ(outcome, ibl::CacheOutcome::Rejected);
    EXPECT_NE(err.find("96-byte header"), std::string::npos) << err;
    EXPECT_EQ(err.find("format version"), std::string::npos) << err;
}

TEST_F(IblCache, AFifoAtTheEntryPathIsRefusedWithoutBlocking) {
    const ibl::IblSettings settings = smallSettings();
    const fs::path file = entry(env_, settings);
    fs::create_directories(cache_.dir);
    ASSERT_EQ(::mkfifo(file.c_str(), 0600), 0);
    const ibl::Hash128 key = ibl::iblCacheKey(env_, settings);
    bool rejected = false;
    ::testing::internal::CaptureStderr();
    // On another thread, so that a blocking open fails the test instead of hanging it; a refusal
    // returns before any GL call, so no context is needed there.
    std::future<bool> loaded = std::async(std::launch::async, [&] {
        return ibl::loadIblCacheEntry(cache_, key, env_, settings, &rejected).has_value();
    });
    const bool finished = loaded.wait_for(std::chrono::seconds(10)) == std::future_status::ready;
    if (!finished) {
        // Releases the blocked open (a writer arrives and leaves), then fails.
        int fd = ::open(file.c_str(), O_WRONLY | O_NONBLOCK);
        if (fd >= 0) ::close(fd);
    }
    const bool hit = loaded.get();
    std::string err = ::testing::internal::GetCapturedStderr();
    ASSERT_TRUE(finished) << "opening the FIFO blocked";
    EXPECT_FALSE(hit);
    EXPECT_TRUE(rejected);
    EXPECT_NE(err.find("not a regular file"), std::string::npos) << err;
    // The re-bake's store replaces the FIFO by a real entry.
    ibl::CacheOutcome outcome{};
    ::testing::internal::CaptureStderr();
    through(env_, settings, outcome);
    ::testing::internal::GetCapturedStderr();
    EXPECT_EQ(outcome, ibl::CacheOutcome::Rejected);
    EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(file)));
}

TEST_F(IblCache, EvictionSparesOtherFilesAndDeletesStaleTemporaries) {
    const ibl::IblSettings settings = smallSettings();
    ibl::EnvironmentMaps maps = baker_->bake(env_, settings);
    cache_.maxEntries = 1;
    fs::create_directories(cache_.dir);
    const auto now = fs::file_time_type::clock::now();
    auto make = [&](const std::string& name, std::chrono::hours age) {
        const fs::path path = cache_.dir / name;
        writeBytes(path, std::vector<unsigned char>(100, 7));
        fs::last_write_time(path, now - age);
        return path;
    };
    const std::string hex(32, 'a');
    const fs::path notes = make("ibl-notes.bin", std::chrono::hours(100));
    const fs::path upper = make("ibl-" + std::string(32, 'A') + ".bin", std::chrono::hours(100));
    const fs::path stale = make(".ibl-" + hex + ".bin.tmp-1-0", std::chrono::hours(2));
    const fs::path fresh = make(".ibl-" + hex + ".bin.tmp-2-0", std::chrono::hours(0));
    // A FIFO with an entry's name: not a regular file, so neither sized nor deleted.
    const fs::path fifo = cache_.dir / ("ibl-" + std::string(32, 'b') + ".bin");
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    fs::last_write_time(fifo, now - std::chrono::hours(100));
    const fs::path old = ibl::iblCacheEntryPath(cache_, {1, 42});
    ibl::storeIblCacheEntry(cache_, {1, 42}, maps);
    fs::last_write_time(old, now - std::chrono::hours(50));
    ibl::storeIblCacheEntry(cache_, {2, 42}, maps);

    EXPECT_FALSE(fs::exists(old)) << "the older of two real entries goes (maxEntries 1)";
    EXPECT_TRUE(fs::exists(ibl::iblCacheEntryPath(cache_, {2, 42})));
    EXPECT_TRUE(fs::exists(notes)) << "not an entry's name";
    EXPECT_TRUE(fs::exists(upper)) << "not an entry's name (hex() is lower case)";
    EXPECT_TRUE(fs::exists(fs::symlink_status(fifo))) << "not a regular file";
    EXPECT_FALSE(fs::exists(stale)) << "a temporary file over an hour old is a dead writer's";
    EXPECT_TRUE(fs::exists(fresh)) << "a fresh temporary file may be a live writer's";
}

// iblCacheFromEnvironment: the switch and the folder.
class EnvVar {
  public:
    EnvVar(const char* name, const char* value) : name_(name) {
        const char* old = std::getenv(name);
        had_ = old != nullptr;
        if (old) old_ = old;
        if (value)
            setenv(name, value, 1);
        else
            unsetenv(name);
    }
    ~EnvVar() {
        if (had_)
            setenv(name_, old_.c_str(), 1);
        else
            unsetenv(name_);
    }

  private:
    const char* name_;
    bool had_ = false;
    std::string old_;
};

TEST(IblCacheConfig, FolderAndSwitchComeFromTheEnvironment) {
    EnvVar home("HOME", "/home/someone");
    {
        EnvVar off("PBRVIEW_NO_CACHE", "1");
        EnvVar xdg("XDG_CACHE_HOME", "/var/cache/x");
        EXPECT_FALSE(ibl::iblCacheFromEnvironment().enabled());
    }
    EnvVar on("PBRVIEW_NO_CACHE", "0");
    {
        EnvVar xdg("XDG_CACHE_HOME", "/var/cache/x");
        EXPECT_EQ(ibl::iblCacheFromEnvironment().dir, fs::path("/var/cache/x/pbrview"));
    }
    {
        EnvVar xdg("XDG_CACHE_HOME", "relative/dir");  // invalid by the XDG spec: ignored
        EXPECT_EQ(ibl::iblCacheFromEnvironment().dir, fs::path("/home/someone/.cache/pbrview"));
    }
    {
        EnvVar xdg("XDG_CACHE_HOME", nullptr);
        EXPECT_EQ(ibl::iblCacheFromEnvironment().dir, fs::path("/home/someone/.cache/pbrview"));
        EnvVar noHome("HOME", nullptr);
        EXPECT_FALSE(ibl::iblCacheFromEnvironment().enabled());
    }
}

}  // namespace
}  // namespace pbr::test
