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
// The corner's impulse passes and projections, and the normal speed below which a surface
// is not approached (rounding of a velocity already made tangent): the reference's
// (reference/contact_resolution.cpp).
constexpr int kCornerPasses = 1000;
constexpr int kProjectionPasses = 64;
constexpr double kApproach = 1e-12;  // m/s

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
    const ObstacleGrid<T>* grid;  // its box bounds every obstacle's shell (null: not used)
};

template <class T>
T contact_reach(const Particle<T>& q, int target) {
    return q.p.props.radius[q.i] + q.p.obstacles.radius[std::size_t(target)];
}

// The contact shell's thickness (m): an obstacle's overlap tolerance; the ground has none.
template <class T>
double shell_of(const Particle<T>& q, int target) {
    return target == kGround ? 0.0 : double(q.p.obstacles.tolerance[std::size_t(target)]);
}

// Gap to the surface (shell = 0) or to the contact shell (shell = its thickness).
template <class T>
double gap_of(const Particle<T>& q, int target, const Kinematics<T>& s, double shell = 0.0) {
    if (target == kGround) return double(s.y - (q.p.ground->y + q.p.props.radius[q.i])) - shell;
    const std::size_t k = std::size_t(target);
    const double dx = double(s.x) - double(q.p.obstacles.cx[k]), dy = double(s.y) - double(q.p.obstacles.cy[k]);
    return std::sqrt(dx * dx + dy * dy) - (double(contact_reach(q, target)) + shell);
}

// Is the gap surely above `limit`? A test on the squared distance, without the root,
// because most surfaces are far from most particles.
template <class T>
bool gap_above(const Particle<T>& q, int target, const Kinematics<T>& s, double limit, double shell = 0.0) {
    if (target == kGround) return gap_of(q, target, s, shell) > limit;
    const std::size_t k = std::size_t(target);
    const double dx = double(s.x) - double(q.p.obstacles.cx[k]), dy = double(s.y) - double(q.p.obstacles.cy[k]);
    const double far = double(contact_reach(q, target)) + shell + limit;
    return far > 0.0 && dx * dx + dy * dy > 1.0000001 * far * far;
}

// gap_of(q, target, s, shell) > 0, cheaply for the many far surfaces. gap_above with
// limit 0 is true only when |p - c|² > 1.0000001·rho² (rho = R + r + shell > 0), so the
// rounded root is at least rho·(1 + 4.9e-8)·(1 - 2^-53) > rho and the rounded difference
// gap_of computes from the same rho is > 0: the root is taken only where that can fail.
template <class T>
bool outside_shell(const Particle<T>& q, int target, const Kinematics<T>& s, double shell) {
    return gap_above(q, target, s, 0.0, shell) || gap_of(q, target, s, shell) > 0.0;
}

// Which obstacles a loop testing gap_above(q, j, s, limit, shell_j) (limit >= 0) must
// look at from s: grid_candidates (sim/obstacle_grid.h) with reach 1.000001·limit, so
// that every obstacle skipped passes that test.
// Outside the grid's box by d in x or y, p is farther than d from every shell the box
// bounds, (R_j + r_max + max(tol_j, 0))·(1 + 1e-4) >= (R_j + r + tol_j)·(1 + 1e-4), so
//   |p - c_j| >= d + (R_j + r + tol_j)·(1 + 1e-4) - 4e-16·(|p| + |c_j|)  (the box's rounding)
// and d > 1.000001·limit + 1e-12·(|x| + |y|) makes that more than
//   (R_j + r + tol_j + limit)·(1 + 1e-6) = far_j·(1 + 1e-6),
// beyond gap_above's far_j·sqrt(1.0000001) and its own rounding; far_j > 0 because
// r > 0, R_j > 0 and tol_j >= 0 (scene validation), checked for the particle (split_step
// gives no grid otherwise) and trusted for the obstacles as the box itself does.
// Inside the box, when the disc of radius 1.000001·limit + m around p lies in p's cell,
// an obstacle not listed there is farther from the cell than its shell plus the grid's
// slack, so, by the segment from p to c_j leaving the cell,
//   |p - c_j| >= dist(c_j, cell) + dist(p, cell's edge) > (R_j + r + tol_j)·(1 + 1e-4) + 1.000001·limit,
// the bound above. The choice holds for one position (a loop's s changes only at a
// contact, and the choice is then made again).
// One choice serves the loops of a particle's step (resting_state's, the shells' at a
// sub-step's start, the entries'): made for a limit, it serves every smaller one at the
// same position. gap_above(q, j, s, L, shell) implies it for any 0 <= l <= L (far_j
// shrinks and stays > 0), so what it skips the smaller loop's choice skips too, and an
// obstacle it lists that the smaller choice would skip fails that loop's own test there
// as well (each loop tests gap_above with its limit first, or outside_shell, before
// acting on an obstacle): the loop acts on the same obstacles in the same order.
template <class T>
struct ObstacleChoice {
    bool made = false;
    T x = T(0), y = T(0);
    double limit = 0.0;
    GridCandidates near;
};

