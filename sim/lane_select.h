// A select that stays a select. GCC turns `a[i] = c ? u : a[i]` into a store under a
// branch, and an operation that only one arm needs into work under that branch; without
// masked stores (plain x86-64) such a loop stays scalar. Blending the bits of two values
// formed in every lane keeps the loop branch-free, so it vectorises, and the result is
// exactly one of the two values, bit for bit (also a NaN or a signed zero).
#pragma once

#include <bit>
#include <cstdint>
#include <type_traits>

namespace eulerlab {

template <class T>
inline T lane_select(bool c, T a, T b) {
    using U = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;
    static_assert(sizeof(T) == sizeof(U));
    const U m = U(0) - U(c);
    return std::bit_cast<T>((std::bit_cast<U>(a) & m) | (std::bit_cast<U>(b) & ~m));
}

// The same for a condition that compares values of T itself (a position with an edge, a
// height with the ground). For doubles GCC 12 does not widen such a bool to a 64-bit lane
// mask for the blend above, and the loop stays scalar under SSE2; a plain select of two
// values already formed vectorises there (a compare and a blend), with the same result.
template <class T>
inline T compare_select(bool c, T a, T b) {
    if constexpr (sizeof(T) == 8) return c ? a : b;
    else return lane_select(c, a, b);
}

}  // namespace eulerlab
