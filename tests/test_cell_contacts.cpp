// The discrete obstacle test's first look at a whole cell (sim/cell_contacts.h): for every
// point and velocity, the first obstacle of the cell's list that responds, found four
// lanes at once, is the one a scalar walk of the list with the book's rule finds, with
// the same separation, normal and normal velocity to the bit, under
// both instruction set paths, for the listing's Normalize and the plain normal, in float
// and double; also in cells of several blocks, at obstacle centres (a zero normal) and
// at rest (v·n = 0, no response).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "sim/cell_contacts.h"
#include "sim/isa.h"
#include "sim/scene_toml.h"

namespace eulerlab {
namespace {

struct IsaGuard {
    Isa saved = active_isa();
    ~IsaGuard() { set_isa(saved); }
};

// A thousand obstacles of radius 2 with the code preset's 1 m tolerance, and a hundred of
// radius 6 among them through a second scene's layout, so that some cells list more than
// four obstacles (several blocks).
template <class T>
Plan<T> crowded_plan(const std::string& scalar, const std::string& count, const std::string& radius) {
    return compile_plan<T>(load_scene_file(std::string(EULERLAB_SCENES_DIR) + "/book-code.toml",
                                           {"run.scalar=\"" + scalar + "\"", "obstacles.count=" + count,
                                            "obstacles.radius=" + radius, "particles.count=10"}));
}

// The walk's rule, written out: an entry responds when its distance test passes and the
// particle approaches along the normal (the listing's Normalize, or d > 0 ? d : 1).
template <class T, bool Listing>
std::uint32_t walk_first_contact(const ObstacleGrid<T>& g, const Obstacles<T>& ob, std::uint32_t c, T x, T y, T r,
                                 T vx, T vy, LaneContact<T>& at) {
    for (std::uint32_t e = g.start[c]; e < g.start[std::size_t(c) + 1]; ++e) {
        const std::uint32_t k = g.id[e];
        const T dx = x - ob.cx[k], dy = y - ob.cy[k];
        const T d = std::sqrt(dx * dx + dy * dy);
        at.sep = d - (r + ob.radius[k]);
        if (!(at.sep <= ob.tolerance[k])) continue;
        at.nx = dx;
        at.ny = dy;
        if constexpr (Listing) {
            listing::normalize(at.nx, at.ny, d);
        } else {
            const T norm = d > T(0) ? d : T(1);
            at.nx = dx / norm;
            at.ny = dy / norm;
        }
        at.vn = vx * at.nx + vy * at.ny;
        if (at.vn < T(0)) return e - g.start[c];
    }
    return g.start[std::size_t(c) + 1] - g.start[c];
}

template <class T>
bool same_bits(T a, T b) {
    return std::memcmp(&a, &b, sizeof(T)) == 0;
}

template <class T, bool Listing>
void expect_lanes_find_the_walks_contact(const Plan<T>& plan, Isa isa) {
    IsaGuard guard;
    if (!set_isa(isa)) GTEST_SKIP() << to_string(isa) << " is not supported here";
    const ObstacleGrid<T> g = build_obstacle_grid(plan);
    const Obstacles<T>& ob = plan.obstacles;
    std::mt19937_64 gen(11);
    std::uniform_real_distribution<double> ux(300.0, 724.0), uy(90.0, 320.0), uv(-30.0, 30.0);
    const T r = plan.props.radius[0];
    std::vector<std::uint32_t> several;  // cells of more than one block
    for (std::uint32_t c = 0; c + 1 < g.start.size(); ++c)
        if (g.start[c + 1] - g.start[c] > ObstacleGrid<T>::block_lanes) several.push_back(c);
    ASSERT_FALSE(several.empty());
    std::uniform_int_distribution<std::size_t> pick(0, several.size() - 1);
    std::uniform_real_distribution<double> in_cell(0.0, 1.0);
    const double cell_size = 1.0 / g.inv_cell;
    long long contacts = 0, later_blocks = 0, centres = 0;
    for (int q = 0; q < 200000; ++q) {
        T x = static_cast<T>(ux(gen)), y = static_cast<T>(uy(gen));
        if (q % 2 == 1) {  // every other point inside a cell of several blocks
            const std::uint32_t c = several[pick(gen)];
            x = static_cast<T>(g.x0 + (double(c % std::uint32_t(g.nx)) + in_cell(gen)) * cell_size);
            y = static_cast<T>(g.y0 + (double(c / std::uint32_t(g.nx)) + in_cell(gen)) * cell_size);
        }
        if (q % 97 == 0) {  // exactly on an obstacle's centre: the normal is zero
            const std::size_t k = std::size_t(q / 97) % ob.size();
            x = ob.cx[k];
            y = ob.cy[k];
        }
        T vx = static_cast<T>(uv(gen)), vy = static_cast<T>(uv(gen));
        if (q % 5 == 0) vx = vy = T(0);  // at rest: v·n = 0 never responds
        const std::int64_t c = grid_cell(g, x, y);
        if (c < 0 || !g.listed[std::size_t(c)]) continue;
        const std::uint32_t cell = std::uint32_t(c);
        LaneContact<T> walked{}, lanes{};
        const std::uint32_t want = walk_first_contact<T, Listing>(g, ob, cell, x, y, r, vx, vy, walked);
        std::uint32_t got = 0;
        with_active_isa([&]() EULERLAB_HOT_INLINE {
            got = cell_first_contact<T, Listing>(g, cell, x, y, r, vx, vy, lanes);
        });
        const std::uint32_t length = g.start[cell + 1] - g.start[cell];
        centres += q % 97 == 0;
        if (want < length) {
            ASSERT_EQ(got, want) << "cell " << cell << " point (" << x << ", " << y << ") velocity (" << vx << ", "
                                 << vy << ")";
            // The values the walk goes on with are the walk's own floats.
            ASSERT_TRUE(same_bits(lanes.sep, walked.sep) && same_bits(lanes.nx, walked.nx) &&
                        same_bits(lanes.ny, walked.ny) && same_bits(lanes.vn, walked.vn))
                << "cell " << cell << " point (" << x << ", " << y << "): lanes " << lanes.sep << " " << lanes.nx
                << " " << lanes.ny << " " << lanes.vn << ", walk " << walked.sep << " " << walked.nx << " "
                << walked.ny << " " << walked.vn;
            ++contacts;
            later_blocks += want >= ObstacleGrid<T>::block_lanes;
        } else {
            ASSERT_GE(got, length) << "cell " << cell << " point (" << x << ", " << y << "): no entry responds";
        }
    }
    // Measured (the grid of 2a3ebd2): 74,006-76,075 contacts, 7,663-11,294 beyond the first
    // block, 2,062 centres.
    EXPECT_GT(contacts, 50000);
    EXPECT_GT(later_blocks, 5000);  // first contacts beyond a cell's first block were checked
    EXPECT_GT(centres, 1000);       // and points with a zero normal (no response)
}

TEST(CellContacts, LanesFindTheWalksContactListing) {
    for (Isa isa : {Isa::baseline, Isa::avx2}) {
        expect_lanes_find_the_walks_contact<float, true>(crowded_plan<float>("listing", "1000", "2"), isa);
        expect_lanes_find_the_walks_contact<float, true>(crowded_plan<float>("listing", "300", "4"), isa);
    }
}

TEST(CellContacts, LanesFindTheWalksContactFloat) {
    for (Isa isa : {Isa::baseline, Isa::avx2}) {
        expect_lanes_find_the_walks_contact<float, false>(crowded_plan<float>("float", "1000", "2"), isa);
        expect_lanes_find_the_walks_contact<float, false>(crowded_plan<float>("float", "300", "4"), isa);
    }
}

TEST(CellContacts, LanesFindTheWalksContactDouble) {
    for (Isa isa : {Isa::baseline, Isa::avx2}) {
        expect_lanes_find_the_walks_contact<double, false>(crowded_plan<double>("double", "1000", "2"), isa);
        expect_lanes_find_the_walks_contact<double, false>(crowded_plan<double>("double", "300", "4"), isa);
    }
}

}  // namespace
}  // namespace eulerlab
