// Broadphase of the discrete obstacle test: a uniform grid over the static obstacles,
// built once per world (obstacles never move), so that a particle tests only the
// obstacles listed in its own cell instead of all of them.
//
// Why the result has the same bits as the all-pairs loop: a cell lists every obstacle
// whose contact shell (R + r_max + max(tol, 0), widened by a rounding margin) reaches
// into the cell, in ascending obstacle order. An obstacle not listed is farther from
// the particle than its shell, so the exact test (the same float expressions as the
// all-pairs loop) would fail for it; the listed ones are tested in the all-pairs order.
// A contact moves the particle (p -= n·s), possibly into another cell: the test then
// goes on in the new cell's list from the first obstacle after the one just met, which
// is what the all-pairs loop does from the new position. A particle outside the grid's
// box meets no obstacle at all (the bounding-box early-out).
//
// The cell of a position is computed in double from the float or double position, so
// that no rounding of the cell coordinate can put a particle in a cell its shell test
// did not account for beyond the margin.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "sim/isa.h"
#include "sim/line_allocator.h"
#include "sim/plan.h"

namespace eulerlab {

// Each cell's obstacle ids, and its obstacles' centres, radii and tolerances in blocks of
// lanes (one copy per distinct list), so that a particle's candidates are contiguous in
// memory; the walk reads the rest from the plan's obstacle arrays by id.
template <class T>
struct ObstacleGrid {
    double x0 = 0.0, y0 = 0.0;       // m: lower-left corner of cell (0, 0)
    double inv_cell = 0.0;           // 1/m
    double cell = 0.0;               // m: 1.0 / inv_cell, formed once (grid_candidates)
    T box_x0 = T(0), box_y0 = T(0), box_x1 = T(0), box_y1 = T(0);  // m: the grid's box
    std::int32_t nx = 0, ny = 0;     // cells along x and y (0: no obstacles)
    std::vector<std::uint32_t> start;   // nx·ny + 2 offsets into the entries (the last cell empty)
    std::vector<std::uint32_t> id;      // per entry: the obstacle's index (ascending per cell)
    // The same lists in blocks of 4 lanes, for the branch-free first look of every
    // particle at its whole cell: a block is 4 centre x, 4 centre y, 4 radii and 4
    // tolerances (one 64-byte line in float), a list's last block padded with entries no
    // test can pass (centre at +inf). A listed cell c of n entries is the ceil(n / 4)
    // blocks from block_first[c] (cells with the same list share them).
    static constexpr std::size_t block_lanes = 4;
    std::vector<std::uint32_t> block_first;  // per cell
    // 4·block_lanes values per block, each block at the start of a cache line (a float
    // block is one line; at std::allocator's 16-byte alignment it straddled two, and the
    // lane pass loaded both).
    std::vector<T, LineAllocator<T>> blocks;
    const T* block(std::uint32_t b) const { return blocks.data() + std::size_t(b) * 4 * block_lanes; }
    std::vector<unsigned char> listed;  // per cell (and the empty one, 0): 1 if its list holds an obstacle
    bool empty() const { return nx == 0; }
};

// Grid over plan.obstacles for particles of radius at most the plan's largest.
template <class T>
ObstacleGrid<T> build_obstacle_grid(const Plan<T>& plan);

// The cell coordinates (ix, iy) of (x, y); false outside the grid (also for a non-finite
// position), and then ix and iy are not set.
template <class T>
inline bool grid_cell_xy(const ObstacleGrid<T>& g, T x, T y, std::int64_t& ix, std::int64_t& iy) {
    if (!(x >= g.box_x0 && x <= g.box_x1 && y >= g.box_y0 && y <= g.box_y1)) return false;
    // Clamped in double before the conversion, which a NaN or a coordinate beyond the
    // last cell (an infinite box) must never reach.
    double fx = (double(x) - g.x0) * g.inv_cell, fy = (double(y) - g.y0) * g.inv_cell;
    fx = fx > 0.0 ? fx : 0.0;
    fy = fy > 0.0 ? fy : 0.0;
    fx = fx < double(g.nx - 1) ? fx : double(g.nx - 1);
    fy = fy < double(g.ny - 1) ? fy : double(g.ny - 1);
    ix = static_cast<std::int64_t>(fx);
    iy = static_cast<std::int64_t>(fy);
    return true;
}

// The cell of (x, y), or -1 outside the grid (also for a non-finite position).
template <class T>
inline std::int64_t grid_cell(const ObstacleGrid<T>& g, T x, T y) {
    std::int64_t ix, iy;
    return grid_cell_xy(g, x, y, ix, iy) ? iy * g.nx + ix : -1;
}

// The obstacles a search reaching at most `reach` (m) from (x, y) must look at, for the
// swept and split contact searches (their callers prove, each for its own test, that
// what is skipped here is what that test rejects): none when (x, y) lies outside the
// grid's box by more than reach + 1e-12·(|x| + |y|); the ids [list, end) of (x, y)'s cell
// when the disc of radius reach + m around it lies inside the cell (m: the rounding of
// the cell's corners and of the position, 1e-6 of a cell plus 1e-12 of the coordinates);
// else every obstacle (also for a non-finite position or reach, or an empty grid).
struct GridCandidates {
    bool every = true;                        // else the ids in [list, end): none if equal
    const std::uint32_t* list = nullptr;
    const std::uint32_t* end = nullptr;
};

template <class T>
GridCandidates grid_candidates(const ObstacleGrid<T>& g, T px, T py, double reach) {
    const double x = double(px), y = double(py);
    if (g.empty() || !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(reach)) return {};
    const double beyond = reach + 1e-12 * (std::fabs(x) + std::fabs(y));
    if (double(g.box_x0) - x > beyond || x - double(g.box_x1) > beyond || double(g.box_y0) - y > beyond ||
        y - double(g.box_y1) > beyond)
        return {false, nullptr, nullptr};
    // The cell's coordinates as grid_cell forms them, without dividing its index by nx.
    std::int64_t ix, iy;
    if (!grid_cell_xy(g, px, py, ix, iy)) return {};
    const std::int64_t c = iy * g.nx + ix;
    const double cell = g.cell;
    const double rx0 = g.x0 + double(ix) * cell, ry0 = g.y0 + double(iy) * cell;
    const double in = std::min({x - rx0, rx0 + cell - x, y - ry0, ry0 + cell - y});
    const double need = reach + 1e-6 * cell + 1e-12 * (std::fabs(x) + std::fabs(y) + std::fabs(g.x0) + std::fabs(g.y0));
    if (!(in > need)) return {};
    return {false, g.id.data() + g.start[std::size_t(c)], g.id.data() + g.start[std::size_t(c) + 1]};
}

// The grid's box and cell arithmetic as values, for loops that keep them in registers
// (the grid itself is read through a pointer that every char store may alias).
template <class T>
struct GridFrame {
    T box_x0, box_y0, box_x1, box_y1;
    double x0, y0, inv_cell, last_x, last_y;  // last_*: the last cell coordinate (n - 1)
    std::int32_t nx, none;                    // none = nx·ny: the empty cell outside the grid
};

template <class T>
GridFrame<T> grid_frame(const ObstacleGrid<T>& g) {
    return {g.box_x0, g.box_y0, g.box_x1, g.box_y1, g.x0, g.y0, g.inv_cell, double(g.nx - 1), double(g.ny - 1),
            g.nx, g.nx * g.ny};
}

// The cell of (x, y) as grid_cell, without branches, and the empty cell nx·ny (the
// offsets' last, holding no entry) outside the grid. The cell coordinates are clamped to
// [0, n - 1] before the conversion (a NaN to 0), so a 32-bit signed one gives grid_cell's.
template <class T>
EULERLAB_HOT_INLINE inline std::uint32_t frame_cell(const GridFrame<T>& f, T x, T y) {
    const bool in = (x >= f.box_x0) & (x <= f.box_x1) & (y >= f.box_y0) & (y <= f.box_y1);
    double fx = (double(x) - f.x0) * f.inv_cell, fy = (double(y) - f.y0) * f.inv_cell;
    fx = fx > 0.0 ? fx : 0.0;
    fy = fy > 0.0 ? fy : 0.0;
    fx = fx < f.last_x ? fx : f.last_x;
    fy = fy < f.last_y ? fy : f.last_y;
    const std::int32_t c = static_cast<std::int32_t>(fy) * f.nx + static_cast<std::int32_t>(fx);
    return static_cast<std::uint32_t>(in ? c : f.none);
}

// frame_cell over n particles, branch-free (it vectorises), into cell[0, n).
template <class T>
EULERLAB_HOT_INLINE inline void grid_cells_or_none(const ObstacleGrid<T>& g, std::size_t n, const T* __restrict x, const T* __restrict y,
                        std::uint32_t* __restrict cell) {
    const GridFrame<T> f = grid_frame(g);
    for (std::size_t i = 0; i < n; ++i) cell[i] = frame_cell(f, x[i], y[i]);
}

extern template ObstacleGrid<float> build_obstacle_grid(const Plan<float>&);
extern template ObstacleGrid<double> build_obstacle_grid(const Plan<double>&);

}  // namespace eulerlab
