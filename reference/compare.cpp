#include "reference/compare.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace eulerlab {

namespace {

double axis_difference(double a, double b, bool wraps, double size) {
    const double d = a - b;
    return wraps ? std::remainder(d, size) : d;
}

void check_comparable(const Trajectory& a, const Trajectory& b) {
    if (a.t.size() != b.t.size() || a.samples.size() != a.t.size() || b.samples.size() != b.t.size())
        throw std::invalid_argument("compare: the runs have different numbers of samples");
    for (std::size_t k = 0; k < a.t.size(); ++k) {
        if (std::fabs(a.t[k] - b.t[k]) > 1e-9)
            throw std::invalid_argument("compare: the runs are sampled at different times");
        if (a.samples[k].size() != b.samples[k].size())
            throw std::invalid_argument("compare: the runs have different particle counts");
    }
}

}  // namespace

double position_difference(const State<double>& a, const State<double>& b, std::size_t i, const WorldDef& world) {
    return std::hypot(axis_difference(a.x[i], b.x[i], world.wrap_x, world.width),
                      axis_difference(a.y[i], b.y[i], world.wrap_y, world.height));
}

TrajectoryError compare_trajectories(const Trajectory& a, const Trajectory& b, const WorldDef& world) {
    check_comparable(a, b);
    TrajectoryError out;
    double sum_sq = 0.0;
    for (std::size_t k = 0; k < a.t.size(); ++k) {
        const State<double>& sa = a.samples[k];
        const State<double>& sb = b.samples[k];
        for (std::size_t i = 0; i < sa.size(); ++i) {
            const double dp = position_difference(sa, sb, i, world);
            const double dv = std::hypot(sa.vx[i] - sb.vx[i], sa.vy[i] - sb.vy[i]);
            out.max_position_error = std::max(out.max_position_error, dp);
            out.max_velocity_error = std::max(out.max_velocity_error, dv);
            if (k + 1 == a.t.size()) out.final_position_error = std::max(out.final_position_error, dp);
            sum_sq += dp * dp;
            ++out.samples;
        }
    }
    if (out.samples > 0) out.rms_position_error = std::sqrt(sum_sq / static_cast<double>(out.samples));
    return out;
}

namespace {

struct FirstImpact {
    double t = std::numeric_limits<double>::infinity();
    int target = 0;
    bool any = false;
};

std::vector<FirstImpact> first_impacts(const EventLog& log, std::size_t n, std::size_t& impacts, std::size_t& wraps) {
    std::vector<FirstImpact> first(n);
    impacts = wraps = 0;
    for (const ImpactEvent& e : log) {
        if (e.kind == EventKind::wrap) {
            ++wraps;
            continue;
        }
        ++impacts;
        if (e.id >= n) continue;
        FirstImpact& f = first[e.id];
        if (!f.any || e.t < f.t) f = {e.t, e.target, true};
    }
    return first;
}

}  // namespace

EventMatch match_events(const Trajectory& a, const Trajectory& b, std::size_t particle_count) {
    EventMatch m;
    const std::vector<FirstImpact> fa = first_impacts(a.events, particle_count, m.impacts_a, m.wraps_a);
    const std::vector<FirstImpact> fb = first_impacts(b.events, particle_count, m.impacts_b, m.wraps_b);
    double sum = 0.0;
    for (std::size_t i = 0; i < particle_count; ++i) {
        if (fa[i].any != fb[i].any) ++m.particles_unmatched;
        if (!fa[i].any || !fb[i].any) continue;
        ++m.particles_matched;
        const double dt = std::fabs(fa[i].t - fb[i].t);
        m.first_impact_time_error_max = std::max(m.first_impact_time_error_max, dt);
        sum += dt;
        if (fa[i].target != fb[i].target) ++m.first_target_mismatches;
    }
    if (m.particles_matched > 0) m.first_impact_time_error_mean = sum / static_cast<double>(m.particles_matched);
    return m;
}

ReferenceErrorEstimate reference_error_estimate(const Plan<double>& plan, const std::vector<double>& sample_times,
                                                const ReferenceOptions& opt, const ReferenceResult& first) {
    ReferenceErrorEstimate est;
    est.tight = opt;
    est.tight.rtol = std::max(opt.rtol / 100.0, 1e-14);
    est.tight.atol = opt.atol / 100.0;
    const ReferenceResult tight = integrate_reference(plan, sample_times, est.tight);
    const TrajectoryError e = compare_trajectories(first.trajectory, tight.trajectory, plan.world);
    est.max_position_error = e.max_position_error;
    est.max_velocity_error = e.max_velocity_error;
    est.tight_stats = tight.stats;
    return est;
}

}  // namespace eulerlab
