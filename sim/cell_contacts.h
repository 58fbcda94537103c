// The discrete obstacle test's first look at a particle's whole cell, four lanes at once.
//
// The ordered test (contacts.cpp) walks a cell's obstacles in order; an obstacle responds
// when its distance test passes (s = |p - c| - (r + R) <= tol) and the particle
// approaches it (v·n < 0). Until the first obstacle responds, the walk changes nothing:
// not the position, not the velocity (impacts are summed apart and act in the
// integration). So the walk can start at the first obstacle that responds from the
// step's start, and a particle with none skips the walk altogether.
// These functions find that obstacle with the walk's own expressions, lane for lane:
// the same IEEE operations (difference, products, sum, square root, quotients, the
// listing's Normalize as selects), each correctly rounded in a vector lane as in a
// scalar register, and the sums of two terms commute exactly, so a lane's answer is the
// walk's answer for that obstacle, bit for bit. GCC does not vectorise four fixed lanes
// by itself (scalar, a cell costs four square roots and two unpredictable branches per
// obstacle), hence the SSE2 intrinsics, baseline on x86-64; elsewhere a scalar loop.
#pragma once

#include <cstdint>

#include "sim/listing.h"
#include "sim/obstacle_grid.h"

#if defined(__SSE2__)
#include <immintrin.h>
#endif

namespace eulerlab {

// Unit normal from the obstacle's centre to the particle, d its length. A centre exactly
// on the obstacle's centre has no normal: the book's Normalize leaves the zero vector,
// v·n = 0 and nothing responds. The listing's Normalize also zeroes tiny components.
template <class T, bool Listing>
inline void obstacle_normal(T dx, T dy, T d, T& nx, T& ny) {
    nx = dx;
    ny = dy;
    if constexpr (Listing) {
        listing::normalize(nx, ny, d);
    } else {
        const T norm = d > T(0) ? d : T(1);
        nx = dx / norm;
        ny = dy / norm;
    }
}

// What the walk needs of a responding obstacle, as the lanes formed it: the separation,
// the unit normal and the normal velocity (the same floats the walk would form).
template <class T>
struct LaneContact {
    T sep, nx, ny, vn;
};

// The four lanes of a block as a block_contacts call left them.
template <class T>
struct BlockLanes {
    alignas(32) T sep[4], nx[4], ny[4], vn[4];
    LaneContact<T> lane(unsigned j) const { return {sep[j & 3], nx[j & 3], ny[j & 3], vn[j & 3]}; }
};

// Bit j set: lane j of the block responds to a particle at (x, y) of radius r moving with
// (vx, vy). Listing: the normal as the published program's Normalize forms it (float only).
template <class T, bool Listing>
EULERLAB_HOT_INLINE inline int block_contacts(const T* __restrict lane, T x, T y, T r, T vx, T vy,
                                              BlockLanes<T>& out) {
    static_assert(ObstacleGrid<T>::block_lanes == 4);
    static_assert(!Listing || sizeof(T) == 4);
#if defined(__SSE2__)
    if constexpr (sizeof(T) == 4) {
        const __m128 dx = _mm_sub_ps(_mm_set1_ps(x), _mm_loadu_ps(lane));
        const __m128 dy = _mm_sub_ps(_mm_set1_ps(y), _mm_loadu_ps(lane + 4));
        const __m128 d = _mm_sqrt_ps(_mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy)));
        const __m128 sep = _mm_sub_ps(d, _mm_add_ps(_mm_set1_ps(r), _mm_loadu_ps(lane + 8)));
        const __m128 pass = _mm_cmple_ps(sep, _mm_loadu_ps(lane + 12));
        const __m128 one = _mm_set1_ps(1.0f);
        __m128 nx, ny;
        if constexpr (Listing) {
            const __m128 tiny = _mm_set1_ps(listing::tolerance);
            const __m128 small = _mm_cmple_ps(d, tiny);
            const __m128 m = _mm_or_ps(_mm_and_ps(small, one), _mm_andnot_ps(small, d));
            nx = _mm_div_ps(dx, m);
            ny = _mm_div_ps(dy, m);
            const __m128 abs = _mm_castsi128_ps(_mm_set1_epi32(0x7fffffff));
            nx = _mm_andnot_ps(_mm_cmplt_ps(_mm_and_ps(nx, abs), tiny), nx);  // +0 where |n| < tol
            ny = _mm_andnot_ps(_mm_cmplt_ps(_mm_and_ps(ny, abs), tiny), ny);
        } else {
            const __m128 positive = _mm_cmpgt_ps(d, _mm_setzero_ps());
            const __m128 norm = _mm_or_ps(_mm_and_ps(positive, d), _mm_andnot_ps(positive, one));
            nx = _mm_div_ps(dx, norm);
            ny = _mm_div_ps(dy, norm);
        }
        const __m128 vn = _mm_add_ps(_mm_mul_ps(_mm_set1_ps(vx), nx), _mm_mul_ps(_mm_set1_ps(vy), ny));
        _mm_store_ps(out.sep, sep);
        _mm_store_ps(out.nx, nx);
        _mm_store_ps(out.ny, ny);
        _mm_store_ps(out.vn, vn);
        return _mm_movemask_ps(_mm_and_ps(pass, _mm_cmplt_ps(vn, _mm_setzero_ps())));
    } else {
        int bits = 0;
        for (int half = 0; half < 4; half += 2) {
            const __m128d dx = _mm_sub_pd(_mm_set1_pd(x), _mm_loadu_pd(lane + half));
            const __m128d dy = _mm_sub_pd(_mm_set1_pd(y), _mm_loadu_pd(lane + 4 + half));
            const __m128d d = _mm_sqrt_pd(_mm_add_pd(_mm_mul_pd(dx, dx), _mm_mul_pd(dy, dy)));
            const __m128d sep = _mm_sub_pd(d, _mm_add_pd(_mm_set1_pd(r), _mm_loadu_pd(lane + 8 + half)));
            const __m128d pass = _mm_cmple_pd(sep, _mm_loadu_pd(lane + 12 + half));
            const __m128d positive = _mm_cmpgt_pd(d, _mm_setzero_pd());
            const __m128d norm = _mm_or_pd(_mm_and_pd(positive, d), _mm_andnot_pd(positive, _mm_set1_pd(1.0)));
            const __m128d nx = _mm_div_pd(dx, norm), ny = _mm_div_pd(dy, norm);
            const __m128d vn = _mm_add_pd(_mm_mul_pd(_mm_set1_pd(vx), nx), _mm_mul_pd(_mm_set1_pd(vy), ny));
            _mm_store_pd(out.sep + half, sep);
            _mm_store_pd(out.nx + half, nx);
            _mm_store_pd(out.ny + half, ny);
            _mm_store_pd(out.vn + half, vn);
            bits |= _mm_movemask_pd(_mm_and_pd(pass, _mm_cmplt_pd(vn, _mm_setzero_pd()))) << half;
        }
        return bits;
    }
