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
    // Scattering events per path: 1 = direct lighting only. 16 leaves < 1e-6 of the energy of a
    // lossless dielectric sphere unaccounted for.
    int maxDepth = 16;
    double timeLimitSeconds = 0.0;  // > 0: stop after the first sample pass past the limit
    bool progress = false;          // progress bar on stderr
    Strategy strategy = Strategy::Mis;
};

// Russian roulette starts after this many bounces (pbrt-v4 uses 1; 3 keeps the low-order
// bounces, where most of the image is, free of its noise).
constexpr int kRussianRouletteDepth = 3;

}  // namespace pbr::trace
