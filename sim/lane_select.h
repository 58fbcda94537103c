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

}  // namespace eulerlab
