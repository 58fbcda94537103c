#include "sim/fused_kick.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include "sim/forces.h"
#include "sim/ground_lane.h"
#include "sim/isa.h"
#include "sim/lane_select.h"
#include "sim/wrap_lane.h"

namespace eulerlab {

namespace {

enum class DragForm { none, clean, listing };
// replace, add: the impacts found by the contact stages (scratch ix, iy, hit); ground_*:
// the ground test folded into the loop (the plan's only contact), replacing or adding.
enum class Impacts { none, replace, add, ground_replace, ground_add };

template <class T>
struct KickConstants {
    T gx = T(0), gy = T(0);
    T half_rho = T(0), cd = T(0);        // clean drag
    const listing::Constants* listing = nullptr;  // the listing's drag, in double
    T wind_x = T(0), wind_y = T(0);
    T h = T(0);
    T ground_y = T(0), restitution = T(0);  // folded ground
    double h_wide = 0.0;                    // the step in double (the listing's J / _TIMESTEP)
    // The folded wrap's bounds (sim/wrap_lane.h): an axis that does not wrap has
    // hi = +inf and lo = -inf, and both selects keep the coordinate.
    T x_hi = T(0), x_lo = T(0), width = T(0);
    T y_hi = T(0), y_lo = T(0), height = T(0);
};

// The arrays are passed one by one as __restrict parameters (GCC honours restrict on
// parameters, not on struct members), so that the loop vectorises.
// Pow2: every mass a power of two (Properties::masses_powers_of_two), F·(1/m) for F/m.
// Swap (with Prev): the new position goes to px, py and the one it moved from stays in
// x, y (stored only where the ground moved it); the caller then swaps the arrays, so that
// keeping the previous position costs no copy. Wrap: the wrap of the new position
// (KickConstants). Uniform: every particle has the same properties
// (Properties::uniform), read from the first particle, once.
// Compiled for each instruction set path (sim/isa.h).
template <class T, bool Gravity, DragForm Drag, bool Wind, Impacts Imp, bool Prev, bool Pow2, bool Swap, bool Wrap,
          bool Uniform>
EULERLAB_HOT_INLINE inline void kick_loop(std::size_t n, const KickConstants<T> c, const T* __restrict m, const T* __restrict inv_m,
               const double* __restrict area_wide, const T* __restrict wind_force, const T* __restrict ix,
               const T* __restrict iy, const unsigned char* __restrict hit, const T* __restrict radius,
               const T* __restrict drag_norm, const T* __restrict drag_mag, T* __restrict x, T* __restrict y, T* __restrict vx, T* __restrict vy, T* __restrict px,
               T* __restrict py) {
    constexpr bool folded_ground = Imp == Impacts::ground_replace || Imp == Impacts::ground_add;
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t j = Uniform ? 0 : i;  // the particle's properties
        const T u = vx[i], v = vy[i];
        // The ground stage's lane first, as the stage would have run before the loads; it
        // reads the previous positions of the last step (the book integrator's quirk: Prev).
        T xi = x[i], yi = y[i], ground_fy = T(0);
        bool on = false;
        if constexpr (folded_ground) {
            ground_lane<T, ResponseMode::force, Prev, Drag == DragForm::listing>(
                c.ground_y, c.restitution, c.h, c.h_wide, radius[j], m[j], px[i], py[i], u, v, xi, yi, ground_fy, on);
        }
        T fx, fy;
        if constexpr (Gravity) {
            fx = m[j] * c.gx;
            fy = m[j] * c.gy;
        } else {
            fx = T(0);
            fy = T(0);
        }
        if constexpr (Drag == DragForm::clean) {
            T dx, dy;
            drag_from_norm(u, v, drag_norm[i], drag_mag[i], dx, dy);
            fx += dx;
            fy += dy;
        } else if constexpr (Drag == DragForm::listing) {
            float dx, dy;
            listing::drag(*c.listing, area_wide[j], u, v, dx, dy);
            fx += dx;
            fy += dy;
        }
        if constexpr (Wind) {
            fx += wind_force[j] * c.wind_x;
            fy += wind_force[j] * c.wind_y;
        }
        if constexpr (Imp == Impacts::replace) {
            fx = lane_select(hit[i] != 0, ix[i], fx);
            fy = lane_select(hit[i] != 0, iy[i], fy);
        } else if constexpr (Imp == Impacts::add) {
            fx += ix[i];
            fy += iy[i];
        } else if constexpr (Imp == Impacts::ground_replace) {  // the ground stage's ix = 0, iy, hit
            fx = compare_select(on, T(0), fx);  // on comes from comparisons of T (lane_select.h)
            fy = compare_select(on, ground_fy, fy);
        } else if constexpr (Imp == Impacts::ground_add) {
            fx += T(0);
            fy += ground_fy;
        }
        if constexpr (Prev && !Swap) {
            px[i] = xi;
            py[i] = yi;
        } else if constexpr (Wrap && folded_ground) {  // the drift's pass starts from here
            x[i] = xi;
            y[i] = yi;
        }
        T ax, ay;
        if constexpr (Pow2) {
            ax = fx * inv_m[j];
            ay = fy * inv_m[j];
        } else {
            ax = fx / m[j];
            ay = fy / m[j];
        }
        const T nvx = u + ax * c.h;
        const T nvy = v + ay * c.h;
        vx[i] = nvx;
        vy[i] = nvy;
        if constexpr (!Wrap) {
            x[i] = xi + nvx * c.h;
            y[i] = yi + nvy * c.h;
        }
    }
    if constexpr (Wrap) {
        // The drift and the wrap in a pass of their own over the velocities just stored:
        // in the kick's loop they lengthen the chain behind each division, and fewer
        // particles' divisions are in flight at once.
        for (std::size_t i = 0; i < n; ++i) {
            const T nx = wrap_lane(x[i] + vx[i] * c.h, c.x_hi, c.x_lo, c.width);
            const T ny = wrap_lane(y[i] + vy[i] * c.h, c.y_hi, c.y_lo, c.height);
            if constexpr (Swap) {
                px[i] = nx;
                py[i] = ny;
            } else {
                x[i] = nx;
                y[i] = ny;
            }
        }
    }
}

// Particles a folded ground looks at together (sim/ground_lane.h, any_ground_contact),
// and that the drag's first pass (below) runs ahead of the kick.
constexpr std::size_t pass_chunk = 256;

// The first pass over m particles: the clean drag's divisor and magnitude into norm and
// mag (sim/forces.h), and whether any particle meets the ground test (Ground). The square
// roots of the drag then issue back to back here and the two divisions per particle in
// the kick's pass: in one loop each division waits for its particle's root, and the
// divider, which both share, idles between them.
template <class T, DragForm Drag, bool Ground, bool Uniform>
EULERLAB_HOT_INLINE inline bool first_pass(std::size_t m, const KickConstants<T> c, const T* __restrict area,
                                           const T* __restrict radius, const T* __restrict y,
                                           const T* __restrict vx, const T* __restrict vy, T* __restrict norm,
                                           T* __restrict mag) {
    decltype(ground_test_bit(T(0), T(0), T(0), T(0), T(0))) any = 0;
    for (std::size_t i = 0; i < m; ++i) {
        const std::size_t j = Uniform ? 0 : i;
        if constexpr (Drag == DragForm::clean)
            drag_norm_and_magnitude(vx[i], vy[i], c.half_rho, area[j], c.cd, norm[i], mag[i]);
        if constexpr (Ground) any |= ground_test_bit(c.ground_y, radius[j], y[i], vx[i], vy[i]);
    }
    return any != 0;
}

// p + i, or null for an array the plan does not have.
template <class P>
P* offset(P* p, std::size_t i) {
    return p ? p + i : nullptr;
}

// Turns the run-time choices into the template arguments, one at a time.
template <class T, class F>
void with_bool(bool b, F&& f) {
    if (b) f(std::true_type{});
    else f(std::false_type{});
}

// imp: what the loop does with impacts; the folded ground needs imp ground_*.
template <class T>
bool fused_update(World<T>& w, T h, Impacts imp, bool keep_previous, double h_wide) {
    const Plan<T>& p = *w.plan;
    if (p.wind && p.wind->model == WindModel::relative) return false;
    // The listing's drag exists only in float plans (sim/plan.cpp); should a double plan
    // ever carry it, the staged update runs rather than a loop without drag.
    if constexpr (!std::is_same_v<T, float>)
        if (p.listing) return false;
    KickConstants<T> c;
    c.h = h;
    if (p.gravity) {
        c.gx = p.gravity->gx;
        c.gy = p.gravity->gy;
    }
    DragForm drag = DragForm::none;
    const double* area_wide = nullptr;
    if (p.drag) {
        drag = DragForm::clean;
        c.half_rho = p.drag->half_rho;
        c.cd = p.drag->cd;
        if (p.listing) {
            drag = DragForm::listing;
            c.listing = &*p.listing;
            area_wide = p.listing->area.data();
        }
    }
    if (p.wind) {
        c.wind_x = p.wind->dir_x;
        c.wind_y = p.wind->dir_y;
    }
    if (imp == Impacts::ground_replace || imp == Impacts::ground_add) {
        // The folded ground takes the listing's force where the drag is the listing's.
        if (bool(p.listing) != (drag == DragForm::listing)) return false;
        c.ground_y = p.ground->y;
        c.restitution = p.ground->restitution;
        c.h_wide = h_wide;
        constexpr T inf = std::numeric_limits<T>::infinity();
        c.width = static_cast<T>(p.world.width);
        c.height = static_cast<T>(p.world.height);
        c.x_hi = p.world.wrap_x ? c.width : inf;
        c.x_lo = p.world.wrap_x ? T(0) : -inf;
        c.y_hi = p.world.wrap_y ? c.height : inf;
        c.y_lo = p.world.wrap_y ? T(0) : -inf;
    }
    State<T>& s = w.state;
    StepScratch<T>& sc = w.scratch;
    const T* wind_force = p.wind ? p.wind->force.data() : nullptr;
    const auto run = [&](auto gravity, auto wind, auto prev, auto drag_c, auto imp_c) {
        constexpr bool ground_path = decltype(imp_c)::value == Impacts::ground_replace ||
                                     decltype(imp_c)::value == Impacts::ground_add;
        // The folded ground's path swaps the positions with the previous ones (kick_loop).
        constexpr bool swap = ground_path && decltype(prev)::value;
        const auto go = [&](auto pow2, auto uniform) {
            with_active_isa([&]() EULERLAB_HOT_INLINE {
                constexpr DragForm drag_form = decltype(drag_c)::value;
                constexpr bool ground_test_first = decltype(imp_c)::value == Impacts::ground_replace;
                alignas(32) T drag_norm[pass_chunk], drag_mag[pass_chunk];
                // Particles [i0, i0 + m) with impacts imp_here.
                const auto loop = [&](auto imp_here, std::size_t i0, std::size_t m) EULERLAB_HOT_INLINE {
                    kick_loop<T, decltype(gravity)::value, drag_form, decltype(wind)::value,
                              decltype(imp_here)::value, decltype(prev)::value, decltype(pow2)::value, swap,
                              ground_path, decltype(uniform)::value>(
                        m, c, p.props.mass.data() + i0, p.props.inv_mass.data() + i0,
                        offset(area_wide, i0), offset(wind_force, i0), sc.ix.data() + i0, sc.iy.data() + i0,
                        sc.hit.data() + i0, p.props.radius.data() + i0, drag_norm, drag_mag, s.x.data() + i0,
                        s.y.data() + i0, s.vx.data() + i0, s.vy.data() + i0, w.px.data() + i0, w.py.data() + i0);
                };
                const std::size_t n = s.size();
                if constexpr (drag_form != DragForm::clean && !ground_test_first) {
                    loop(imp_c, 0, n);  // no first pass: one loop over the block
                    return;
                }
                for (std::size_t i0 = 0; i0 < n; i0 += pass_chunk) {
                    const std::size_t m = std::min(pass_chunk, n - i0);
                    const bool any = first_pass<T, drag_form, ground_test_first, decltype(uniform)::value>(
                        m, c, p.props.area.data() + i0, p.props.radius.data() + i0, s.y.data() + i0,
                        s.vx.data() + i0, s.vy.data() + i0, drag_norm, drag_mag);
                    // A chunk where no particle meets the ground is the loop without impacts:
                    // the selects keep the loads and the position, the same bits without the
                    // division of the impact force in every lane.
                    if (!ground_test_first || any) loop(imp_c, i0, m);
                    else loop(std::integral_constant<Impacts, Impacts::none>{}, i0, m);
                }
            });
            if constexpr (swap) {
                s.x.swap(w.px);
                s.y.swap(w.py);
            }
        };
        with_bool<T>(p.props.masses_powers_of_two, [&](auto pow2) {
            if constexpr (ground_path) with_bool<T>(p.props.uniform, [&](auto uniform) { go(pow2, uniform); });
            else go(pow2, std::false_type{});
        });
    };
    const auto with_drag_and_impacts = [&](auto gravity, auto wind, auto prev) {
        const auto with_impacts = [&](auto drag_c) {
            switch (imp) {
                case Impacts::none: run(gravity, wind, prev, drag_c, std::integral_constant<Impacts, Impacts::none>{}); break;
                case Impacts::replace: run(gravity, wind, prev, drag_c, std::integral_constant<Impacts, Impacts::replace>{}); break;
                case Impacts::add: run(gravity, wind, prev, drag_c, std::integral_constant<Impacts, Impacts::add>{}); break;
                case Impacts::ground_replace:
                    run(gravity, wind, prev, drag_c, std::integral_constant<Impacts, Impacts::ground_replace>{});
                    break;
                case Impacts::ground_add:
                    run(gravity, wind, prev, drag_c, std::integral_constant<Impacts, Impacts::ground_add>{});
                    break;
            }
        };
        switch (drag) {
            case DragForm::none: with_impacts(std::integral_constant<DragForm, DragForm::none>{}); break;
            case DragForm::clean: with_impacts(std::integral_constant<DragForm, DragForm::clean>{}); break;
            case DragForm::listing:
                if constexpr (std::is_same_v<T, float>) with_impacts(std::integral_constant<DragForm, DragForm::listing>{});
                break;
        }
    };
    with_bool<T>(bool(p.gravity), [&](auto gravity) {
        with_bool<T>(bool(p.wind), [&](auto wind) {
            with_bool<T>(keep_previous, [&](auto prev) { with_drag_and_impacts(gravity, wind, prev); });
        });
    });
    return true;
}

}  // namespace

template <class T>
bool fused_kick_then_drift(World<T>& w, T h, bool impacts_as_forces, bool keep_previous) {
    const bool keep = w.plan->run.contact_loads == ContactLoads::keep;
    const Impacts imp = !impacts_as_forces ? Impacts::none : keep ? Impacts::add : Impacts::replace;
    return fused_update(w, h, imp, keep_previous, double(h));
}

template <class T>
bool fused_ground_kick_then_drift(World<T>& w, T h, double h_wide, bool book) {
    // Measured (README, "Speed"): in double the folded loop is faster on the AVX2 path but
    // slower than the two passes in SSE2, which has no blend instruction for the selects.
    if (std::is_same_v<T, double> && active_isa() == Isa::baseline) return false;
    const bool keep = w.plan->run.contact_loads == ContactLoads::keep;
    return fused_update(w, h, keep ? Impacts::ground_add : Impacts::ground_replace, book, h_wide);
}

template bool fused_kick_then_drift(World<float>&, float, bool, bool);
template bool fused_kick_then_drift(World<double>&, double, bool, bool);
template bool fused_ground_kick_then_drift(World<float>&, float, double, bool);
template bool fused_ground_kick_then_drift(World<double>&, double, double, bool);

}  // namespace eulerlab
