#include "sim/obstacle_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <vector>

namespace eulerlab {

namespace {

// The float test s = |p - c| - (r + R) <= tol passes only within R + r + tol of the
// centre up to a few roundings of the coordinates, the length and the difference, each
// at most 2^-24 relative; 1e-4 of the shell radius covers them with a wide margin.
constexpr double shell_margin = 1e-4;

// A grid of more cells than this (per obstacle, and in all) costs more memory than it saves
// in tests; the cell then grows until the grid fits. Per obstacle, measured on the crowded
// 1000-obstacle layout (book-code, 10^4 particles, one thread, blocks shared by equal
// lists): 8 cells 100.9 M particle-steps/s, 16: 103.0-105.2, 32: 103.9-106.6, 64: 103.3.
constexpr double cells_per_obstacle = 32.0;
constexpr double min_cells = 4096.0;
constexpr double max_cells = double(1 << 22);
// Cells per largest shell radius, k. Measured on book-code, 10^4 particles, one thread,
// with the lane pass of sim/cell_contacts.h: k = 2 with at least 1024 cells 166-170 M
// particle-steps/s, k = 3 or 4 with at least 4096 cells 178-182 M (fewer particles sit
// in a cell that a shell only grazes); the crowded 1000-obstacle layout, whose cells the
// per-obstacle budget sets, runs the same with either (87-93 M).
constexpr double cells_per_shell = 4.0;

// Distance from (px, py) to the rectangle [x0, x1] x [y0, y1] (0 inside).
double distance_to_rect(double px, double py, double x0, double y0, double x1, double y1) {
    const double dx = std::max({x0 - px, 0.0, px - x1});
    const double dy = std::max({y0 - py, 0.0, py - y1});
    return std::hypot(dx, dy);
}

template <class T>
T round_down(double v) {
    const T t = static_cast<T>(v);
    return double(t) <= v ? t : std::nextafter(t, -std::numeric_limits<T>::infinity());
}

template <class T>
T round_up(double v) {
    const T t = static_cast<T>(v);
    return double(t) >= v ? t : std::nextafter(t, std::numeric_limits<T>::infinity());
}

// One cell holding every obstacle, with an unbounded box: the all-pairs test, for the
// layouts whose shells a grid cannot bound (a non-finite radius or tolerance).
template <class T>
void single_cell(ObstacleGrid<T>& g, std::size_t m) {
    const T inf = std::numeric_limits<T>::infinity();
    g.nx = g.ny = 1;
    g.x0 = g.y0 = 0.0;
    g.inv_cell = 0.0;
    g.cell = 1.0 / g.inv_cell;
    g.box_x0 = g.box_y0 = -inf;
    g.box_x1 = g.box_y1 = inf;
    g.start = {0, static_cast<std::uint32_t>(m)};
    g.id.resize(m);
    for (std::size_t k = 0; k < m; ++k) g.id[k] = static_cast<std::uint32_t>(k);
}

}  // namespace

template <class T>
ObstacleGrid<T> build_obstacle_grid(const Plan<T>& plan) {
    ObstacleGrid<T> g;
    const Obstacles<T>& ob = plan.obstacles;
    const std::size_t m = ob.size();
    if (m == 0) return g;
    double r_max = 0.0;
    for (T r : plan.props.radius) r_max = std::max(r_max, double(r));
    // Shell of each obstacle: the farthest centre distance at which its test can pass.
    std::vector<double> shell(m);
    double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0, cell = 0.0;
    bool bounded = true;
    for (std::size_t k = 0; k < m; ++k) {
        shell[k] = (double(ob.radius[k]) + r_max + std::max(double(ob.tolerance[k]), 0.0)) * (1.0 + shell_margin);
        bounded = bounded && std::isfinite(shell[k]) && std::isfinite(double(ob.cx[k])) && std::isfinite(double(ob.cy[k]));
        x0 = std::min(x0, double(ob.cx[k]) - shell[k]);
        y0 = std::min(y0, double(ob.cy[k]) - shell[k]);
        x1 = std::max(x1, double(ob.cx[k]) + shell[k]);
        y1 = std::max(y1, double(ob.cy[k]) + shell[k]);
        cell = std::max(cell, shell[k]);
    }
    if (!bounded) {
        single_cell(g, m);
    } else {
        // Cells a fraction of the largest shell wide: a particle in a cell that a shell only
        // grazes pays the cell's lane test for nothing, and smaller cells leave fewer such
        // (a shell then reaches into at most (2k + 1)^2 cells, within the cell budget).
        const double w = x1 - x0, h = y1 - y0;
        const double budget = std::min(max_cells, std::max(min_cells, cells_per_obstacle * double(m)));
        cell = std::max({cell / cells_per_shell, std::sqrt(w * h / budget), w / budget, h / budget, 1e-300});
        g.nx = static_cast<std::int32_t>(std::max(1.0, std::ceil(w / cell)));
        g.ny = static_cast<std::int32_t>(std::max(1.0, std::ceil(h / cell)));
        g.x0 = x0;
        g.y0 = y0;
        g.inv_cell = 1.0 / cell;
        g.cell = 1.0 / g.inv_cell;
        g.box_x0 = round_down<T>(x0);
        g.box_y0 = round_down<T>(y0);
        g.box_x1 = round_up<T>(x0 + double(g.nx) * cell);
        g.box_y1 = round_up<T>(y0 + double(g.ny) * cell);
        // Counting pass, then filling: each cell's list in ascending obstacle order.
        const std::size_t cells = std::size_t(g.nx) * std::size_t(g.ny);
        std::vector<std::vector<std::uint32_t>> lists(cells);
        const double slack = shell_margin * cell;  // the cell coordinate's own rounding
        for (std::size_t k = 0; k < m; ++k) {
            const double cx = double(ob.cx[k]), cy = double(ob.cy[k]), reach = shell[k] + slack;
            const auto lo = [&](double v, double o, std::int32_t n) {
                return std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor((v - o) / cell)), 0, n - 1);
            };
            for (std::int64_t j = lo(cy - reach, y0, g.ny); j <= lo(cy + reach, y0, g.ny); ++j) {
                for (std::int64_t i = lo(cx - reach, x0, g.nx); i <= lo(cx + reach, x0, g.nx); ++i) {
                    const double rx0 = x0 + double(i) * cell, ry0 = y0 + double(j) * cell;
                    if (distance_to_rect(cx, cy, rx0, ry0, rx0 + cell, ry0 + cell) <= reach)
                        lists[std::size_t(j) * std::size_t(g.nx) + std::size_t(i)].push_back(std::uint32_t(k));
                }
            }
        }
        g.start.assign(cells + 1, 0);
        for (std::size_t c = 0; c < cells; ++c) {
            g.start[c + 1] = g.start[c] + static_cast<std::uint32_t>(lists[c].size());
            g.id.insert(g.id.end(), lists[c].begin(), lists[c].end());
        }
    }
    g.start.push_back(g.start.back());  // the empty cell nx·ny: outside the grid
    for (std::size_t c = 0; c + 1 < g.start.size(); ++c) g.listed.push_back(g.start[c + 1] != g.start[c]);
    const std::size_t cells = g.start.size() - 1;
    constexpr std::size_t L = ObstacleGrid<T>::block_lanes;
    // Cells with the same list share its blocks: in the crowded 1000-obstacle layout
    // 8,776 listed cells hold 2,129 different lists (a lone obstacle's cells all list
    // just it), 137 kB of blocks instead of 563 kB, which fit the second level cache.
    g.block_first.assign(cells, 0);
    std::map<std::vector<std::uint32_t>, std::uint32_t> shared;
    for (std::size_t c = 0; c < cells; ++c) {
        const std::vector<std::uint32_t> list(g.id.begin() + g.start[c], g.id.begin() + g.start[c + 1]);
        if (list.empty()) continue;
        const auto [it, added] = shared.emplace(list, static_cast<std::uint32_t>(g.blocks.size() / (4 * L)));
        g.block_first[c] = it->second;
        if (!added) continue;
        for (std::size_t b = 0; b < (list.size() + L - 1) / L; ++b) {
            const std::size_t at = g.blocks.size();
            g.blocks.resize(at + 4 * L);
            T* lane = g.blocks.data() + at;
            for (std::size_t j = 0; j < L; ++j) {
                const std::size_t e = b * L + j;
                const bool real = e < list.size();
                const std::uint32_t k = real ? list[e] : 0;
                lane[j] = real ? ob.cx[k] : std::numeric_limits<T>::infinity();
                lane[L + j] = real ? ob.cy[k] : std::numeric_limits<T>::infinity();
                lane[2 * L + j] = real ? ob.radius[k] : T(0);
                lane[3 * L + j] = real ? ob.tolerance[k] : T(0);
            }
        }
    }
    return g;
}

template ObstacleGrid<float> build_obstacle_grid(const Plan<float>&);
template ObstacleGrid<double> build_obstacle_grid(const Plan<double>&);

}  // namespace eulerlab
