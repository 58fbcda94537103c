// glibc's rand() after srand(seed), reimplemented so that a scene can lay out its
// particles and obstacles exactly as the book's published program does (its
// GetRandomNumber calls rand()). The platform's own rand() is never called: it holds
// hidden global state, and other C libraries use other algorithms.
//
// The algorithm is glibc's default generator (random_r, TYPE_3): an additive lagged
// Fibonacci generator over 34 words of 32 bits, x[k] = x[k-31] + x[k-3] (mod 2^32),
// each output the word shifted right by one bit. srand fills the first 31 words with
// the Lehmer generator x[i] = 16807·x[i-1] mod (2^31 - 1) (Park and Miller's minimal
// standard, computed with Schrage's decomposition so that nothing overflows), starting
// from the seed (0 counts as 1), and then throws away the first 310 outputs.
#pragma once

#include <array>
#include <cstdint>

namespace eulerlab {

class LibcRand {
public:
    explicit LibcRand(std::uint32_t seed) {
        if (seed == 0) seed = 1;
        // The seed goes into a signed 32-bit word, as glibc stores it.
        std::int32_t word = static_cast<std::int32_t>(seed);
        r_[0] = word;
        for (int i = 1; i < degree; ++i) {
            // 16807·word mod (2^31 - 1) by Schrage: 2^31 - 1 = 16807·127773 + 2836.
            const std::int32_t hi = word / 127773;
            const std::int32_t lo = word % 127773;
            word = 16807 * lo - 2836 * hi;
            if (word < 0) word += 2147483647;
            r_[i] = word;
        }
        front_ = separation;
        rear_ = 0;
        for (int i = 0; i < 10 * degree; ++i) next();
    }

    // The next rand(): a value in [0, 2^31 - 1].
    std::int32_t next() {
        // The feedback word is summed in unsigned arithmetic (wrapping mod 2^32).
        const std::uint32_t sum = static_cast<std::uint32_t>(r_[front_]) + static_cast<std::uint32_t>(r_[rear_]);
        r_[front_] = static_cast<std::int32_t>(sum);
        front_ = front_ + 1 == degree ? 0 : front_ + 1;
        rear_ = rear_ + 1 == degree ? 0 : rear_ + 1;
        return static_cast<std::int32_t>(sum >> 1);
    }

    // The listing's GetRandomNumber(min, max): abs(rand()) % (max - min + 1) + min, in int
    // (rand() is never negative, so abs changes nothing; nor do the listing's clamps).
    std::int64_t listing_number(std::int64_t min, std::int64_t max) {
        return static_cast<std::int64_t>(next()) % (max - min + 1) + min;
    }

private:
    static constexpr int degree = 31;      // words of state
    static constexpr int separation = 3;   // lag between the two taps
    std::array<std::int32_t, degree> r_{};
    int front_ = 0, rear_ = 0;
};

}  // namespace eulerlab
