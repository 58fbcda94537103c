#include "sim/split_contacts.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "sim/first_entry.h"
#include "sim/forces.h"
#include "sim/particle_force.h"
#include "sim/particle_step.h"
#include "sim/rest_rule.h"

namespace eulerlab {

namespace {

constexpr int kGround = -1;
constexpr int kNone = -2;
constexpr int kSecantIterations = 100;

// Touching within this gap (m): the reference's 1e-9 m in double; in float the surface
// point c + n·rho itself is only known to a few ulp of the coordinates.
template <class T>
double touch_distance(double coordinate_scale) {
    if constexpr (sizeof(T) == sizeof(float)) return 8.0 * std::numeric_limits<float>::epsilon() * coordinate_scale;
    else return 1e-9;
}

template <class T>
struct Particle {
    const Plan<T>& p;
    std::size_t i;
    IntegratorKind kind;
    double scale;  // m: coordinates' magnitude, for the float touching distance
};

template <class T>
T contact_reach(const Particle<T>& q, int target) {
    return q.p.props.radius[q.i] + q.p.obstacles.radius[std::size_t(target)];
}

template <class T>
double gap_of(const Particle<T>& q, int target, const Kinematics<T>& s) {
    if (target == kGround) return double(s.y - (q.p.ground->y + q.p.props.radius[q.i]));
    const std::size_t k = std::size_t(target);
    const double dx = double(s.x) - double(q.p.obstacles.cx[k]), dy = double(s.y) - double(q.p.obstacles.cy[k]);
    return std::sqrt(dx * dx + dy * dy) - double(contact_reach(q, target));
}

// Is the gap surely above `limit`? A test on the squared distance, without the root,
// because most surfaces are far from most particles.
template <class T>
bool gap_above(const Particle<T>& q, int target, const Kinematics<T>& s, double limit) {
    if (target == kGround) return gap_of(q, target, s) > limit;
    const std::size_t k = std::size_t(target);
    const double dx = double(s.x) - double(q.p.obstacles.cx[k]), dy = double(s.y) - double(q.p.obstacles.cy[k]);
    const double far = double(contact_reach(q, target)) + limit;
    return far > 0.0 && dx * dx + dy * dy > 1.0000001 * far * far;
}

template <class T>
void normal_of(const Particle<T>& q, int target, const Kinematics<T>& s, T& nx, T& ny) {
    if (target == kGround) {
        nx = T(0);
        ny = T(1);
        return;
    }
    const std::size_t k = std::size_t(target);
    const T dx = s.x - q.p.obstacles.cx[k], dy = s.y - q.p.obstacles.cy[k];
    const T d = std::sqrt(dx * dx + dy * dy);
    nx = d > T(0) ? dx / d : T(0);
    ny = d > T(0) ? dy / d : T(1);
}

// Exactly on the surface (the ground line, or radially onto the circle).
template <class T>
void place_on(const Particle<T>& q, int target, Kinematics<T>& s) {
    if (target == kGround) {
        s.y = q.p.ground->y + q.p.props.radius[q.i];
        return;
    }
    T nx, ny;
    normal_of(q, target, s, nx, ny);
    const std::size_t k = std::size_t(target);
    s.x = q.p.obstacles.cx[k] + nx * contact_reach(q, target);
    s.y = q.p.obstacles.cy[k] + ny * contact_reach(q, target);
}

// The gap over a sub-step from s as a polynomial in its length: ground y-gap (degree 2),
// squared distance minus reach² for an obstacle (degree 4). A surface the particle was
// just put on has gap 0 exactly (its computed gap is round-off).
template <class T>
int gap_polynomial(const Particle<T>& q, int target, const Kinematics<T>& s, const PositionPolynomial& pp,
                   bool on_surface, double* c) {
    const double vx = double(s.vx), vy = double(s.vy);
    if (target == kGround) {
        c[0] = on_surface ? 0.0 : gap_of(q, target, s);
        c[1] = vy;
        c[2] = pp.c2y;
        return 2;
    }
    const std::size_t k = std::size_t(target);
    const double dx = double(s.x) - double(q.p.obstacles.cx[k]), dy = double(s.y) - double(q.p.obstacles.cy[k]);
    const double rho = double(contact_reach(q, target));
    const double d = std::sqrt(dx * dx + dy * dy);
    c[0] = on_surface ? 0.0 : (d - rho) * (d + rho);
    c[1] = 2.0 * (dx * vx + dy * vy);
    c[2] = vx * vx + vy * vy + 2.0 * (dx * pp.c2x + dy * pp.c2y);
    c[3] = 2.0 * (vx * pp.c2x + vy * pp.c2y);
    c[4] = pp.c2x * pp.c2x + pp.c2y * pp.c2y;
    return 4;
}

// Regula falsi with the Illinois modification on [lo, hi], gap(lo) > 0 >= gap(hi), to
// adjacent doubles (or kSecantIterations); returns hi.
template <class G>
double secant_entry(G gap, double lo, double glo, double hi, double ghi) {
    int kept = 0;  // +1: lo was moved last time, -1: hi was
    for (int it = 0; it < kSecantIterations; ++it) {
        double m = (lo * ghi - hi * glo) / (ghi - glo);
        if (!(m > lo && m < hi)) m = 0.5 * (lo + hi);
        if (!(m > lo && m < hi)) break;
        const double gm = gap(m);
        if (gm > 0.0) {
            lo = m;
            glo = gm;
            if (kept == 1) ghi *= 0.5;
            kept = 1;
        } else {
            hi = m;
            ghi = gm;
            if (kept == -1) glo *= 0.5;
            kept = -1;
        }
    }
    return hi;
}

// Earliest entry into `target` within (0, left]; NaN when none.
// `end` caches the state after the whole sub-step, which every surface may ask for.
template <class T>
double entry_time(const Particle<T>& q, int target, const Kinematics<T>& s, const Slide<T>& sl,
                  const PositionPolynomial& pp, bool on_surface, double left, double reach,
                  std::optional<Kinematics<T>>& end) {
    if (!on_surface && gap_above(q, target, s, reach)) return NAN;
    const double g0 = on_surface ? 0.0 : gap_of(q, target, s);
    double c[5];
    const int n = gap_polynomial(q, target, s, pp, on_surface, c);
    const PolyEntry e = first_entry(c, n, left);
    if (pp.exact) return e.found ? e.time : NAN;
    // The step itself: gap after one integrator step of length u.
    auto gap = [&](double u) { return gap_of(q, target, advance_particle(q.p, q.i, q.kind, s, T(u), sl)); };
    double hi = NAN, ghi = NAN;
    for (double u : {e.found ? e.time : NAN, left}) {
        if (std::isnan(u)) continue;
        if (u == left && !end) end = advance_particle(q.p, q.i, q.kind, s, T(left), sl);
        const double g = u == left ? gap_of(q, target, *end) : gap(u);
        if (!(g > 0.0)) { hi = u; ghi = g; break; }
    }
    if (std::isnan(hi)) return NAN;
    double lo = e.found ? e.piece_start : 0.0;
    double glo = lo > 0.0 ? gap(lo) : g0;
    for (int k = 0; k < 60 && !(glo > 0.0); ++k) {  // start on the free side (a hop off the surface)
        lo = lo > 0.0 ? 0.5 * (lo + hi) : 0.5 * hi;
        if (!(lo < hi)) return hi;
        glo = gap(lo);
    }
    if (!(glo > 0.0)) return NAN;
    return secant_entry(gap, lo, glo, hi, ghi);
}

template <class T>
void respond(World<T>& w, const Particle<T>& q, int target, Kinematics<T>& s, double t) {
    const Plan<T>& p = q.p;
    T nx, ny;
    normal_of(q, target, s, nx, ny);
    const T vn = s.vx * nx + s.vy * ny;
    if (!(vn < T(0))) return;
    if (double(vn) > -kRestSpeed) {  // a touch, not an impact (e.g. a tangent pass): the rest rule
        s.vx -= vn * nx;
        s.vy -= vn * ny;
        return;
    }
    const T inv_m = p.props.inv_mass[q.i];
    const T J = target == kGround ? -vn * (p.ground->restitution + T(1)) * p.props.mass[q.i]
                                  : contact_impulse(vn, p.obstacles.restitution[std::size_t(target)], inv_m,
                                                    p.obstacles.inv_mass[std::size_t(target)]);
    s.vx += nx * J * inv_m;
    s.vy += ny * J * inv_m;
    T out = s.vx * nx + s.vy * ny;
    if (std::fabs(double(out)) < kRestSpeed) {  // the rest rule: the bouncing ends
        s.vx -= out * nx;
        s.vy -= out * ny;
        out = T(0);
    }
    if (w.record_events)
        w.events.push_back({t, q.i, target == kGround ? EventKind::ground : EventKind::obstacle, target, double(vn),
                            double(out)});
}

// Which surface the particle slides on (or whether it is held) at the start of a sub-step.
// Returns false when it is held (two pushing surfaces with independent normals).
template <class T>
bool resting_state(const Particle<T>& q, Kinematics<T>& s, Slide<T>& sl, int& slid_on) {
    const Plan<T>& p = q.p;
    const double touch = touch_distance<T>(q.scale);
    int pushing = 0;
    T n1x = T(0), n1y = T(0);
    const int first = p.ground ? kGround : 0;
    for (int j = first; j < int(p.obstacles.size()); ++j) {
        if (gap_above(q, j, s, touch) || !(std::fabs(gap_of(q, j, s)) <= touch)) continue;
        T nx, ny;
        normal_of(q, j, s, nx, ny);
        const T vn = s.vx * nx + s.vy * ny;
        if (!(std::fabs(double(vn)) < kRestSpeed)) continue;
        const T tx = s.vx - vn * nx, ty = s.vy - vn * ny;
        const ForceXY<T> f = particle_force(p, q.i, tx, ty);
        // Normal acceleration of the gap: a·n, plus |v_t|²/rho on the outside of a circle.
        double an = double(f.x * nx + f.y * ny) / double(p.props.mass[q.i]);
        if (j != kGround) an += double(tx * tx + ty * ty) / double(contact_reach(q, j));
        if (!(an < 0.0)) continue;
        if (pushing == 1 && std::fabs(double(n1x * ny - n1y * nx)) > 1e-9) {
            s.vx = s.vy = T(0);
            return false;
        }
        if (pushing == 0) {
            s.vx = tx;
            s.vy = ty;
            place_on(q, j, s);
            sl = {true, nx, ny};
            n1x = nx;
            n1y = ny;
            slid_on = j;
        }
        pushing = pushing == 0 ? 1 : pushing;
    }
    return true;
}

template <class T>
Kinematics<T> split_particle(World<T>& w, const Particle<T>& q, Kinematics<T> s, double t, T h) {
    const Plan<T>& p = q.p;
    const int first = p.ground ? kGround : 0;
    const int last = int(p.obstacles.size());
    T left = h;
    double done = 0.0;
    int contacts = 0;
    int on = kNone;  // surface the particle was just put on
    while (true) {
        Slide<T> sl;
        int slid_on = kNone;
        if (!resting_state(q, s, sl, slid_on)) return s;  // held in a corner
        if (slid_on != kNone) on = slid_on;
        // Contacts already at the start of the sub-step (spawned inside, wrapped in): put
        // back on the surface and given the impulse.
        for (int j = first; j < last && contacts < kMaxSplitContacts; ++j) {
            if (j == on || j == slid_on || gap_of(q, j, s) > 0.0) continue;
            T nx, ny;
            normal_of(q, j, s, nx, ny);
            if (!(s.vx * nx + s.vy * ny < T(0))) continue;
            place_on(q, j, s);  // back onto the surface, as the discrete and swept tests do
            respond(w, q, j, s, t + done);
            on = j;
            ++contacts;
        }
        if (!(left > T(0))) return s;
        if (contacts >= kMaxSplitContacts) return advance_particle(p, q.i, q.kind, s, left, sl);
        const PositionPolynomial pp = position_polynomial(p, q.i, q.kind, s, sl);
        double best = NAN;
        int target = kNone;
        std::optional<Kinematics<T>> end;
        // No contact beyond reach: the path over the sub-step stays within |v| s + |c2| s² of
        // its start (the polynomial's bound; doubled where it is only an expansion).
        const double vx = double(s.vx), vy = double(s.vy), ls = double(left);
        const double reach = (pp.exact ? 1.000001 : 2.0) *
                                 (std::sqrt(vx * vx + vy * vy) * ls + std::sqrt(pp.c2x * pp.c2x + pp.c2y * pp.c2y) * ls * ls) +
                             1e-12;
        for (int j = first; j < last; ++j) {
            if (j == slid_on) continue;  // held on it: it cannot be entered
            const double u = entry_time(q, j, s, sl, pp, j == on, ls, reach, end);
            if (!std::isnan(u) && !(u >= best)) {
                best = u;
                target = j;
            }
        }
        if (target == kNone) {
            s = end ? *end : advance_particle(p, q.i, q.kind, s, left, sl);
            if (sl.on && slid_on != kGround) {  // back onto the curved surface it slides on
                place_on(q, slid_on, s);
                T nx, ny;
                normal_of(q, slid_on, s, nx, ny);
                const T vn = s.vx * nx + s.vy * ny;
                s.vx -= vn * nx;
                s.vy -= vn * ny;
            }
            return s;
        }
        const T u = std::min(static_cast<T>(best), left);
        s = advance_particle(p, q.i, q.kind, s, u, sl);
        left -= u;
        done += double(u);
        place_on(q, target, s);
        respond(w, q, target, s, t + done);
        on = target;
        if (++contacts >= kMaxSplitContacts) {
            // The cascade is cut: the particle rests on this surface for the rest of the step.
            T nx, ny;
            normal_of(q, target, s, nx, ny);
            const T vn = s.vx * nx + s.vy * ny;
            s.vx -= vn * nx;
            s.vy -= vn * ny;
            return advance_particle(p, q.i, q.kind, s, left, Slide<T>{true, nx, ny});
        }
    }
}

}  // namespace

template <class T>
void split_step(World<T>& w, IntegratorKind kind, double t, T h) {
    const Plan<T>& p = *w.plan;
    State<T>& st = w.state;
    const double scale = std::max(p.world.width, p.world.height);
    for (std::size_t i = 0; i < st.size(); ++i) {
        const Particle<T> q{p, i, kind, scale};
        const Kinematics<T> out = split_particle(w, q, Kinematics<T>{st.x[i], st.y[i], st.vx[i], st.vy[i]}, t, h);
        st.x[i] = out.x;
        st.y[i] = out.y;
        st.vx[i] = out.vx;
        st.vy[i] = out.vy;
    }
}

template void split_step(World<float>&, IntegratorKind, double, float);
template void split_step(World<double>&, IntegratorKind, double, double);

}  // namespace eulerlab
