#include "reference/particle_problem.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "reference/loads.h"
#include "reference/reference.h"

namespace eulerlab {

namespace {

// A segment that starts this close to an obstacle's surface starts on it (the placement
// after an impact leaves |p - c| - rho within a few ulp of 0).
constexpr double kOnSurface = 1e-12;  // m

void record_failure(ParticleProblem& p, double t, const double* y, const char* what) {
    if (p.failed) return;  // keep the first one
    p.failed = true;
    p.fail_t = t;
    p.fail_what = std::string(what) + " at " + describe_state(t, absolute_state(p, y));
}

// Geometry of an active contact from the segment's offsets (no cancellation).
ContactGeometry active_geometry(const ParticleProblem& p, int contact, const double* y) {
    ContactGeometry g;
    if (contact == kGroundContact) return g;  // n = +y, kappa = 0, gap unused
    const int b = contact;  // obstacles are boundaries 0..K-1
    const double px = p.ax[b] + y[0];
    const double py = p.ay[b] + y[1];
    const double d = std::sqrt(px * px + py * py);
    g.gap = d - (p.plan->props.radius[p.id] + p.plan->obstacles.radius[b]);
    if (d > 0.0) {
        g.nx = px / d;
        g.ny = py / d;
        g.curvature = 1.0 / d;  // the particle's current circle: no drift of |p - c|
    }
    return g;
}

LinearBoundary linear_boundary(const ParticleProblem& p, int b) {
    LinearBoundary l;
    l.b = b;
    switch ((*p.boundaries)[b].kind) {
        case BoundaryKind::ground: l.axis = 1; l.offset = p.ay[b]; break;
        case BoundaryKind::x_high: l.axis = 0; l.offset = p.ax[b]; l.sign = -1.0; break;
        case BoundaryKind::x_low: l.axis = 0; l.offset = p.ax[b]; break;
        case BoundaryKind::y_high: l.axis = 1; l.offset = p.ay[b]; l.sign = -1.0; break;
        case BoundaryKind::y_low: l.axis = 1; l.offset = p.ay[b]; break;
        case BoundaryKind::obstacle: break;  // not a line
    }
    return l;
}

}  // namespace

// Obstacle boundary b's value, its distance from the contact shell, given
// dist = |p - c|. Near the segment's origin (|d| < rho): |p - c| - rho = (|p - c|² -
// rho²) / (|p - c| + rho), the numerator expanded around the origin, exact to the
// rounding of d. Farther, the expansion's terms grow as |d| |a| and cancel; the direct
// difference is then the more accurate (rounding ulp(|p - c|)).
double obstacle_gap(const ParticleProblem& p, int b, const double* y, double dist) {
    const double ax = p.ax[b], ay = p.ay[b], dx = y[0], dy = y[1];
    const double rho = p.shell[b];
    if (dx * dx + dy * dy < rho * rho) {
        const double num = p.c0[b] + dx * (2.0 * ax + dx) + dy * (2.0 * ay + dy);
        return num / (dist + rho);
    }
    return dist - rho;
}

std::string describe_state(double t, const ParticleState& s) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "t = %.17g s, x = %.17g, y = %.17g, vx = %.17g, vy = %.17g",
                  t, s.x, s.y, s.vx, s.vy);
    return buf;
}

ParticleProblem make_problem(const Plan<double>& plan, std::size_t id, const std::vector<Boundary>& boundaries,
                             double max_step, double t_end) {
    ParticleProblem p;
    p.plan = &plan;
    p.id = id;
    p.boundaries = &boundaries;
    const std::size_t nb = boundaries.size();
    p.ax.assign(nb, 0.0);
    p.ay.assign(nb, 0.0);
    p.c0.assign(nb, 0.0);
    p.origin_gap.assign(nb, 0.0);
    p.masked.assign(nb, 0);
    p.turning_masked.assign(nb, 0);
    p.merged_out.assign(nb, 0);
    p.merged_obstacles.reserve(nb);  // filled per segment without allocating
    p.merged_lines.reserve(nb);
    p.merged_ox.reserve(nb);
    p.merged_oy.reserve(nb);
    p.merged_rho.reserve(nb);
    p.merged_near.reserve(nb);
    p.merged_inside.reserve(nb);
    p.shell_masked.assign(nb, 1);
    p.shell.assign(nb, 0.0);
    p.shells = plan_has_shells(plan);
    for (std::size_t b = 0; b < nb; ++b)
        if (boundaries[b].kind == BoundaryKind::obstacle)
            p.shell[b] = contact_shell(plan, id, static_cast<std::size_t>(boundaries[b].contact));
    if (std::isfinite(max_step)) p.turning_gate = 2.0 * speed_bound(plan, id, t_end) * max_step;
    return p;
}

