#include "reference/merged_roots.h"

#include <cmath>

namespace eulerlab {

namespace {

constexpr int kG = 0, kT = 1, kH = 2, kLift = 3, kShells = 5;  // merged layout

bool eligible(const ParticleProblem& p, int b) { return !p.masked[b] && !p.merged_out[b]; }

// G and T into g[kG], g[kT].
void merged_g_and_t(const ParticleProblem& p, const double* y, double* g) {
    double g_min = 1.0;
    double rate_min = 1.0;  // the rate of the boundary attaining g_min, turning_value's
    int arg = -1;
    for (const LinearBoundary& l : p.merged_lines) {
        const double value = l.offset + l.sign * y[l.axis];
        if (arg < 0 || value < g_min) {
            g_min = value;
            rate_min = l.sign * y[l.axis + 2];
            arg = l.b;
        }
    }
    // Obstacles, from the segment's copies of their offsets and shells, nearest first
    // (begin_segment): |p - c| >= |origin - c| - |d|, so once that bound minus rho exceeds
    // G (+ 1 um, far above the rounding of either side) no later obstacle can attain it.
    const double y0 = y[0], y1 = y[1];
    const double* ox = p.merged_ox.data();
    const double* oy = p.merged_oy.data();
    const double* rho = p.merged_rho.data();
    const double* near = p.merged_near.data();
    const std::size_t no = p.merged_obstacles.size();
    const double moved = no > 0 ? std::sqrt(y0 * y0 + y1 * y1) : 0.0;
    double arg_px = 0.0, arg_py = 0.0, arg_dist = -1.0;  // the minimising obstacle's, if one
    for (std::size_t k = 0; k < no; ++k) {
        if (arg >= 0 && near[k] - moved > g_min + 1e-6) break;
        const double px = ox[k] + y0, py = oy[k] + y1;
        const double d2 = px * px + py * py;
        if (arg >= 0) {
            // An obstacle whose centre is farther than rho + G (+ 1 um) cannot be the
            // minimum: no square root.
            const double reach = rho[k] + g_min + 1e-6;
            if (reach > 0.0 && d2 > reach * reach) continue;
        }
        const int b = p.merged_obstacles[k];
        const double dist = std::sqrt(d2);
        const double value = obstacle_gap(p, b, y, dist);
        // A tie goes to the lower index, as in a scan by index after the lines.
        if (arg < 0 || value < g_min || (value == g_min && arg_dist >= 0.0 && b < arg)) {
            g_min = value;
            arg = b;
            arg_px = px;
            arg_py = py;
            arg_dist = dist;
        }
    }
    // The rate as turning_value computes it.
    if (arg_dist >= 0.0) rate_min = arg_dist > 0.0 ? (arg_px * y[2] + arg_py * y[3]) / arg_dist : 0.0;
    g[kG] = g_min;
    g[kT] = arg >= 0 && g_min < p.turning_gate && !p.turning_masked[arg] ? rate_min : 1.0;
}

}  // namespace

int merged_root_count(int boundary_count, bool shells) { return kShells + (shells ? boundary_count : 0); }

std::vector<int> merged_root_directions(int boundary_count, bool shells) {
    std::vector<int> dir(merged_root_count(boundary_count, shells), -1);
    dir[kT] = +1;
    return dir;
}

bool merged_free_flight(const ParticleProblem& p) {
    if (p.active.n != 0 || !p.merged_inside.empty()) return false;
    if (p.shells)
        for (int b = 0; b < p.boundary_count(); ++b)
            if (!p.shell_masked[b]) return false;
    return true;
}

bool particle_roots_merged(ParticleProblem& p, double t, const double* y, double* g) {
    ++p.root_calls;
    const int nb = p.boundary_count();
    merged_g_and_t(p, y, g);
    if (p.shells) {
        for (int b = 0; b < nb; ++b) {
            g[kShells + b] = 1.0;
            if (p.shell_masked[b]) continue;
            double rate = 0.0;
            if (boundary_and_rate(p, b, y, rate) < 0.0) g[kShells + b] = rate;  // as in particle_roots
        }
    }
    g[kH] = 1.0;
    for (std::size_t k = 0; k < p.merged_inside.size(); ++k) {
        const double value = boundary_value(p, p.merged_inside[k], y);
        if (k == 0 || value < g[kH]) g[kH] = value;
    }
    liftoff_values(p, y, g + kLift);
    return roots_finite(p, t, y, g, merged_root_count(nb, p.shells));
}

bool particle_roots_free_flight(ParticleProblem& p, double t, const double* y, double* g) {
    ++p.root_calls;
    merged_g_and_t(p, y, g);
    return roots_finite(p, t, y, g, kFreeFlightRoots);
}

void expand_merged_flags(const ParticleProblem& p, const double* y, const std::vector<int>& merged,
                         std::vector<int>& full) {
    const int nb = p.boundary_count();
    full.assign(static_cast<std::size_t>(p.root_count()), 0);
    int arg = -1;
    double g_min = 0.0;
    for (int b = 0; b < nb; ++b) {
        if (!eligible(p, b)) continue;
        double rate = 0.0;
        const double value = boundary_and_rate(p, b, y, rate);
        if (merged[kG] != 0 && value <= 0.0) full[b] = -1;
        if (arg < 0 || value < g_min) {
            g_min = value;
            arg = b;
        }
    }
    if (merged[kT] != 0 && arg >= 0) full[nb + arg] = merged[kT];
    if (merged.size() == kFreeFlightRoots) return;  // nothing else can have a root
    if (merged[kH] != 0)
        for (int b : p.merged_inside)
            if (boundary_value(p, b, y) <= 0.0) full[b] = -1;
    full[2 * nb] = merged[kLift];
    full[2 * nb + 1] = merged[kLift + 1];
    if (p.shells)
        for (int b = 0; b < nb; ++b) full[p.shell_root(b)] = merged[kShells + b];
}

}  // namespace eulerlab
