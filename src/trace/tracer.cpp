#include "trace/tracer.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

#include "core/camera.h"
#include "core/error.h"
#include "trace/path_integrator.h"
#include "trace/path_sampler.h"

namespace pbr::trace {

namespace {

// Square tiles keep a worker's rays coherent (BVH nodes stay in cache) and give ~64 work items
// at 128x128, enough to balance two to sixteen threads.
constexpr int kTileSize = 16;

struct FilmContext {
    CameraFrame camera;
    int width, height;
    uint64_t seed;
    Background background;
};

// The tile loop, with the whole path inlined into it (flatten), is compiled twice: for
// x86-64-v3 (AVX2, FMA, BMI2: most x86 CPUs since 2013-2015) and for the baseline x86-64 the
// build targets, and the dynamic loader picks one by the CPU (GCC's target_clones, an ifunc).
// FMA contracts a * b + c into one rounding, so an x86-64-v3 machine's images differ from a
// baseline machine's in the last bits; each machine is still deterministic for a seed whatever
// the thread count. Paths per CPU second against the same code built for the baseline alone
// (README, bench trace): +8-19% on the canonical sphere scene, most of it in the background's
// environment lookups (`pbrview trace` of that scene: -8 to -18% CPU time, ~-3% with a
// transparent background), +1-6% on the shader ball, where Embree's own code is most of a path.
// Functions it does not inline (Embree's, MeshGeometry's out-of-line calls) keep the baseline
// code, so no instruction the CPU lacks can be reached from the other clone.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__ELF__)
#define PBR_TRACE_HAS_CLONES 1
#define PBR_TRACE_KERNEL [[gnu::target_clones("arch=x86-64-v3", "default"), gnu::flatten]]
#else
#define PBR_TRACE_KERNEL
#endif

template <class Geometry>
PBR_TRACE_KERNEL void renderTile(const PathIntegrator<Geometry>& integrator,
                                 const FilmContext& film, int tileX, int tileY, int sampleBegin,
                                 int sampleEnd, glm::dvec3* rgb, double* lum, double* lumSq,
                                 double* coverage) {
    constexpr int kRun = SampleBlock::kMaxSamples;
    const int x0 = tileX * kTileSize, y0 = tileY * kTileSize;
    const int x1 = std::min(x0 + kTileSize, film.width), y1 = std::min(y0 + kTileSize, film.height);
    const CameraFrame camera = film.camera;
    const EnvironmentLight& environment = integrator.environment;
    const bool environmentBackground = film.background.kind != BackgroundKind::Color &&
                                       film.background.kind != BackgroundKind::Transparent;
    for (int y = y0; y < y1; ++y) {
        for (int x = x0; x < x1; ++x) {
            const size_t index = size_t(y) * size_t(film.width) + size_t(x);
            glm::dvec3 sum(0.0);
            double sumLum = 0.0, sumSq = 0.0, covered = 0.0;
            PixelSeeds pixelSeeds(hashSeed(film.seed, index));
            // Runs of up to kRun samples share their QMC points' arithmetic (SampleBlock), and
            // their camera rays are made and cast together, in loops the compiler vectorizes
            // (the sphere's) or as Embree packets (meshes'); then each sample's path, in sample
            // order.
            for (int runBegin = sampleBegin; runBegin < sampleEnd; runBegin += kRun) {
                const int count = std::min(kRun, sampleEnd - runBegin);
                SampleBlock run(pixelSeeds, uint32_t(runBegin), count);
                // Box filter: a uniform position inside the pixel (centre at +0.5), the first
                // point of each sample.
                const SampleBlock::Points jitter = run.points(0);
                // Directions by component, so that the loops vectorize.
                float dx[kRun], dy[kRun], dz[kRun];
                for (int i = 0; i < count; ++i) {
                    const glm::vec3 d =
                        primaryRayDirection(camera, float(x) + jitter.x[i], float(y) + jitter.y[i],
                                            film.width, film.height);
                    dx[i] = d.x;
                    dy[i] = d.y;
                    dz[i] = d.z;
                }
                RayHit hits[kRun];
                bool found[kRun];
                integrator.geometry->intersectCameraRays(camera.eye, dx, dy, dz, count, hits,
                                                         found);
                // The environment background's equirect coordinates, for every sample (a
                // vectorized loop costs less than the scalar mapping of the ones that miss).
                float bu[kRun], bv[kRun];
                auto backgroundUv = [&](auto toMap) {
                    for (int i = 0; i < count; ++i) {
                        const glm::vec2 uv =
                            shading::equirectUvFromDirection(toMap(glm::vec3(dx[i], dy[i], dz[i])));
                        bu[i] = uv.x;
                        bv[i] = uv.y;
                    }
                };
                // One loop per case (EnvironmentLight::toMap's test hoisted out of it).
                if (environmentBackground && environment.rotated)
                    backgroundUv([&](glm::vec3 w) { return environment.worldToMap * w; });
                else if (environmentBackground)
                    backgroundUv([](glm::vec3 w) { return w; });
                for (int i = 0; i < count; ++i) {
                    const Ray ray{camera.eye, glm::vec3(dx[i], dy[i], dz[i])};
                    glm::vec3 L;
                    if (found[i]) {
                        PathSampler sampler(run, i, 1);
                        L = integrator.radiance(ray, hits[i], sampler);
                        covered += 1.0;
                    } else {
                        switch (film.background.kind) {
                            case BackgroundKind::Color:
                                L = film.background.color;
                                break;
                            case BackgroundKind::Transparent:
                                L = glm::vec3(0.0f);
                                break;
                            default:
                                L = environment.map->lookupUv(glm::vec2(bu[i], bv[i]));
                                break;
                        }
                    }
                    // A NaN or infinity would poison the pixel for good; such a sample (a
                    // numerical accident, never seen in the tests) counts as black.
                    if (!std::isfinite(L.x + L.y + L.z)) L = glm::vec3(0.0f);
                    sum += glm::dvec3(L);
                    double l = double(shading::luminance(L));
                    sumLum += l;
                    sumSq += l * l;
                }
            }
            rgb[index] += sum;
            lum[index] += sumLum;
            lumSq[index] += sumSq;
            coverage[index] += covered;
        }
    }
}

}  // namespace

const char* tracerKernelIsa() {
#ifdef PBR_TRACE_HAS_CLONES
    // The same test as the clones' resolver.
    __builtin_cpu_init();
    if (__builtin_cpu_supports("x86-64-v4")) return "x86-64-v3 (QMC points: x86-64-v4)";
    return __builtin_cpu_supports("x86-64-v3") ? "x86-64-v3" : "baseline";
#else
    return "baseline";
#endif
}

int resolveThreadCount(int threads) {
    if (threads > 0) return threads;
    unsigned hw = std::thread::hardware_concurrency();
    return hw > 0 ? int(hw) : 1;
}

ProgressiveTracer::ProgressiveTracer(TraceOptions options) : options_(options) {}
ProgressiveTracer::~ProgressiveTracer() = default;

void ProgressiveTracer::reset(const Scene& scene, std::shared_ptr<const EnvironmentMap> environment,
                              std::shared_ptr<const TraceGeometry> geometry) {
    if (!environment) throw Error("trace: no environment");
    if (!geometry || (!geometry->sphere && !geometry->mesh)) throw Error("trace: no geometry");
    if (scene.view.width < 1 || scene.view.height < 1 || scene.view.width > kMaxImageSide ||
        scene.view.height > kMaxImageSide)
        throw Error("trace: image size out of range");
    scene_ = scene;
    environment_ = std::move(environment);
    geometry_ = std::move(geometry);
    film_.assign(size_t(scene.view.width) * size_t(scene.view.height), Pixel{});
    samples_ = 0;
}

void ProgressiveTracer::addSamples(int samplesPerPixel) {
    if (!environment_ || !geometry_) throw Error("trace: addSamples before reset");
    if (samplesPerPixel <= 0) return;
    renderRows(samples_, samples_ + samplesPerPixel);
    samples_ += samplesPerPixel;
}

void ProgressiveTracer::renderRows(int sampleBegin, int sampleEnd) {
    const int width = scene_.view.width, height = scene_.view.height;
    FilmContext film{cameraFrame(scene_.camera, width, height), width, height, options_.seed,
                     scene_.view.background};
    EnvironmentLight light{environment_.get(), glm::radians(scene_.environmentRotationDeg)};
    shading::BsdfParams bsdf = shading::makeBsdfParams(scene_.material, scene_.energyCompensation);
    const int maxDepth = std::max(options_.maxDepth, 1);
    PathIntegrator<SphereGeometry> sphere{geometry_->sphere.get(), light, bsdf, maxDepth,
                                          options_.strategy};
    PathIntegrator<MeshGeometry> mesh{geometry_->mesh.get(), light, bsdf, maxDepth,
                                      options_.strategy};

    // The pass's sums go to separate arrays that are added to the film afterwards in pixel
    // order: the result does not depend on which thread rendered which tile.
    const size_t n = film_.size();
    std::vector<glm::dvec3> rgb(n, glm::dvec3(0.0));
    std::vector<double> lum(n, 0.0), lumSq(n, 0.0), coverage(n, 0.0);
    const int tilesX = (width + kTileSize - 1) / kTileSize;
    const int tilesY = (height + kTileSize - 1) / kTileSize;
    const int tileCount = tilesX * tilesY;
    std::atomic<int> next{0};
    auto worker = [&]() {
        for (int tile = next.fetch_add(1); tile < tileCount; tile = next.fetch_add(1)) {
            int tx = tile % tilesX, ty = tile / tilesX;
            if (geometry_->sphere)
                renderTile(sphere, film, tx, ty, sampleBegin, sampleEnd, rgb.data(), lum.data(),
                           lumSq.data(), coverage.data());
            else
                renderTile(mesh, film, tx, ty, sampleBegin, sampleEnd, rgb.data(), lum.data(),
                           lumSq.data(), coverage.data());
        }
    };
    const int threads = std::min(resolveThreadCount(options_.threads), tileCount);
    std::vector<std::thread> pool;
    for (int i = 1; i < threads; ++i) pool.emplace_back(worker);
    worker();
    for (std::thread& t : pool) t.join();
    for (size_t i = 0; i < n; ++i) {
        for (int c = 0; c < 3; ++c) film_[i].rgb[c] += rgb[i][c];
        film_[i].luminance += lum[i];
        film_[i].luminanceSquared += lumSq[i];
        film_[i].coverage += coverage[i];
    }
}

Image ProgressiveTracer::image() const {
    Image out(scene_.view.width, scene_.view.height);
    if (samples_ == 0) return out;
    const double inv = 1.0 / double(samples_);
    for (size_t i = 0; i < film_.size(); ++i)
        out.pixels[i] = glm::vec4(float(film_[i].rgb[0] * inv), float(film_[i].rgb[1] * inv),
                                  float(film_[i].rgb[2] * inv), float(film_[i].coverage * inv));
    return out;
}

std::vector<float> ProgressiveTracer::luminanceVariance() const {
    std::vector<float> variance(film_.size(), 0.0f);
    if (samples_ < 2) return variance;
    const double n = double(samples_);
    for (size_t i = 0; i < film_.size(); ++i) {
        double mean = film_[i].luminance / n;
        double v = (film_[i].luminanceSquared - n * mean * mean) / (n - 1.0);
        variance[i] = float(std::max(v, 0.0));
    }
    return variance;
}

}  // namespace pbr::trace
