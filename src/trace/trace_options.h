// trace_options.h — the knobs of the path tracer (the `pbrview trace` flags map onto these).
#pragma once

#include <cstdint>

namespace pbr::trace {

// How light from the environment is gathered at each path vertex. Mis is the renderer; the
// other two exist so that tests can check that all three converge to the same image.
enum class Strategy {
    Mis,       // environment sampling + BSDF sampling, power heuristic (Veach 1997, sec. 9.2.4)
    BsdfOnly,  // the environment only where BSDF-sampled rays escape
    LightOnly  // the environment only through next-event estimation (primary rays aside)
};

struct TraceOptions {
    int spp = 256;
    uint64_t seed = 0;
    int threads = 0;  // 0 = all hardware threads
    // Scattering events per path: 1 = direct lighting only. Russian roulette already keeps the
    // expected path length finite; the cap only truncates light that a near-smooth dielectric
    // traps by total internal reflection (GGX at alpha 1e-3 tilts some internal rays past the
    // critical angle), which costs nothing on opaque scenes. Clear glass sphere furnace
    // (32x32, 1024 spp), mean loss over the silhouette pixels: 4.3e-3 at depth 16, 2.1e-3 at 64,
    // 2.9e-4 at 1024, 6e-5 (within its 7e-5 error) at 4096.
    int maxDepth = 1024;
    double timeLimitSeconds = 0.0;  // > 0: stop after the first sample pass past the limit
    bool progress = false;          // progress bar on stderr
    Strategy strategy = Strategy::Mis;
};

// Russian roulette starts after this many bounces (pbrt-v4 uses 1; 3 keeps the low-order
// bounces, where most of the image is, free of its noise).
constexpr int kRussianRouletteDepth = 3;

}  // namespace pbr::trace