void begin_segment(ParticleProblem& p, const ParticleState& s, const ActiveSet& active, double* y0) {
    const Plan<double>& plan = *p.plan;
    const double r = plan.props.radius[p.id];
    p.x0 = s.x;
    p.y0 = s.y;
    p.active = active;
    const bool stuck = active.n == 2;  // held in a corner: v = 0, nothing turns
    bool on_ground = active.has(kGroundContact);
    for (int b = 0; b < p.boundary_count(); ++b) {
        const Boundary& bd = (*p.boundaries)[b];
        switch (bd.kind) {
            case BoundaryKind::obstacle: {
                const std::size_t k = static_cast<std::size_t>(bd.contact);
                const double ax = s.x - plan.obstacles.cx[k];
                const double ay = s.y - plan.obstacles.cy[k];
                const double rho = contact_shell(plan, p.id, k);
                p.ax[b] = ax;
                p.ay[b] = ay;
                const double d = std::sqrt(ax * ax + ay * ay);
                p.c0[b] = std::fabs(d - rho) <= kOnSurface ? 0.0 : (d - rho) * (d + rho);
                p.origin_gap[b] = d - rho;
                const bool in_shell = plan.obstacles.tolerance[k] > 0.0 && d - rho < 0.0;
                p.shell_masked[b] = !in_shell || stuck || active.has(bd.contact);
                break;
            }
            case BoundaryKind::ground: p.origin_gap[b] = p.ay[b] = s.y - (plan.ground->y + r); break;
            case BoundaryKind::x_high: p.origin_gap[b] = p.ax[b] = plan.world.width - s.x; break;
            case BoundaryKind::x_low: p.origin_gap[b] = p.ax[b] = s.x; break;
            case BoundaryKind::y_high: p.origin_gap[b] = p.ay[b] = plan.world.height - s.y; break;
            case BoundaryKind::y_low: p.origin_gap[b] = p.ay[b] = s.y; break;
        }
        const bool own = bd.is_contact() && active.has(bd.contact);
        const bool y_edge = bd.kind == BoundaryKind::y_high || bd.kind == BoundaryKind::y_low;
        p.masked[b] = own;
        // On the ground vy is identically zero: its y turning points would be a root
        // function that is zero everywhere.
        p.turning_masked[b] = own || stuck || (on_ground && y_edge);
        p.merged_out[b] = on_ground && y_edge;
    }
    y0[0] = 0.0;
    y0[1] = 0.0;
    y0[2] = s.vx;
    y0[3] = s.vy;
    // Below zero at the start (spawned inside): out of the merged boundary function.
    p.merged_obstacles.clear();
    p.merged_lines.clear();
    p.merged_ox.clear();
    p.merged_oy.clear();
    p.merged_rho.clear();
    p.merged_near.clear();
    p.merged_inside.clear();
    for (int b = 0; b < p.boundary_count(); ++b) {
        if (p.masked[b] || p.merged_out[b]) continue;
        if (boundary_value(p, b, y0) < 0.0) {
            p.merged_out[b] = 1;
            p.merged_inside.push_back(b);
            continue;
        }
        if ((*p.boundaries)[b].kind == BoundaryKind::obstacle) {
            p.merged_obstacles.push_back(b);
            continue;
        }
        p.merged_lines.push_back(linear_boundary(p, b));
    }
    // The obstacles nearest first, with contiguous copies for the merged root function.
    const std::vector<double>& near = p.origin_gap;
    std::sort(p.merged_obstacles.begin(), p.merged_obstacles.end(),
              [&](int a, int b) { return near[a] < near[b] || (near[a] == near[b] && a < b); });
    for (int b : p.merged_obstacles) {
        p.merged_ox.push_back(p.ax[b]);
        p.merged_oy.push_back(p.ay[b]);
        p.merged_rho.push_back(p.shell[b]);
        p.merged_near.push_back(near[b]);
    }
}

ParticleState absolute_state(const ParticleProblem& p, const double* y) {
    return {p.x0 + y[0], p.y0 + y[1], y[2], y[3]};
}

bool particle_rhs(ParticleProblem& p, double t, const double* y, double* dydt) {
    ++p.rhs_calls;
    const Plan<double>& plan = *p.plan;
    const double m = plan.props.mass[p.id];
    const double vx = y[2], vy = y[3];
    if (p.active.n == 2) {
        // Held in a corner: the reactions balance the force (checked by the lift-off roots).
        dydt[0] = dydt[1] = dydt[2] = dydt[3] = 0.0;
    } else {
        Force2 f = net_force(plan, p.id, vx, vy);
        if (p.active.n == 1) {
            const ContactGeometry g = active_geometry(p, p.active.contact[0], y);
            double N[2];
            reaction_forces(1, &g, m, vx, vy, f.x, f.y, N);
            f.x += N[0] * g.nx;
            f.y += N[0] * g.ny;
        }
        dydt[0] = vx;
        dydt[1] = vy;
        dydt[2] = f.x / m;
        dydt[3] = f.y / m;
    }
    for (int i = 0; i < 4; ++i) {
        if (!std::isfinite(dydt[i]) || !std::isfinite(y[i])) {
            record_failure(p, t, y, "non-finite right-hand side");
            return false;
        }
    }
    return true;
}