// The choice for s and `limit` in ch, made again only when ch does not serve them.
template <class T>
[[gnu::noinline]] void remake_choice(const Particle<T>& q, const Kinematics<T>& s, double limit, ObstacleChoice<T>& ch) {
    ch = {true, s.x, s.y, limit, grid_candidates(*q.grid, s.x, s.y, 1.000001 * limit)};
}

template <class T>
void choose_obstacles(const Particle<T>& q, const Kinematics<T>& s, double limit, ObstacleChoice<T>& ch) {
    if (!ch.made || !(s.x == ch.x && s.y == ch.y) || !(limit <= ch.limit)) remake_choice(q, s, limit, ch);
}

template <class T>
inline int next_obstacle(const Particle<T>& q, const Kinematics<T>& s, double limit, int after, ObstacleChoice<T>& ch) {
    if (!q.grid) return after + 1;
    choose_obstacles(q, s, limit, ch);
    if (ch.near.every) return after + 1;
    for (const std::uint32_t* e = ch.near.list; e != ch.near.end; ++e)
        if (int(*e) > after) return int(*e);
    return int(q.p.obstacles.size());
}

// d|p - c|/dt times |p - c|: the sign of the particle's normal velocity towards obstacle
// `target` (> 0 moving away).
template <class T>
double radial_rate(const Particle<T>& q, int target, const Kinematics<T>& s) {
    const std::size_t k = std::size_t(target);
    const double dx = double(s.x) - double(q.p.obstacles.cx[k]), dy = double(s.y) - double(q.p.obstacles.cy[k]);
    return dx * double(s.vx) + dy * double(s.vy);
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
                   bool on_surface, double* c, double shell = 0.0) {
    const double vx = double(s.vx), vy = double(s.vy);
    if (target == kGround) {
        c[0] = on_surface ? 0.0 : gap_of(q, target, s, shell);
        c[1] = vy;
        c[2] = pp.c2y;
        return 2;
    }
    const std::size_t k = std::size_t(target);
    const double dx = double(s.x) - double(q.p.obstacles.cx[k]), dy = double(s.y) - double(q.p.obstacles.cy[k]);
    const double rho = double(contact_reach(q, target)) + shell;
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

// The state after a sub-step of length u from s (a0: start_accel there); `end` caches
// the one after the whole sub-step (u = left), which every surface may ask for.
template <class T>
Kinematics<T> state_after(const Particle<T>& q, const Kinematics<T>& s, const Slide<T>& sl, const Accel<T>& a0,
                          double u, double left, std::optional<Kinematics<T>>& end) {
    if (u != left) return advance_particle(q.p, q.i, q.kind, s, T(u), sl, a0);
    if (!end) end = advance_particle(q.p, q.i, q.kind, s, T(left), sl, a0);
    return *end;
}

// Earliest entry into `target`'s surface (shell = 0) or contact shell (shell > 0) within
// (0, left]; NaN when none. A particle that starts inside the shell can only enter it
// after leaving it, which the polynomial shows (its turning inside is return_time's).
template <class T>
double entry_time(const Particle<T>& q, int target, const Kinematics<T>& s, const Slide<T>& sl, const Accel<T>& a0,
                  const PositionPolynomial& pp, bool on_surface, double left, double reach,
                  std::optional<Kinematics<T>>& end, double shell = 0.0) {
    if (!on_surface && gap_above(q, target, s, reach, shell)) return NAN;
    const double g0 = on_surface ? 0.0 : gap_of(q, target, s, shell);
    double c[5];
    const int n = gap_polynomial(q, target, s, pp, on_surface, c, shell);
    const PolyEntry e = first_entry(c, n, left);
    if (pp.exact || (shell > 0.0 && g0 < 0.0 && !e.found)) return e.found ? e.time : NAN;
    // The step itself: gap after one integrator step of length u.
    auto gap = [&](double u) {
        return gap_of(q, target, advance_particle(q.p, q.i, q.kind, s, T(u), sl, a0), shell);
    };
    double hi = NAN, ghi = NAN;
    for (double u : {e.found ? e.time : NAN, left}) {
        if (std::isnan(u)) continue;
        const double g = gap_of(q, target, state_after(q, s, sl, a0, u, left, end), shell);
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

// The book's test s <= tol with v·n < 0 inside obstacle `target`'s contact shell: for a
// particle that starts the sub-step inside the shell (0 < |p - c| - r - R < tol) moving
// out, the first time in (0, left] at which it turns towards the obstacle (v·n from > 0
// to <= 0 on the integrator's own state) while still inside; NaN when it leaves the shell
// first or does not turn. The reference's re-approach root (reference/particle_problem.h).
// The path's distance is monotone between the critical points of its squared-distance
// quartic, so v·n is sampled at the middle and the end of each such piece; the first
// sample that turned brackets the turn with the one before, narrowed on the step itself.
template <class T>
double return_time(const Particle<T>& q, int target, const Kinematics<T>& s, const Slide<T>& sl, const Accel<T>& a0,
                   const PositionPolynomial& pp, double shell, double left, std::optional<Kinematics<T>>& end) {
    double c[5];
    gap_polynomial(q, target, s, pp, false, c, shell);
    const double slope[4] = {c[1], 2.0 * c[2], 3.0 * c[3], 4.0 * c[4]};
    double cuts[4];
    const int n = poly_roots(slope, 3, 0.0, left, cuts);
    cuts[n] = left;
    double lo = 0.0, rlo = radial_rate(q, target, s), hi = NAN, rhi = NAN;
    double from = 0.0;
    for (int k = 0; k <= n && std::isnan(hi); ++k) {
        for (double u : {0.5 * (from + cuts[k]), cuts[k]}) {
            const Kinematics<T> x = state_after(q, s, sl, a0, u, left, end);
            if (!(gap_of(q, target, x, shell) < 0.0)) return NAN;  // out of the shell first
            const double r = radial_rate(q, target, x);
            if (!(r > 0.0)) {
                hi = u;
                rhi = r;
                break;
            }
            lo = u;
            rlo = r;
        }
        from = cuts[k];
    }
    if (std::isnan(hi)) return NAN;
    if (!(rlo > 0.0)) return lo;  // not moving out at the start (a zero normal speed's rounding)
    auto rate = [&](double u) { return radial_rate(q, target, advance_particle(q.p, q.i, q.kind, s, T(u), sl, a0)); };
    return secant_entry(rate, lo, rlo, hi, rhi);
}

// The velocity change along the normal of an impact at normal speed vn < 0: J/m.
template <class T>
T impulse_per_mass(const Particle<T>& q, int target, T vn) {
    const Plan<T>& p = q.p;
    const T inv_m = p.props.inv_mass[q.i];
    const T J = target == kGround ? -vn * (p.ground->restitution + T(1)) * p.props.mass[q.i]
                                  : contact_impulse(vn, p.obstacles.restitution[std::size_t(target)], inv_m,
                                                    p.obstacles.inv_mass[std::size_t(target)]);
    return J * inv_m;
}

template <class T>
void respond(World<T>& w, const Particle<T>& q, int target, Kinematics<T>& s, double t) {
    T nx, ny;
    normal_of(q, target, s, nx, ny);
    const T vn = s.vx * nx + s.vy * ny;
    if (!(vn < T(0))) return;
    if (double(vn) > -kRestSpeed) {  // a touch, not an impact (e.g. a tangent pass): the rest rule
        s.vx -= vn * nx;
        s.vy -= vn * ny;
        return;
    }
    const T dv = impulse_per_mass(q, target, vn);
    s.vx += nx * dv;
    s.vy += ny * dv;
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


// The point nearest s where the surfaces of a and b meet (a, b: obstacles or the ground);
// false when they do not meet.
template <class T>
bool corner_of(const Particle<T>& q, int a, int b, const Kinematics<T>& s, double& x, double& y) {
    if (b == kGround) std::swap(a, b);
    const std::size_t kb = std::size_t(b);
    const double cbx = double(q.p.obstacles.cx[kb]), cby = double(q.p.obstacles.cy[kb]);
    const double rb = double(contact_reach(q, b));
    if (a == kGround) {  // the line y = G + r against circle b
        y = double(q.p.ground->y) + double(q.p.props.radius[q.i]);
        const double h2 = rb * rb - (y - cby) * (y - cby);
        if (!(h2 >= 0.0)) return false;
        x = cbx + std::copysign(std::sqrt(h2), double(s.x) - cbx);
        return true;
    }
    const std::size_t ka = std::size_t(a);
    const double cax = double(q.p.obstacles.cx[ka]), cay = double(q.p.obstacles.cy[ka]);
    const double ra = double(contact_reach(q, a));
    const double ux = cbx - cax, uy = cby - cay, d = std::sqrt(ux * ux + uy * uy);
    if (!(d > 0.0)) return false;
    const double along = (ra * ra - rb * rb + d * d) / (2.0 * d), h2 = ra * ra - along * along;
    if (!(h2 >= 0.0)) return false;
    // The side of the line of centres the particle is on.
    const double side = (double(s.x) - cax) * -uy + (double(s.y) - cay) * ux;
    const double h = std::copysign(std::sqrt(h2), side) / d;
    x = cax + along * ux / d - h * uy;
    y = cay + along * uy / d + h * ux;
    return true;
}

// A contact on `target` that leaves the particle in the contact shell of another surface
// that it approaches, before target's impulse or after it (a notch between two obstacles,
// or an obstacle and the ground), is a contact on both at once, as the reference
// resolves simultaneous contacts: the particle is put on the
// corner where the two surfaces meet, and the impulses of every approaching surface are
// computed from the same velocity, added, and repeated until neither approaches (at most
// kCornerPasses times, then the approaching parts are projected away); a surface left
// with a normal speed below kRestSpeed gets zero normal velocity. Returns false (nothing
// done) when there is no such second surface.
template <class T>
bool corner_contact(World<T>& w, const Particle<T>& q, int target, Kinematics<T>& s, double t) {
    const int first = q.p.ground ? kGround : 0;
    // The velocity after target's impulse alone: a second surface approached before or
    // after it is hit at the same instant.
    T tx, ty;
    normal_of(q, target, s, tx, ty);
    const T tvn = s.vx * tx + s.vy * ty;
    const T tdv = double(tvn) < -kRestSpeed ? impulse_per_mass(q, target, tvn) : tvn < T(0) ? -tvn : T(0);
    const T wx = s.vx + tx * tdv, wy = s.vy + ty * tdv;
    int other = kNone;
    for (int j = first; j < int(q.p.obstacles.size()) && other == kNone; ++j) {
        if (j == target || outside_shell(q, j, s, shell_of(q, j))) continue;
        T nx, ny;
        normal_of(q, j, s, nx, ny);
        if (s.vx * nx + s.vy * ny < T(0) || wx * nx + wy * ny < T(0)) other = j;
    }
    double x, y;
    if (other == kNone || !corner_of(q, target, other, s, x, y)) return false;
    s.x = T(x);
    s.y = T(y);
    const int pair[2] = {target, other};
    T nx[2], ny[2];
    double vn_in[2] = {0.0, 0.0};
    for (int c = 0; c < 2; ++c) normal_of(q, pair[c], s, nx[c], ny[c]);
    auto vn = [&](int c) { return s.vx * nx[c] + s.vy * ny[c]; };
    for (int pass = 0; pass < kCornerPasses; ++pass) {
        T dvx = T(0), dvy = T(0);
        bool any = false;
        for (int c = 0; c < 2; ++c) {
            const T v = vn(c);
            if (!(double(v) < -kApproach)) continue;
            if (vn_in[c] == 0.0) vn_in[c] = double(v);
            const T dv = impulse_per_mass(q, pair[c], v);
            dvx += nx[c] * dv;
            dvy += ny[c] * dv;
            any = true;
        }
        if (!any) break;
        s.vx += dvx;
        s.vy += dvy;
    }
    for (int pass = 0; pass < kProjectionPasses; ++pass)
        for (int c = 0; c < 2; ++c)
            if (const T v = vn(c); v < T(0)) {
                s.vx -= v * nx[c];
                s.vy -= v * ny[c];
            }
    if (vn(0) < T(0) || vn(1) < T(0)) s.vx = s.vy = T(0);
    for (int c = 0; c < 2; ++c)  // the rest rule
        if (const T v = vn(c); std::fabs(double(v)) < kRestSpeed) {
            s.vx -= v * nx[c];
            s.vy -= v * ny[c];
        }
    if (w.record_events)
        for (int c = 0; c < 2; ++c)
            if (vn_in[c] < -kRestSpeed)  // slower approaches are touches, as in respond
                w.events.push_back({t, q.i, pair[c] == kGround ? EventKind::ground : EventKind::obstacle, pair[c],
                                    vn_in[c], double(vn(c))});
    return true;
}

// A contact on `target` at time t: the particle is moved onto its surface (in from the
// shell), then the impulse, or the corner's impulses when it is in another shell too.
template <class T>
void make_contact(World<T>& w, const Particle<T>& q, int target, Kinematics<T>& s, double t) {
    place_on(q, target, s);
    if (!corner_contact(w, q, target, s, t)) respond(w, q, target, s, t);
}

// Which surface the particle slides on (or whether it is held) at the start of a sub-step.
// Returns false when it is held: two pushing surfaces with independent normals, or one
// pushing surface along which the particle would slide into a second one it touches (a
// notch: the reference's consistent set of reactions is then the pair).
template <class T>
bool resting_state(const Particle<T>& q, Kinematics<T>& s, Slide<T>& sl, int& slid_on, ObstacleChoice<T>& near) {
    const Plan<T>& p = q.p;
    const double touch = touch_distance<T>(q.scale);
    int pushing = 0;
    T n1x = T(0), n1y = T(0);
    constexpr int kLeaning = 4;
    T lean_x[kLeaning], lean_y[kLeaning];  // touched, slow, not pushed into
    int leaning = 0;
    const int first = p.ground ? kGround : 0;
    // The obstacles that can be touched, from s as it is when each is looked at.
    for (int j = first == kGround ? kGround : next_obstacle(q, s, touch, -1, near); j < int(p.obstacles.size());
         j = next_obstacle(q, s, touch, j, near)) {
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
        if (!(an < 0.0)) {
            if (leaning < kLeaning) {
                lean_x[leaning] = nx;
                lean_y[leaning++] = ny;
            }
            continue;
        }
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
    if (pushing == 1 && leaning > 0) {
        // The force left once the slid-on surface takes its inward part.
        ForceXY<T> f = particle_force(p, q.i, s.vx, s.vy);
        const T fn = f.x * n1x + f.y * n1y;
        f.x -= fn * n1x;
        f.y -= fn * n1y;
        for (int k = 0; k < leaning; ++k) {
            if (!(std::fabs(double(n1x * lean_y[k] - n1y * lean_x[k])) > 1e-9)) continue;
            const T vn = s.vx * lean_x[k] + s.vy * lean_y[k];
            if (double(f.x * lean_x[k] + f.y * lean_y[k]) < 0.0 || double(vn) < 0.0) {
                s.vx = s.vy = T(0);
                return false;
            }
        }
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
    ObstacleChoice<T> near;  // the obstacles near s, for the loops below and resting_state's
    while (true) {
        Slide<T> sl;
        int slid_on = kNone;
        if (!resting_state(q, s, sl, slid_on, near)) return s;  // held in a corner
        if (slid_on != kNone) on = slid_on;
        // Contacts already at the start of the sub-step (spawned inside the surface or its
        // shell, wrapped in): put on the surface and given the impulse.
        // The surfaces whose shell it can be in, from s as it is when each is looked at.
        for (int j = first == kGround ? kGround : next_obstacle(q, s, 0.0, -1, near);
             j < last && contacts < kMaxSplitContacts; j = next_obstacle(q, s, 0.0, j, near)) {
            if (j == on || j == slid_on || outside_shell(q, j, s, shell_of(q, j))) continue;
            T nx, ny;
            normal_of(q, j, s, nx, ny);
            if (!(s.vx * nx + s.vy * ny < T(0))) continue;
            make_contact(w, q, j, s, t + done);  // onto the surface, as the discrete and swept tests do
            on = j;
            ++contacts;
        }
        if (!(left > T(0))) return s;
        if (contacts >= kMaxSplitContacts) return advance_particle(p, q.i, q.kind, s, left, sl);
        const Accel<T> a0 = start_accel(p, q.i, s, sl);  // every step of this sub-step starts here
        const PositionPolynomial pp = position_polynomial(p, q.kind, a0);
        double best = NAN;
        int target = kNone;
        std::optional<Kinematics<T>> end;
        // No contact beyond reach: the path over the sub-step stays within |v| s + |c2| s² of
        // its start (the polynomial's bound; doubled where it is only an expansion).
        const double vx = double(s.vx), vy = double(s.vy), ls = double(left);
        const double reach = (pp.exact ? 1.000001 : 2.0) *
                                 (std::sqrt(vx * vx + vy * vy) * ls + std::sqrt(pp.c2x * pp.c2x + pp.c2y * pp.c2y) * ls * ls) +
                             1e-12;
        // The obstacles within reach, and the surface just left (whose entry is searched
        // without the reach test).
        const auto next = [&](int j) {
            const int n = next_obstacle(q, s, reach, j, near);
            return on > j && on < n ? on : n;
        };
        for (int j = first == kGround ? kGround : next(-1); j < last; j = next(j)) {
            if (j == slid_on) continue;  // held on it: it cannot be entered
            const double shell = shell_of(q, j);
            // Beyond reach: entry_time would return NaN at once (its first test), and the
            // particle is outside the shell (gap_above with reach >= 0 implies it with 0,
            // far >= rho), so neither return_time nor the surface's entry is asked for.
            // Skipped here, a far surface costs this test and no call.
            if (!(j == on && shell == 0.0) && gap_above(q, j, s, reach, shell)) continue;
            double u = entry_time(q, j, s, sl, a0, pp, j == on && shell == 0.0, ls, reach, end, shell);
            if (shell > 0.0 && !gap_above(q, j, s, 0.0, shell) && gap_of(q, j, s, shell) < 0.0) {
                // Inside the shell: the turn towards the obstacle, and (should the sampled
                // turn be missed) the surface itself.
                for (const double v : {return_time(q, j, s, sl, a0, pp, shell, ls, end),
                                       entry_time(q, j, s, sl, a0, pp, j == on, ls, reach, end)})
                    if (!std::isnan(v) && !(v >= u)) u = v;
            }
            if (!std::isnan(u) && !(u >= best)) {
                best = u;
                target = j;
            }
        }
        if (target == kNone) {
            s = end ? *end : advance_particle(p, q.i, q.kind, s, left, sl, a0);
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
        s = advance_particle(p, q.i, q.kind, s, u, sl, a0);
        left -= u;
        done += double(u);
        make_contact(w, q, target, s, t + done);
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
        const bool boxed = w.grid && !w.grid->empty() && p.props.radius[i] > T(0);
        const Particle<T> q{p, i, kind, scale, boxed ? w.grid.get() : nullptr};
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
