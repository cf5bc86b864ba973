// content_hash.h — a 128-bit non-cryptographic hash of byte strings, the content key and
// checksum of the on-disk IBL cache (ibl_cache.h). Two independent 64-bit lanes, one multiply
// per 8-byte word each, so hashing the decoded 2-8 MB equirect costs about a millisecond; the
// finaliser is SplitMix64's (Steele et al. 2014). It guards against accidents (an edited shader,
// another map, a torn file), not against an adversary.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

namespace pbr::ibl {

struct Hash128 {
    uint64_t hi = 0, lo = 0;
    bool operator==(const Hash128& o) const { return hi == o.hi && lo == o.lo; }
    bool operator!=(const Hash128& o) const { return !(*this == o); }
    std::string hex() const {
        static const char kDigits[] = "0123456789abcdef";
        std::string text(32, '0');
        for (int i = 0; i < 16; ++i) {
            text[static_cast<size_t>(15 - i)] = kDigits[(hi >> (4 * i)) & 15u];
            text[static_cast<size_t>(31 - i)] = kDigits[(lo >> (4 * i)) & 15u];
        }
        return text;
    }
};

class ContentHasher {
  public:
    void add(const void* data, size_t bytes) {
        const auto* p = static_cast<const unsigned char*>(data);
        size_t words = bytes / 8;
        for (size_t i = 0; i < words; ++i) {
            uint64_t w;
            std::memcpy(&w, p + 8 * i, 8);
            mixWord(w);
        }
        // The tail, zero-padded; the length below tells "ab" from "ab\0".
        size_t tail = bytes - 8 * words;
        if (tail) {
            uint64_t w = 0;
            std::memcpy(&w, p + 8 * words, tail);
            mixWord(w);
        }
        length_ += bytes;
        // Separates consecutive add() calls: ("ab", "c") differs from ("a", "bc").
        mixWord(0x9e3779b97f4a7c15ull ^ bytes);
    }
    void add(const std::string& text) { add(text.data(), text.size()); }
    template <typename T>
    void addValue(const T& value) {
        add(&value, sizeof value);
    }
    Hash128 finish() const {
        return {splitMix(a_ ^ length_), splitMix(b_ + 0x632be59bd9b4e019ull * length_)};
    }

  private:
    static uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
    static uint64_t splitMix(uint64_t z) {
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return z ^ (z >> 31);
    }
    // Each step is a bijection of the lane for a fixed word, so two inputs that differ in one
    // word leave different states behind it.
    void mixWord(uint64_t w) {
        a_ = rotl(a_ ^ w, 29) * 0x9e3779b97f4a7c15ull;
        b_ = rotl(b_ + w, 31) * 0xc2b2ae3d27d4eb4full;
    }
    uint64_t a_ = 0x243f6a8885a308d3ull, b_ = 0x13198a2e03707344ull;  // digits of pi
    uint64_t length_ = 0;
};

}  // namespace pbr::ibl
