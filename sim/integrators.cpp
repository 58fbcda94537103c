#include "sim/integrators.h"

#include <algorithm>
#include <cmath>

#include "sim/drag_scale.h"
#include "sim/forces.h"
#include "sim/fused_kick.h"

namespace eulerlab {

namespace {

// Forces of all present effects at velocities (vx, vy) into scratch (fx, fy); for a
// particle that the one-step impact force acts on, that force replaces them (the book,
// contact_loads "drop") or is added to them ("keep": ix, iy are 0 where nothing hit).
template <class T>
void select_impacts(std::size_t n, const unsigned char* __restrict hit, const T* __restrict ix,
                    const T* __restrict iy, T* __restrict fx, T* __restrict fy) {
    for (std::size_t i = 0; i < n; ++i) {
        fx[i] = hit[i] ? ix[i] : fx[i];
        fy[i] = hit[i] ? iy[i] : fy[i];
    }
}

template <class T>
void add_impacts(std::size_t n, const T* __restrict ix, const T* __restrict iy, T* __restrict fx,
                 T* __restrict fy) {
    for (std::size_t i = 0; i < n; ++i) {
        fx[i] += ix[i];
        fy[i] += iy[i];
    }
}

template <class T>
bool keeps_loads(const World<T>& w) {
    return w.plan->run.contact_loads == ContactLoads::keep;
}

template <class T>
void eval_forces(World<T>& w, const ForcePipeline<T>& pipe, const T* vx, const T* vy,
                 bool impacts_as_forces) {
    StepScratch<T>& sc = w.scratch;
    const std::size_t n = w.state.size();
    pipe.run({w.plan, vx, vy, sc.fx.data(), sc.fy.data(), n});
    if (!impacts_as_forces) return;
    if (keeps_loads(w)) add_impacts(n, sc.ix.data(), sc.iy.data(), sc.fx.data(), sc.fy.data());
    else select_impacts(n, sc.hit.data(), sc.ix.data(), sc.iy.data(), sc.fx.data(), sc.fy.data());
}

// Loop kernels take their arrays as __restrict parameters: GCC honours restrict on
// parameters, and without it a loop over seven arrays needs more run-time overlap checks
// than it will emit, and stays scalar.
template <class T>
void kick_then_drift(std::size_t n, T h, const T* __restrict fx, const T* __restrict fy, const T* __restrict m,
                     T* __restrict x, T* __restrict y, T* __restrict vx, T* __restrict vy) {
    for (std::size_t i = 0; i < n; ++i) {
        vx[i] = vx[i] + (fx[i] / m[i]) * h;
        vy[i] = vy[i] + (fy[i] / m[i]) * h;
        x[i] = x[i] + vx[i] * h;
        y[i] = y[i] + vy[i] * h;
    }
}

template <class T>
void drift_then_kick(std::size_t n, T h, const T* __restrict fx, const T* __restrict fy, const T* __restrict m,
                     T* __restrict x, T* __restrict y, T* __restrict vx, T* __restrict vy) {
    for (std::size_t i = 0; i < n; ++i) {
        x[i] = x[i] + vx[i] * h;
        y[i] = y[i] + vy[i] * h;
        vx[i] = vx[i] + (fx[i] / m[i]) * h;
        vy[i] = vy[i] + (fy[i] / m[i]) * h;
    }
}

// The book's UpdateBodyEuler: a = F/m; v += a dt; p += v dt (the new v).
template <class T>
void update_symplectic(World<T>& w, T h, bool imp, bool keep_previous) {
    if (fused_kick_then_drift(w, h, imp, keep_previous)) return;
    State<T>& s = w.state;
    eval_forces(w, w.forces, s.vx.data(), s.vy.data(), imp);
    if (keep_previous) {
        std::copy(s.x.begin(), s.x.end(), w.px.begin());
        std::copy(s.y.begin(), s.y.end(), w.py.begin());
    }
    kick_then_drift(s.size(), h, w.scratch.fx.data(), w.scratch.fy.data(), w.plan->props.mass.data(), s.x.data(),
                    s.y.data(), s.vx.data(), s.vy.data());
}

// Explicit Euler: the position moves with the velocity at the start of the step.
template <class T>
void update_explicit_euler(World<T>& w, T h, bool imp) {
    State<T>& s = w.state;
    eval_forces(w, w.forces, s.vx.data(), s.vy.data(), imp);
    drift_then_kick(s.size(), h, w.scratch.fx.data(), w.scratch.fy.data(), w.plan->props.mass.data(), s.x.data(),
                    s.y.data(), s.vx.data(), s.vy.data());
}

// Improved Euler (Heun): predictor with the start slope, corrector with the average.
template <class T>
void update_heun(World<T>& w, T h, bool imp) {
    State<T>& s = w.state;
    StepScratch<T>& sc = w.scratch;
    const T* m = w.plan->props.mass.data();
    const std::size_t n = s.size();
    const T half = h / T(2);
    eval_forces(w, w.forces, s.vx.data(), s.vy.data(), imp);
    for (std::size_t i = 0; i < n; ++i) {
        sc.ax_sum[i] = sc.fx[i] / m[i];
        sc.ay_sum[i] = sc.fy[i] / m[i];
        sc.svx[i] = s.vx[i] + sc.ax_sum[i] * h;
        sc.svy[i] = s.vy[i] + sc.ay_sum[i] * h;
    }
    eval_forces(w, w.forces, sc.svx.data(), sc.svy.data(), imp);
    for (std::size_t i = 0; i < n; ++i) {
        s.x[i] = s.x[i] + (s.vx[i] + sc.svx[i]) * half;
        s.y[i] = s.y[i] + (s.vy[i] + sc.svy[i]) * half;
        s.vx[i] = s.vx[i] + (sc.ax_sum[i] + sc.fx[i] / m[i]) * half;
        s.vy[i] = s.vy[i] + (sc.ay_sum[i] + sc.fy[i] / m[i]) * half;
    }
}

// Classical RK4 on (x, v) with x' = v, v' = F(v)/m. Forces do not depend on position,
// so each stage needs only the trial velocity; the position stages are those velocities.
template <class T>
void update_rk4(World<T>& w, T h, bool imp) {
    State<T>& s = w.state;
    StepScratch<T>& sc = w.scratch;
    const T* m = w.plan->props.mass.data();
    const std::size_t n = s.size();
    const T half = h / T(2), sixth = h / T(6);
    // Stage 1 at v0.
    eval_forces(w, w.forces, s.vx.data(), s.vy.data(), imp);
    for (std::size_t i = 0; i < n; ++i) {
        const T ax = sc.fx[i] / m[i], ay = sc.fy[i] / m[i];
        sc.ax_sum[i] = ax;
        sc.ay_sum[i] = ay;
        sc.vx_sum[i] = s.vx[i];
        sc.vy_sum[i] = s.vy[i];
        sc.svx[i] = s.vx[i] + ax * half;
        sc.svy[i] = s.vy[i] + ay * half;
    }
    // Stages 2 and 3 at the midpoint, weight 2 each.
    for (int stage = 2; stage <= 3; ++stage) {
        eval_forces(w, w.forces, sc.svx.data(), sc.svy.data(), imp);
        const T step = stage == 2 ? half : h;
        for (std::size_t i = 0; i < n; ++i) {
            const T ax = sc.fx[i] / m[i], ay = sc.fy[i] / m[i];
            sc.ax_sum[i] += T(2) * ax;
            sc.ay_sum[i] += T(2) * ay;
            sc.vx_sum[i] += T(2) * sc.svx[i];
            sc.vy_sum[i] += T(2) * sc.svy[i];
            sc.svx[i] = s.vx[i] + ax * step;
            sc.svy[i] = s.vy[i] + ay * step;
        }
    }
    // Stage 4 at the end point.
    eval_forces(w, w.forces, sc.svx.data(), sc.svy.data(), imp);
    for (std::size_t i = 0; i < n; ++i) {
        sc.ax_sum[i] += sc.fx[i] / m[i];
        sc.ay_sum[i] += sc.fy[i] / m[i];
        sc.vx_sum[i] += sc.svx[i];
        sc.vy_sum[i] += sc.svy[i];
        s.x[i] = s.x[i] + sc.vx_sum[i] * sixth;
        s.y[i] = s.y[i] + sc.vy_sum[i] * sixth;
        s.vx[i] = s.vx[i] + sc.ax_sum[i] * sixth;
        s.vy[i] = s.vy[i] + sc.ay_sum[i] * sixth;
    }
}

// Semi-implicit Euler with the quadratic drag taken at the END of the step:
//   v' = u - (h k/m)|v' - w|(v' - w),   u = v + h·(other forces)/m,
// w the air velocity (0 for still air). With q = v' - w and c = h k/m this is
// q(1 + c|q|) = u - w, so |q| solves c|q|² + |q| = |u - w|:
//   |q| = 2|u - w| / (1 + sqrt(1 + 4c|u - w|)),   q = (u - w)/(1 + c|q|).
// The factor 1/(1 + c|q|) lies in (0, 1] for every h: stable at any dt, and the
// terminal speed is the exact fixed point.
template <class T>
void update_implicit_drag(World<T>& w, T h, bool imp) {
    State<T>& s = w.state;
    StepScratch<T>& sc = w.scratch;
    const Plan<T>& p = *w.plan;
    const T* m = p.props.mass.data();
    const T* area = p.props.area.data();
    const std::size_t n = s.size();
    eval_forces(w, w.explicit_forces, s.vx.data(), s.vy.data(), imp);
    const bool relative = p.wind && p.wind->model == WindModel::relative;
    const bool aero = p.has_aero_drag();
    const bool drop = imp && !keeps_loads(w);  // the drag is dropped with the other loads
    T half_rho = T(0), cd = T(0), wx = T(0), wy = T(0);
    if (relative) {
        half_rho = p.wind->half_rho; cd = p.wind->cd;
        wx = p.wind->speed * p.wind->dir_x; wy = p.wind->speed * p.wind->dir_y;
    } else if (p.drag) {
        half_rho = p.drag->half_rho; cd = p.drag->cd;
    }
    for (std::size_t i = 0; i < n; ++i) {
        T vx = s.vx[i] + (sc.fx[i] / m[i]) * h;
        T vy = s.vy[i] + (sc.fy[i] / m[i]) * h;
        if (aero && !(drop && sc.hit[i])) {
            const T qx = vx - wx, qy = vy - wy;
            const T q = std::sqrt(qx * qx + qy * qy);
            const T c = h * drag_constant(half_rho, area[i], cd) / m[i];
            const T speed = T(2) * q / (T(1) + std::sqrt(T(1) + T(4) * c * q));
            const T factor = T(1) / (T(1) + c * speed);
            vx = wx + qx * factor;
            vy = wy + qy * factor;
        }
        s.vx[i] = vx;
        s.vy[i] = vy;
        s.x[i] = s.x[i] + vx * h;
        s.y[i] = s.y[i] + vy * h;
    }
}

}  // namespace

template <class T>
void update_free_flight(World<T>& w, IntegratorKind kind, T h, bool impacts_as_forces) {
    switch (kind) {
        case IntegratorKind::book: update_symplectic(w, h, impacts_as_forces, true); break;
        case IntegratorKind::symplectic:
        case IntegratorKind::substep:
        case IntegratorKind::adaptive: update_symplectic(w, h, impacts_as_forces, false); break;
        case IntegratorKind::euler: update_explicit_euler(w, h, impacts_as_forces); break;
        case IntegratorKind::heun: update_heun(w, h, impacts_as_forces); break;
        case IntegratorKind::rk4: update_rk4(w, h, impacts_as_forces); break;
        case IntegratorKind::implicit: update_implicit_drag(w, h, impacts_as_forces); break;
    }
}

template <class T>
long long substep_count(const World<T>& w, T dt) {
    if (w.drag_rate.empty()) return 1;  // no aerodynamic drag: nothing limits the step
    const Plan<T>& p = *w.plan;
    const AeroDrag<T> air = aero_drag(p);
    const State<T>& s = w.state;
    // The relative speed within the step stays below max(|q|, v_eq): constant forces
    // and drag drive it monotonically toward v_eq. Taking the speed at the step start
    // alone would let a particle at rest take one full step of strong wind.
    double rate = 0.0;  // largest k·speed/m (1/s)
    for (std::size_t i = 0; i < s.size(); ++i) {
        const double q = std::hypot(double(s.vx[i]) - air.wx, double(s.vy[i]) - air.wy);
        rate = std::max(rate, w.drag_rate[i] * std::max(q, w.drag_speed_floor[i]));
    }
    if (!(rate > 0.0) || !std::isfinite(rate)) return 1;
    const double limit = p.run.substep_safety / rate;  // s
    if (double(dt) <= limit) return 1;
    constexpr double max_substeps = 1e6;  // a bound, so that a blow-up cannot hang the run
    return static_cast<long long>(std::min(max_substeps, std::ceil(double(dt) / limit)));
}

template void update_free_flight(World<float>&, IntegratorKind, float, bool);
template void update_free_flight(World<double>&, IntegratorKind, double, bool);
template long long substep_count(const World<float>&, float);
template long long substep_count(const World<double>&, double);

}  // namespace eulerlab
