// The one generator behind every random placement. The algorithm is fixed
// (mt19937_64 plus our own mapping to ranges, not std::uniform_*_distribution, whose
// output differs between standard libraries), so a scene and a seed give the same
// numbers on every platform. It is always passed in explicitly; there is no global one.
#pragma once

#include <cstdint>
#include <random>

namespace eulerlab {

// SplitMix64 finaliser: derives independent stream seeds from one scene seed.
inline std::uint64_t splitmix64(std::uint64_t z) {
    z += 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

class Rng {
public:
    explicit Rng(std::uint64_t seed) : engine_(seed) {}

    // Uniform integer in [lo, hi], both inclusive, without modulo bias (rejection).
    std::int64_t uniform_int(std::int64_t lo, std::int64_t hi) {
        const std::uint64_t span = static_cast<std::uint64_t>(hi - lo) + 1u;
        if (span == 0) return lo + static_cast<std::int64_t>(engine_());  // full 64-bit range
        const std::uint64_t limit = (UINT64_MAX / span) * span;
        std::uint64_t u;
        do { u = engine_(); } while (u >= limit);
        return lo + static_cast<std::int64_t>(u % span);
    }

    // Uniform real in [lo, hi): 53 random bits scaled.
    double uniform_real(double lo, double hi) {
        const double u = static_cast<double>(engine_() >> 11) * 0x1p-53;
        return lo + (hi - lo) * u;
    }

private:
    std::mt19937_64 engine_;
};

// Stream identifiers, so that adding particles never moves the obstacles.
enum class RngStream : std::uint64_t { obstacles = 1, particles = 2, study = 3 };

inline Rng make_rng(std::uint64_t scene_seed, RngStream stream) {
    return Rng(splitmix64(scene_seed ^ (static_cast<std::uint64_t>(stream) * 0xd1b54a32d192ed03ULL)));
}

}  // namespace eulerlab
