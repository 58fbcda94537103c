#include "reference/merged_roots.h"

namespace eulerlab {

namespace {

constexpr int kG = 0, kT = 1, kH = 2, kLift = 3, kShells = 5;  // merged layout

bool eligible(const ParticleProblem& p, int b) { return !p.masked[b] && !p.merged_out[b]; }

}  // namespace

int merged_root_count(int boundary_count, bool shells) { return kShells + (shells ? boundary_count : 0); }

std::vector<int> merged_root_directions(int boundary_count, bool shells) {
    std::vector<int> dir(merged_root_count(boundary_count, shells), -1);
    dir[kT] = +1;
    return dir;
}

bool particle_roots_merged(ParticleProblem& p, double t, const double* y, double* g) {
    ++p.root_calls;
    const int nb = p.boundary_count();
    double g_min = 1.0;
    int arg = -1;
    const auto consider = [&](int b, double value) {
        if (arg < 0 || value < g_min) {
            g_min = value;
            arg = b;
        }
    };
    for (int b : p.merged_others) consider(b, boundary_value(p, b, y));
    for (int b : p.merged_obstacles) {
        const double px = p.ax[b] + y[0], py = p.ay[b] + y[1];
        const double d2 = px * px + py * py;
        if (arg >= 0) {
            // An obstacle whose centre is farther than rho + G (+ 1 um, far above the
            // rounding of either form of the gap) cannot be the minimum: no square root.
            const double reach = p.shell[b] + g_min + 1e-6;
            if (reach > 0.0 && d2 > reach * reach) continue;
        }
        consider(b, obstacle_gap(p, b, y, std::sqrt(d2)));
    }
    if (p.shells) {
        for (int b = 0; b < nb; ++b) {
            g[kShells + b] = 1.0;
            if (p.shell_masked[b]) continue;
            double rate = 0.0;
            if (boundary_and_rate(p, b, y, rate) < 0.0) g[kShells + b] = rate;  // as in particle_roots
        }
    }
    g[kG] = g_min;
    g[kT] = arg >= 0 && g_min < p.turning_gate && !p.turning_masked[arg] ? turning_value(p, arg, y) : 1.0;
    g[kH] = 1.0;
    for (std::size_t k = 0; k < p.merged_inside.size(); ++k) {
        const double value = boundary_value(p, p.merged_inside[k], y);
        if (k == 0 || value < g[kH]) g[kH] = value;
    }
    liftoff_values(p, y, g + kLift);
    return roots_finite(p, t, y, g, merged_root_count(nb, p.shells));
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
    if (merged[kH] != 0)
        for (int b : p.merged_inside)
            if (boundary_value(p, b, y) <= 0.0) full[b] = -1;
    full[2 * nb] = merged[kLift];
    full[2 * nb + 1] = merged[kLift + 1];
    if (p.shells)
        for (int b = 0; b < nb; ++b) full[p.shell_root(b)] = merged[kShells + b];
}

}  // namespace eulerlab
