#include "trace/path_sampler.h"

namespace pbr::trace {

// Built three times, the loader picking one by the CPU as for the tracer's tile loop
// (tracer.cpp): AVX-512 computes 16 samples' points per instruction, AVX2 8, where the
// baseline's SSE2 lacks a 32-bit vector multiply. Integer arithmetic: the same points from each.
// The AVX-512 build halves this function's share of a sphere path's time against AVX2's (3.7%
// -> 2.0%, `perf record` of `pbrview trace --size 128x128 --spp 1024 --threads 1`).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__ELF__)
[[gnu::target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")]]
#endif
void SampleBlock::fill(uint32_t request) {
    const glm::uvec3 seeds = pixel_->request(request);
    // Locals, so that the stores cannot alias the loop's bounds.
    const uint32_t first = first_;
    const int count = count_;
    float* __restrict x = xs_[request];
    float* __restrict y = ys_[request];
    // PathSampler::next2D's chain without its tables (whose reads do not vectorize): the
    // shuffled index, Sobol dimensions 0 and 1 at it, each Owen-scrambled, to float.
    for (int lane = 0; lane < count; ++lane) {
        const uint32_t reversed = sobol::reverseBits(first + uint32_t(lane));
        const uint32_t index = sobol::reverseBits(sobol::laineKarras(reversed, seeds.x));
        const uint32_t dimension1 = sobol::dimension1Unreversed(index);
        x[lane] = sobol::toFloat(sobol::reverseBits(sobol::laineKarras(index, seeds.y)));
        y[lane] = sobol::toFloat(sobol::reverseBits(sobol::laineKarras(dimension1, seeds.z)));
    }
    ready_ |= 1u << request;
}

}  // namespace pbr::trace
