#include "sim/force_stages.h"

#include <cmath>
#include <type_traits>

#include "sim/forces.h"
#include "sim/isa.h"

namespace eulerlab {

namespace {

// The book's CalcLoads starts from zero and adds the weight m·g; 0 + m·g is m·g exactly,
// so assigning the weight directly gives the same numbers with one pass less.
template <class T>
void assign_weight(const ForceArgs<T>& a) {
    const T gx = a.plan->gravity->gx, gy = a.plan->gravity->gy;
    const T* m = a.plan->props.mass.data();
    for (std::size_t i = 0; i < a.n; ++i) {
        a.fx[i] = m[i] * gx;
        a.fy[i] = m[i] * gy;
    }
}

template <class T>
void assign_zero(const ForceArgs<T>& a) {
    for (std::size_t i = 0; i < a.n; ++i) {
        a.fx[i] = T(0);
        a.fy[i] = T(0);
    }
}

// The still-air drag over __restrict arrays, compiled for each instruction set path
// (sim/isa.h): through ForceArgs' plain pointers the loop stayed scalar (a store to fx
// could alias the next vx). The same operations per particle.
template <class T>
EULERLAB_HOT_INLINE inline void still_air_drag_kernel(std::size_t n, T half_rho, T cd, const T* __restrict area,
                                                      const T* __restrict vx, const T* __restrict vy,
                                                      T* __restrict fx, T* __restrict fy) {
    for (std::size_t i = 0; i < n; ++i) {
        T dx, dy;
        drag_force(vx[i], vy[i], half_rho, area[i], cd, dx, dy);
        fx[i] += dx;
        fy[i] += dy;
    }
}

template <class T>
void add_still_air_drag(const ForceArgs<T>& a) {
    const T half_rho = a.plan->drag->half_rho, cd = a.plan->drag->cd;
    const T* area = a.plan->props.area.data();
    with_active_isa([&]() EULERLAB_HOT_INLINE { still_air_drag_kernel(a.n, half_rho, cd, area, a.vx, a.vy, a.fx, a.fy); });
}

// The listing's still-air drag (listing::drag): fDrag formed in double from the speed
// |v| (the listing's fSpeed, kept equal to |v|). The arrays are __restrict parameters so
// that the loop vectorises: the float sqrt and divisions and the double products are
// the same IEEE operations in every lane (-ffp-contract=off keeps them unfused).
void listing_drag_kernel(std::size_t n, const listing::Constants& c, const double* __restrict area,
                         const float* __restrict vx, const float* __restrict vy, float* __restrict fx,
                         float* __restrict fy) {
    for (std::size_t i = 0; i < n; ++i) {
        float dx, dy;
        listing::drag(c, area[i], vx[i], vy[i], dx, dy);
        fx[i] += dx;
        fy[i] += dy;
    }
}

void add_listing_drag(const ForceArgs<float>& a) {
    const listing::Constants& c = *a.plan->listing;
    listing_drag_kernel(a.n, c, c.area.data(), a.vx, a.vy, a.fx, a.fy);
}

template <class T>
void add_book_wind(const ForceArgs<T>& a) {
    const WindEffect<T>& w = *a.plan->wind;
    const T* f = w.force.data();
    for (std::size_t i = 0; i < a.n; ++i) {
        a.fx[i] += f[i] * w.dir_x;
        a.fy[i] += f[i] * w.dir_y;
    }
}

// Drag on the velocity relative to the moving air; it replaces still-air drag.
template <class T>
void add_relative_wind(const ForceArgs<T>& a) {
    const WindEffect<T>& w = *a.plan->wind;
    const T wx = w.speed * w.dir_x, wy = w.speed * w.dir_y;
    const T* area = a.plan->props.area.data();
    for (std::size_t i = 0; i < a.n; ++i) {
        T dx, dy;
        drag_force(a.vx[i] - wx, a.vy[i] - wy, w.half_rho, area[i], w.cd, dx, dy);
        a.fx[i] += dx;
        a.fy[i] += dy;
    }
}

}  // namespace

template <class T>
ForcePipeline<T> build_force_pipeline(const Plan<T>& plan, bool include_aero) {
    ForcePipeline<T> p;
    // Order as in the book's CalcLoads: weight, still-air drag, wind.
    p.stages.push_back(plan.gravity ? &assign_weight<T> : &assign_zero<T>);
    const bool relative_wind = plan.wind && plan.wind->model == WindModel::relative;
    if (include_aero && plan.drag && !relative_wind) {
        ForceStage<T> drag = &add_still_air_drag<T>;
        if constexpr (std::is_same_v<T, float>) {
            if (plan.listing) drag = &add_listing_drag;
        }
        p.stages.push_back(drag);
    }
    if (plan.wind && !relative_wind) p.stages.push_back(&add_book_wind<T>);
    if (include_aero && relative_wind) p.stages.push_back(&add_relative_wind<T>);
    return p;
}

template ForcePipeline<float> build_force_pipeline(const Plan<float>&, bool);
template ForcePipeline<double> build_force_pipeline(const Plan<double>&, bool);

}  // namespace eulerlab