double boundary_value(const ParticleProblem& p, int b, const double* y) {
    const Boundary& bd = (*p.boundaries)[b];
    switch (bd.kind) {
        case BoundaryKind::obstacle: {
            const double px = p.ax[b] + y[0], py = p.ay[b] + y[1];
            return obstacle_gap(p, b, y, std::sqrt(px * px + py * py));
        }
        case BoundaryKind::ground: return p.ay[b] + y[1];
        case BoundaryKind::x_high: return p.ax[b] - y[0];
        case BoundaryKind::x_low: return p.ax[b] + y[0];
        case BoundaryKind::y_high: return p.ay[b] - y[1];
        case BoundaryKind::y_low: return p.ay[b] + y[1];
    }
    return 1.0;
}

double turning_value(const ParticleProblem& p, int b, const double* y) {
    const Boundary& bd = (*p.boundaries)[b];
    switch (bd.kind) {
        case BoundaryKind::obstacle: {
            // d|p - c|/dt = (p - c).v / |p - c|: a velocity, like the other entries.
            const double px = p.ax[b] + y[0];
            const double py = p.ay[b] + y[1];
            const double d = std::sqrt(px * px + py * py);
            return d > 0.0 ? (px * y[2] + py * y[3]) / d : 0.0;
        }
        case BoundaryKind::ground: return y[3];
        case BoundaryKind::x_high: return -y[2];
        case BoundaryKind::x_low: return y[2];
        case BoundaryKind::y_high: return -y[3];
        case BoundaryKind::y_low: return y[3];
    }
    return 1.0;
}

double boundary_and_rate(const ParticleProblem& p, int b, const double* y, double& rate) {
    if ((*p.boundaries)[b].kind != BoundaryKind::obstacle) {
        rate = turning_value(p, b, y);
        return boundary_value(p, b, y);
    }
    // One square root for the distance and its rate (turning_value's).
    const double px = p.ax[b] + y[0], py = p.ay[b] + y[1];
    const double dist = std::sqrt(px * px + py * py);
    rate = dist > 0.0 ? (px * y[2] + py * y[3]) / dist : 0.0;
    return obstacle_gap(p, b, y, dist);
}

void liftoff_values(const ParticleProblem& p, const double* y, double* g) {
    g[0] = g[1] = 1.0;
    if (p.active.n == 0) return;
    const Plan<double>& plan = *p.plan;
    const double m = plan.props.mass[p.id];
    ContactGeometry geo[2];
    for (int j = 0; j < p.active.n; ++j) geo[j] = active_geometry(p, p.active.contact[j], y);
    const Force2 f = p.active.n == 2 ? net_force(plan, p.id, 0.0, 0.0) : net_force(plan, p.id, y[2], y[3]);
    double N[2];
    reaction_forces(p.active.n, geo, m, y[2], y[3], f.x, f.y, N);
    for (int j = 0; j < p.active.n; ++j) g[j] = N[j] / m;
}

bool roots_finite(ParticleProblem& p, double t, const double* y, const double* g, int n) {
    for (int i = 0; i < n; ++i) {
        if (!std::isfinite(g[i])) {
            record_failure(p, t, y, "non-finite root (event) function");
            return false;
        }
    }
    return true;
}

bool particle_roots(ParticleProblem& p, double t, const double* y, double* g) {
    ++p.root_calls;
    const int nb = p.boundary_count();
    for (int b = 0; b < nb; ++b) {
        double rate = 0.0;
        const double value = boundary_and_rate(p, b, y, rate);
        g[b] = p.masked[b] ? 1.0 : value;
        if ((*p.boundaries)[b].kind == BoundaryKind::obstacle) {
            // The turning function gated by the distance (see particle_problem.h).
            g[nb + b] = p.turning_masked[b] || !(value < p.turning_gate) ? 1.0 : rate;
            // Outside the shell the re-approach function is 1: a maximum of the distance
            // out there is no contact, and a root that is not acted on costs a restart of
            // the step sequence (GSL: measured 9e-9 m of drift from one such root). It
            // jumps to the rate (< 0) only where the particle re-enters the shell, which
            // is the boundary's own event at the same time.
            if (p.shells) g[p.shell_root(b)] = p.shell_masked[b] || !(g[b] < 0.0) ? 1.0 : rate;
            continue;
        }
        g[nb + b] = p.turning_masked[b] ? 1.0 : rate;
        if (p.shells) g[p.shell_root(b)] = 1.0;  // only obstacles have a shell
    }
    liftoff_values(p, y, g + 2 * nb);
    return roots_finite(p, t, y, g, p.root_count());
}

bool plan_has_shells(const Plan<double>& plan) {
    for (std::size_t k = 0; k < plan.obstacles.size(); ++k)
        if (plan.obstacles.tolerance[k] > 0.0) return true;
    return false;
}

int root_function_count(int boundary_count, bool shells) { return (shells ? 3 : 2) * boundary_count + 2; }

std::vector<int> root_directions(int boundary_count, bool shells) {
    std::vector<int> dir(root_function_count(boundary_count, shells), -1);
    for (int b = 0; b < boundary_count; ++b) dir[boundary_count + b] = +1;
    return dir;
}

}  // namespace eulerlab
