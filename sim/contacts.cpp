#include "sim/contacts.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <type_traits>

#include "sim/cell_contacts.h"
#include "sim/forces.h"
#include "sim/ground_lane.h"
#include "sim/isa.h"
#include "sim/lane_select.h"

namespace eulerlab {

namespace {

// The one-step impact force in the plan's arithmetic (sim/forces.h).
template <class T>
T impact_force(const World<T>& w, T impulse, T h, double h_wide) {
    if constexpr (std::is_same_v<T, float>) {
        if (w.plan->listing) return one_step_impact_force<true>(impulse, h, h_wide);
    }
    return one_step_impact_force<false>(impulse, h, h_wide);
}

template <class T>
void note_contact(World<T>& w, std::size_t i, EventKind kind, int target, T nx, T ny, T vn) {
    if (w.record_events) w.pending.push_back({i, kind, target, nx, ny, vn});
}

// Ground plane y = G with normal +y. The book writes the impulse as -(v·n)(e+1)m,
// the infinite-mass case of the general law.
template <class T, ResponseMode R>
void ground_contacts(World<T>& w, T h, double h_wide, bool book_quirks) {
    const GroundEffect<T>& g = *w.plan->ground;
    const Properties<T>& pr = w.plan->props;
    State<T>& s = w.state;
    StepScratch<T>& sc = w.scratch;
    const std::size_t n = s.size();
    for (std::size_t i = 0; i < n; ++i) {
        const T contact_y = g.y + pr.radius[i];
        if (!(s.y[i] <= contact_y)) continue;
        const T vn = s.vx[i] * T(0) + s.vy[i];  // v·n with n = (0, 1), as the listing forms it
        if (!(vn < T(0))) continue;
        const T J = -vn * (g.restitution + T(1)) * pr.mass[i];
        if constexpr (R == ResponseMode::force) sc.iy[i] += impact_force(w, J, h, h_wide);
        else sc.iy[i] += J;
        sc.hit[i] = 1;
        s.y[i] = contact_y;
        if (book_quirks) {
            // The listing then "interpolates" x between the previous and the current
            // position at the snapped y. But y is already snapped, so numerator and
            // denominator are the same number: the ratio is 1 and x only picks up the
            // rounding of (x - px) + px. A particle whose previous y was exactly on the
            // contact line makes the listing divide 0 by 0; we take the ratio as 1 there.
            const T num = contact_y - w.py[i];
            const T den = s.y[i] - w.py[i];
            const T ratio = den != T(0) ? num / den : T(1);
            s.x[i] = ratio * (s.x[i] - w.px[i]) + w.px[i];
        }
        note_contact(w, i, EventKind::ground, -1, T(0), T(1), vn);
    }
}

// The ground stage when no events are recorded, branch-free so that it vectorises
// (sim/ground_lane.h): it also starts the step's impact sums (ix = 0, iy = the ground's
// force or 0, hit). Compiled for each instruction set path (sim/isa.h).
template <class T, ResponseMode R, bool Quirks, bool Listing>
EULERLAB_HOT_INLINE inline void ground_kernel(std::size_t n, T ground_y, T restitution, T h, double h_wide,
                                              const T* __restrict radius, const T* __restrict mass,
                                              const T* __restrict px, const T* __restrict py, T* __restrict x,
                                              T* __restrict y, const T* __restrict vx, const T* __restrict vy,
                                              T* __restrict ix, T* __restrict iy, unsigned char* __restrict hit) {
    for (std::size_t i = 0; i < n; ++i) {
        T xi = x[i], yi = y[i], impact_y;
        bool on;
        ground_lane<T, R, Quirks, Listing>(ground_y, restitution, h, h_wide, radius[i], mass[i], px[i], py[i], vx[i],
                                           vy[i], xi, yi, impact_y, on);
        ix[i] = T(0);
        iy[i] = impact_y;
        hit[i] = on;
        if constexpr (Quirks) x[i] = xi;
        y[i] = yi;
    }
}

template <class T, ResponseMode R>
void ground_pass(World<T>& w, T h, double h_wide, bool book_quirks) {
    const GroundEffect<T>& g = *w.plan->ground;
    const Properties<T>& pr = w.plan->props;
    State<T>& s = w.state;
    StepScratch<T>& sc = w.scratch;
    const auto run = [&](auto quirks, auto listing) {
        with_active_isa([&]() EULERLAB_HOT_INLINE {
            ground_kernel<T, R, decltype(quirks)::value, decltype(listing)::value>(
                s.size(), g.y, g.restitution, h, h_wide, pr.radius.data(), pr.mass.data(), w.px.data(), w.py.data(),
                s.x.data(), s.y.data(), s.vx.data(), s.vy.data(), sc.ix.data(), sc.iy.data(), sc.hit.data());
        });
    };
    const bool listing = std::is_same_v<T, float> && w.plan->listing.has_value();
    if (book_quirks && listing) run(std::true_type{}, std::true_type{});
    else if (book_quirks) run(std::true_type{}, std::false_type{});
    else if (listing) run(std::false_type{}, std::true_type{});
    else run(std::false_type{}, std::false_type{});
}

// What the obstacle walks read and write, taken from the world once per step as plain
// pointers and values: a walk's store to a hit flag (unsigned char, which may alias
// anything) would otherwise make the compiler load each array's address again through
// the world, the plan and the grid.
template <class T>
struct WalkView {
    const T *radius, *inv_mass, *vx, *vy;
    T *x, *y, *ix, *iy;
    unsigned char* hit;
    const T *cx, *cy, *obstacle_radius, *tolerance, *restitution, *obstacle_inv_mass;
    const std::uint32_t *start, *id;  // the grid's lists
    GridFrame<T> frame;
    bool record;
};

template <class T>
WalkView<T> walk_view(World<T>& w) {
    const Properties<T>& pr = w.plan->props;
    const Obstacles<T>& ob = w.plan->obstacles;
    const ObstacleGrid<T>& g = *w.grid;
    return {pr.radius.data(), pr.inv_mass.data(), w.state.vx.data(), w.state.vy.data(), w.state.x.data(),
            w.state.y.data(), w.scratch.ix.data(), w.scratch.iy.data(), w.scratch.hit.data(), ob.cx.data(),
            ob.cy.data(), ob.radius.data(), ob.tolerance.data(), ob.restitution.data(), ob.inv_mass.data(),
            g.start.data(), g.id.data(), grid_frame(g), w.record_events};
}

// The first entry of cell c whose obstacle comes after obstacle k (the lists ascend).
template <class T>
std::uint32_t entry_after(const WalkView<T>& v, std::uint32_t c, std::uint32_t k) {
    const std::uint32_t* b = v.id + v.start[c];
    const std::uint32_t* e = v.id + v.start[std::size_t(c) + 1];
    return static_cast<std::uint32_t>(std::upper_bound(b, e, k) - v.id);
}

// Particle i against the obstacles of its cell c, in obstacle order, with the all-pairs
// loop's expressions: the same contacts, the same bits (sim/obstacle_grid.h). The walk
// starts at entry e, the cell's first that responds, with the separation, normal and
// normal velocity its lanes formed (sim/cell_contacts.h): the floats formed here. The
// particle's position and impact sums stay in registers for the walk and are stored at
// its end: the same float operations in the same order.
template <class T, ResponseMode R, bool Listing>
EULERLAB_HOT_INLINE inline void obstacle_contacts_of(World<T>& w, const WalkView<T>& v, std::size_t i, std::uint32_t c, std::uint32_t e,
                          LaneContact<T> at, T h, double h_wide) {
    const T r = v.radius[i], inv_m = v.inv_mass[i], vx = v.vx[i], vy = v.vy[i];
    T x = v.x[i], y = v.y[i], ix = v.ix[i], iy = v.iy[i];
    std::uint32_t end = v.start[std::size_t(c) + 1];
    while (true) {
        // Entry e responds: sep <= tol and v·n < 0. Its obstacle's values are read from
        // the obstacles' own arrays (a few kB, in the first level cache), not from the
        // entry's copies, a cache line for each spread over the whole grid.
        const std::uint32_t k = v.id[e];
        const T J = contact_impulse(at.vn, v.restitution[k], inv_m, v.obstacle_inv_mass[k]);
        if constexpr (R == ResponseMode::force) {
            const T f = one_step_impact_force<Listing>(J, h, h_wide);
            ix += at.nx * f;
            iy += at.ny * f;
        } else {
            ix += at.nx * J;
            iy += at.ny * J;
        }
        // Back along the normal by the separation (with the code preset's tolerance
        // a positive s pulls the particle in to touching).
        x -= at.nx * at.sep;
        y -= at.ny * at.sep;
        if (v.record) note_contact(w, i, EventKind::obstacle, static_cast<int>(k), at.nx, at.ny, at.vn);
        // The move may have left the cell: go on after obstacle k in the new one (in the
        // same cell, that is the next entry: a list holds each obstacle once, ascending).
        // Outside the grid the cell is the empty one, whose list ends the walk.
        const std::uint32_t moved = frame_cell(v.frame, x, y);
        if (moved == c) {
            ++e;
        } else {
            c = moved;
            e = entry_after(v, c, k);
            end = v.start[std::size_t(c) + 1];
        }
        // The next entry that responds from the new position.
        for (;; ++e) {
            if (e >= end) {
                v.x[i] = x;
                v.y[i] = y;
                v.ix[i] = ix;
                v.iy[i] = iy;
                v.hit[i] = 1;
                return;
            }
            const std::uint32_t j = v.id[e];
            const T reach = r + v.obstacle_radius[j];
            const T dx = x - v.cx[j], dy = y - v.cy[j];
            const T d = std::sqrt(dx * dx + dy * dy);
            at.sep = d - reach;
            if (!(at.sep <= v.tolerance[j])) continue;
            obstacle_normal<T, Listing>(dx, dy, d, at.nx, at.ny);
            at.vn = vx * at.nx + vy * at.ny;
            if (at.vn < T(0)) break;
        }
    }
}

// Whether any of n positions is in the grid's box, branch-free (it vectorises).
template <class T>
EULERLAB_HOT_INLINE inline bool any_in_box(const ObstacleGrid<T>& g, std::size_t n, const T* __restrict x, const T* __restrict y) {
    const T x0 = g.box_x0, y0 = g.box_y0, x1 = g.box_x1, y1 = g.box_y1;
    unsigned any = 0;
    for (std::size_t i = 0; i < n; ++i) any |= unsigned((x[i] >= x0) & (x[i] <= x1) & (y[i] >= y0) & (y[i] <= y1));
    return any != 0;
}

// Particles looked at together by the box test: falling particles above the obstacles
// cost one vectorised test of their box, not the cell arithmetic in double.
constexpr std::size_t box_chunk = 64;

// Four passes per chunk of particles with any in the grid's box: their cells, found without
// branches (outside the box: the empty cell); the particles in a non-empty cell listed;
// each listed one looks at its whole cell at once for the first obstacle that responds;
// only those with one walk their cell, from that obstacle, so skipping the others and the
// obstacles before it changes no bit. The first three passes are compiled for each
// instruction set path (sim/isa.h).
template <class T, ResponseMode R>
void obstacle_contacts(World<T>& w, T h, double h_wide) {
    const ObstacleGrid<T>& g = *w.grid;
    const State<T>& s = w.state;
    const T* radius = w.plan->props.radius.data();
    const std::size_t n = s.size();
    std::uint32_t* near = w.near.data();
    std::uint32_t* near_cell = w.near_cell.data();  // a chunk's cells at its own offset, then the listed ones'
    const unsigned char* listed = g.listed.data();
    std::size_t count = 0;
    with_active_isa([&]() EULERLAB_HOT_INLINE {
        for (std::size_t i0 = 0; i0 < n; i0 += box_chunk) {
            const std::size_t m = std::min(n - i0, box_chunk);
            if (!any_in_box(g, m, s.x.data() + i0, s.y.data() + i0)) continue;
            grid_cells_or_none(g, m, s.x.data() + i0, s.y.data() + i0, near_cell + i0);
            // In place: the list's end (count) never passes the particle being read (i).
            for (std::size_t i = i0; i < i0 + m; ++i) {
                const std::uint32_t c = near_cell[i];
                near[count] = static_cast<std::uint32_t>(i);
                near_cell[count] = c;
                count += listed[c];
            }
        }
    });
    // For every listed one: the entry its walk would start at (no_entry when none
    // responds: the lane pass has the cell's list length at hand, where a later test of
    // the entry against the list's end would load it again) and that entry's lanes; then
    // the offsets of those an obstacle responds to, in order, in a loop of their own
    // (moved in place in the lane pass, each store's address would wait for the previous
    // particle's answer, and the next particle's loads with it: measured 6-8 % slower on
    // both layouts); then their walks, which read their particle, cell, entry and lanes
    // through that offset instead of each being copied to the front.
    constexpr std::uint32_t no_entry = ~std::uint32_t(0);
    std::uint32_t* near_entry = w.near_entry.data();
    LaneContact<T>* near_contact = w.near_contact.data();
    std::uint32_t* touching = w.touching.data();
    const auto lanes_then_walks = [&](auto listing) {
        constexpr bool Listing = decltype(listing)::value;
        with_active_isa([&]() EULERLAB_HOT_INLINE {
            for (std::size_t q = 0; q < count; ++q) {
                const std::size_t i = near[q];
                const std::uint32_t c = near_cell[q];
                const std::uint32_t f = cell_first_contact<T, Listing>(g, c, s.x[i], s.y[i], radius[i], s.vx[i],
                                                                       s.vy[i], near_contact[q]);
                const std::uint32_t length = g.start[std::size_t(c) + 1] - g.start[c];
                // All ones when none responds, as a mask (GCC made a select a branch).
                near_entry[q] = (g.start[c] + f) | (std::uint32_t(0) - std::uint32_t(f >= length));
            }
        });
        std::size_t walks = 0;
        for (std::size_t q = 0; q < count; ++q) {
            touching[walks] = static_cast<std::uint32_t>(q);
            walks += near_entry[q] != no_entry;
        }
        // The walks too are compiled for each instruction set path: scalar, but AVX's
        // three-operand forms spare the register copies of SSE's two-operand ones
        // (cachegrind: 2.6 M of the crowded layout's 218 M instructions at 10^4 particles).
        const WalkView<T> view = walk_view(w);
        with_active_isa([&]() EULERLAB_HOT_INLINE {
            for (std::size_t t = 0; t < walks; ++t) {
                const std::uint32_t q = touching[t];
                obstacle_contacts_of<T, R, Listing>(w, view, near[q], near_cell[q], near_entry[q], near_contact[q],
                                                    h, h_wide);
            }
        });
    };
    if (std::is_same_v<T, float> && w.plan->listing) lanes_then_walks(std::bool_constant<std::is_same_v<T, float>>{});
    else lanes_then_walks(std::false_type{});
}

template <class T>
T normal_velocity(const State<T>& s, std::size_t i, T nx, T ny) {
    return s.vx[i] * nx + s.vy[i] * ny;
}

}  // namespace

template <class T>
void finish_contact_events(World<T>& w, double t) {
    for (const PendingContact<T>& c : w.pending) {
        w.events.push_back({t, c.id, c.kind, c.target, static_cast<double>(c.vn_in),
                            static_cast<double>(normal_velocity(w.state, c.id, c.nx, c.ny))});
    }
    w.pending.clear();
}

template <class T>
void discrete_contacts(World<T>& w, double t, T h, double h_wide, bool book_quirks) {
    StepScratch<T>& sc = w.scratch;
    const std::size_t n = w.state.size();
    w.pending.clear();
    const bool force = w.plan->response == ResponseMode::force;
    if (w.plan->ground && !w.record_events) {
        if (force) ground_pass<T, ResponseMode::force>(w, h, h_wide, book_quirks);
        else ground_pass<T, ResponseMode::impulse>(w, h, h_wide, book_quirks);
    } else {
        for (std::size_t i = 0; i < n; ++i) {
            sc.ix[i] = T(0);
            sc.iy[i] = T(0);
            sc.hit[i] = 0;
        }
        if (w.plan->ground && force) ground_contacts<T, ResponseMode::force>(w, h, h_wide, book_quirks);
        else if (w.plan->ground) ground_contacts<T, ResponseMode::impulse>(w, h, h_wide, book_quirks);
    }
    if (w.plan->obstacles.size() > 0) {
        if (force) obstacle_contacts<T, ResponseMode::force>(w, h, h_wide);
        else obstacle_contacts<T, ResponseMode::impulse>(w, h, h_wide);
    }
    if (!force) {
        const T* inv_m = w.plan->props.inv_mass.data();
        State<T>& s = w.state;
        for (std::size_t i = 0; i < n; ++i) {
            s.vx[i] += sc.ix[i] * inv_m[i];
            s.vy[i] += sc.iy[i] * inv_m[i];
        }
        // The jump is the whole impact: its events are complete now.
        finish_contact_events(w, t);
    }
}

namespace {

// Earliest fraction tau in [0, 1] of the segment p0 + tau*d at which a particle of
// radius r reaches the contact surface while approaching it; returns false if none.
// Ground: the line y = G + r. Obstacle: the circle |p - c| = R + r.
template <class T>
bool ground_toi(T y0, T dy, T contact_y, T& tau) {
    if (!(dy < T(0))) return false;            // not moving down
    if (y0 <= contact_y) { tau = T(0); return true; }  // touching or inside already
    const T t = (y0 - contact_y) / -dy;
    if (t > T(1)) return false;
    tau = t;
    return true;
}

template <class T>
bool circle_toi(T x0, T y0, T dx, T dy, T cx, T cy, T reach, T& tau) {
    const T ox = x0 - cx, oy = y0 - cy;
    const T b = ox * dx + oy * dy;             // half the linear coefficient
    if (!(b < T(0))) return false;             // moving away or tangentially
    const T c = ox * ox + oy * oy - reach * reach;
    if (c <= T(0)) { tau = T(0); return true; }  // touching or inside already
    const T a = dx * dx + dy * dy;
    const T disc = b * b - a * c;
    if (disc < T(0)) return false;             // the line misses the circle
    // Smaller root of a tau² + 2 b tau + c = 0 in the cancellation-free form.
    const T t = c / (-b + std::sqrt(disc));
    if (t > T(1)) return false;
    tau = t;
    return true;
}

// The obstacles a sweep from (x0, y0) along (dx, dy) must test, in ascending order: the
// ids [list, end), or every obstacle. Skipped is only an obstacle the whole segment stays
// well clear of, for which circle_toi in T finds no contact. Let D be the segment's least
// distance to c_k and Δ = D - ρ, ρ = R_k + r + tol_k (> 0: scene validation). If Δ >= 9e-5·ρ
// and Δ >= 0.05·|d|, then with a = |d|², c the start's and q1 the end's squared distance minus
// ρ², disc's rounding E is within 16·eps·a·|o|² and either the closest approach lies past the
// end and t > 1 because c·q1 >= Δ²·(D + ρ)·|o| > |E|, or it lies inside the segment and
// disc < 0 because a·Δ·(2ρ + Δ) > |E| (both with a factor of 50 to spare in float, eps = 2^-24;
// far more in double); the rounding of o, ρ and the comparisons sits well inside the margins.
// Such a Δ holds when the disc of radius 1.05·|d| + m around the start (m: the rounding of
// the cell's corners and of the start) lies in the start's cell and k is not listed there
// (c_k is then farther from the cell than ρ·(1 + 1e-4) plus the grid's slack,
// sim/obstacle_grid.h), or when the start lies outside the grid's box (which bounds every
// such shell) by more than that: the segment's points are then more than 0.05·|d| + m
// inside the cell or outside the box. That choice is grid_candidates' with reach 1.05·|d|.
// A non-finite start or step tests every obstacle.
template <class T>
GridCandidates swept_candidates(const ObstacleGrid<T>* g, T x0, T y0, T dx, T dy) {
    if (!g) return {};
    const double len = std::sqrt(double(dx) * double(dx) + double(dy) * double(dy));
    return grid_candidates(*g, x0, y0, 1.05 * len);
}

}  // namespace

template <class T>
void swept_contacts(World<T>& w, double t, T h) {
    constexpr int max_contacts_per_step = 16;
    const Plan<T>& p = *w.plan;
    const Properties<T>& pr = p.props;
    const Obstacles<T>& ob = p.obstacles;
    State<T>& s = w.state;
    StepScratch<T>& sc = w.scratch;
    const std::size_t n = s.size();
    for (std::size_t i = 0; i < n; ++i) {
        // The grid bounds the shells of particles of positive radius only (validation
        // requires one; a plan built otherwise tests every obstacle).
        const ObstacleGrid<T>* grid = pr.radius[i] > T(0) ? w.grid.get() : nullptr;
        T x0 = sc.x0[i], y0 = sc.y0[i];
        T dx = s.x[i] - x0, dy = s.y[i] - y0;
        T left = T(1);   // fraction of the step still to travel
        bool settled = false;
        for (int hitcount = 0; hitcount < max_contacts_per_step && !settled; ++hitcount) {
            T best = T(2);
            int target = -2;  // -1 ground, k obstacle
            T tau;
            if (p.ground && ground_toi(y0, dy, p.ground->y + pr.radius[i], tau) && tau < best) {
                best = tau;
                target = -1;
            }
            // The scene's contact law: contact where the path reaches the shell R + r + tol
            // (the listing's "s <= tol"), then the particle is moved in to touching below,
            // as the discrete test and the reference do.
            const auto test = [&](std::size_t k) {
                if (circle_toi(x0, y0, dx, dy, ob.cx[k], ob.cy[k], pr.radius[i] + ob.radius[k] + ob.tolerance[k],
                               tau) &&
                    tau < best) {
                    best = tau;
                    target = static_cast<int>(k);
                }
            };
            const GridCandidates near = swept_candidates(grid, x0, y0, dx, dy);
            if (near.every) {
                for (std::size_t k = 0; k < ob.size(); ++k) test(k);
            } else {
                for (const std::uint32_t* e = near.list; e != near.end; ++e) test(*e);
            }
            if (target == -2) { settled = true; break; }
            T hx = x0 + best * dx, hy = y0 + best * dy;
            T nx, ny, e, inv_m_other;
            if (target == -1) {
                nx = T(0); ny = T(1);
                hy = p.ground->y + pr.radius[i];
                e = p.ground->restitution;
                inv_m_other = T(0);
            } else {
                const std::size_t k = static_cast<std::size_t>(target);
                const T ox = hx - ob.cx[k], oy = hy - ob.cy[k];
                const T d = std::sqrt(ox * ox + oy * oy);
                const T reach = pr.radius[i] + ob.radius[k];
                nx = d > T(0) ? ox / d : T(0);
                ny = d > T(0) ? oy / d : T(1);
                hx = ob.cx[k] + nx * reach;     // exactly on the surface (in from the shell), never inside
                hy = ob.cy[k] + ny * reach;
                e = ob.restitution[k];
                inv_m_other = ob.inv_mass[k];
            }
            const T vn = s.vx[i] * nx + s.vy[i] * ny;
            const bool approaching = vn < T(0);
            if (approaching) {
                const T J = contact_impulse(vn, e, pr.inv_mass[i], inv_m_other);
                s.vx[i] += nx * J * pr.inv_mass[i];
                s.vy[i] += ny * J * pr.inv_mass[i];
            }
            left -= left * best;
            if (approaching && w.record_events) {
                const double th = t + static_cast<double>(h) * static_cast<double>(T(1) - left);
                w.events.push_back({th, i, target == -1 ? EventKind::ground : EventKind::obstacle,
                                    target, static_cast<double>(vn),
                                    static_cast<double>(s.vx[i] * nx + s.vy[i] * ny)});
            }
            // The rest of the step continues from the contact with the new velocity.
            x0 = hx; y0 = hy;
            dx = s.vx[i] * h * left;
            dy = s.vy[i] * h * left;
            s.x[i] = x0 + dx;
            s.y[i] = y0 + dy;
            if (left <= T(0)) settled = true;
        }
        // Still hitting after the last contact allowed (wedged between surfaces): stay
        // at the last contact point rather than travel into a surface.
        if (!settled) { s.x[i] = x0; s.y[i] = y0; }
    }
}

template void discrete_contacts(World<float>&, double, float, double, bool);
template void discrete_contacts(World<double>&, double, double, double, bool);
template void finish_contact_events(World<float>&, double);
template void finish_contact_events(World<double>&, double);
template void swept_contacts(World<float>&, double, float);
template void swept_contacts(World<double>&, double, double);

}  // namespace eulerlab