#else
    int bits = 0;
    for (int j = 0; j < 4; ++j) {
        const T dx = x - lane[j], dy = y - lane[4 + j];
        const T d = std::sqrt(dx * dx + dy * dy);
        const T sep = d - (r + lane[8 + j]);
        T nx, ny;
        obstacle_normal<T, Listing>(dx, dy, d, nx, ny);
        const T vn = vx * nx + vy * ny;
        out.sep[j] = sep;
        out.nx[j] = nx;
        out.ny[j] = ny;
        out.vn[j] = vn;
        bits |= int(sep <= lane[12 + j] && vn < T(0)) << j;
    }
    return bits;
#endif
}

// The offset in cell c's list of its first obstacle that responds to the particle, or
// an offset past the list's end (at least its length) when none does; `first` gets that
// obstacle's lanes (anything when none). For listed cells (at least one block). Whether
// the first block responds is left to the arithmetic, not to a branch: it is the one
// question of the pass no predictor can guess; only cells of several blocks, rare where
// obstacles are sparse, loop.
template <class T, bool Listing>
EULERLAB_HOT_INLINE inline std::uint32_t cell_first_contact(const ObstacleGrid<T>& g, std::uint32_t c, T x, T y, T r,
                                                            T vx, T vy, LaneContact<T>& first) {
    constexpr std::uint32_t L = ObstacleGrid<T>::block_lanes;
    const std::uint32_t b0 = g.block_first[c], b1 = b0 + (g.start[std::size_t(c) + 1] - g.start[c] + L - 1) / L;
    std::uint32_t b = b0;
    BlockLanes<T> lanes;
    unsigned bits = unsigned(block_contacts<T, Listing>(g.block(b), x, y, r, vx, vy, lanes));
    if (b1 - b0 > 1) {
        while (bits == 0 && ++b < b1) bits = unsigned(block_contacts<T, Listing>(g.block(b), x, y, r, vx, vy, lanes));
    }
    const unsigned j = unsigned(__builtin_ctz(bits | (1u << L)));
    first = lanes.lane(j);
    return (b - b0) * L + j;
}

}  // namespace eulerlab
