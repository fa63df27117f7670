#pragma once
// SplitMix64 (Steele, Lea & Flood 2014): mixes a seed and an index into a
// well-spread 64-bit seed, so that nearby (seed, index) pairs start unrelated
// random streams (the RANSAC runs, the distractor views).
#include <cstdint>

namespace srs {

[[nodiscard]] constexpr std::uint64_t splitMix64(std::uint64_t x) {
    x += 0x9E3779B97F4A7C15ULL;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
    return x ^ (x >> 31);
}

}  // namespace srs
