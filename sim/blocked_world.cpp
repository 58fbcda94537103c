#include "sim/blocked_world.h"

#include <algorithm>

#include "sim/step.h"

namespace eulerlab {

int resolve_threads(int requested, std::size_t particles, IntegratorKind integrator) {
    if (integrator == IntegratorKind::substep) return 1;
    const std::size_t most = std::max<std::size_t>(1, particles);
    if (requested > 0) return static_cast<int>(std::min<std::size_t>(std::size_t(requested), most));
    const std::size_t by_size = std::max<std::size_t>(1, particles / auto_block_particles);
    return static_cast<int>(std::min<std::size_t>(std::size_t(machine_threads()), by_size));
}

template <class T>
BlockedWorld<T> make_blocked_world(const Plan<T>& plan, bool record_events, int threads) {
    BlockedWorld<T> bw;
    const std::size_t n = plan.particle_count();
    const std::size_t workers = std::clamp<std::size_t>(std::size_t(std::max(threads, 1)), 1, std::max<std::size_t>(n, 1));
    const bool one_step_size = plan.run.integrator == IntegratorKind::substep;
    const std::size_t by_cache = one_step_size ? 1 : (n + cache_block_particles - 1) / cache_block_particles;
    // A whole number of blocks per thread: with 5 blocks on 2 threads one thread steps 3
    // while the other waits after 2, and two threads run at most 5/3 of one.
    const std::size_t per_thread = (std::max(workers, by_cache) + workers - 1) / workers;
    const std::size_t blocks = std::min(per_thread * workers, std::max<std::size_t>(n, 1));
    for (std::size_t b = 0; b <= blocks; ++b) bw.first.push_back(n * b / blocks);
    if (blocks == 1) {
        bw.worlds.push_back(make_world(plan, record_events));
    } else {
        // One broadphase for all blocks: the whole plan's largest particle bounds each block's.
        const auto grid = std::make_shared<const ObstacleGrid<T>>(build_obstacle_grid(plan));
        for (std::size_t b = 0; b < blocks; ++b) {
            bw.plans.push_back(std::make_unique<Plan<T>>(slice_plan(plan, bw.first[b], bw.first[b + 1])));
            bw.worlds.push_back(make_world(*bw.plans.back(), record_events, grid));
        }
    }
    bw.threads = static_cast<int>(workers);
    if (workers > 1) bw.pool = std::make_unique<WorkerPool>(static_cast<int>(workers));
    bw.marks.resize(blocks);
    bw.bad_step.assign(blocks, -1);
    bw.bad.resize(blocks);
    return bw;
}

namespace {

// Events of steps [0, steps) of the chunk just run, block by block, into log: each
// step's events ordered by time, then id, a particle's own in the order its step made them.
template <class T>
void merge_events(BlockedWorld<T>& bw, long long steps, EventLog& log) {
    EventLog one_step;
    for (long long j = 0; j < steps; ++j) {
        one_step.clear();
        for (std::size_t b = 0; b < bw.size(); ++b) {
            const EventLog& ev = bw.worlds[b].events;
            const std::size_t from = j == 0 ? 0 : bw.marks[b][std::size_t(j - 1)];
            const std::size_t to = bw.marks[b][std::size_t(j)];
            for (std::size_t e = from; e < to; ++e) {
                one_step.push_back(ev[e]);
                one_step.back().id += bw.first[b];
            }
        }
        std::stable_sort(one_step.begin(), one_step.end(), [](const ImpactEvent& a, const ImpactEvent& c) {
            return a.t != c.t ? a.t < c.t : a.id < c.id;
        });
        log.insert(log.end(), one_step.begin(), one_step.end());
    }
    for (World<T>& w : bw.worlds) w.events.clear();
}

}  // namespace

template <class T>
std::optional<Instability> advance(BlockedWorld<T>& bw, long long k, bool check, EventLog& log) {
    const auto block_job = [&bw, k, check](std::size_t b) {
        World<T>& w = bw.worlds[b];
        std::vector<std::size_t>& marks = bw.marks[b];
        marks.clear();
        for (long long j = 0; j < k; ++j) {
            step(w);
            marks.push_back(w.events.size());
            if (!check) continue;
            if (std::optional<Instability> u = find_instability(w)) {
                u->id += bw.first[b];
                bw.bad[b] = std::move(u);
                bw.bad_step[b] = j;
                return;
            }
        }
    };
    const auto job = [&bw, &block_job](int thread) {
        const std::size_t t = static_cast<std::size_t>(thread), threads = static_cast<std::size_t>(bw.threads);
        for (std::size_t b = bw.size() * t / threads; b < bw.size() * (t + 1) / threads; ++b) block_job(b);
    };
    if (bw.pool) bw.pool->run(job);
    else job(0);
    // The run ends after the earliest step any block found unstable, at that block's
    // first particle: the lowest id that a single world would have found then.
    long long done = k;
    std::size_t who = bw.size();
    for (std::size_t b = 0; b < bw.size(); ++b) {
        if (bw.bad_step[b] >= 0 && (who == bw.size() || bw.bad_step[b] + 1 < done)) {
            done = bw.bad_step[b] + 1;
            who = b;
        }
    }
    if (bw.worlds.front().record_events) merge_events(bw, done, log);
    bw.steps += done;
    if (who == bw.size()) return std::nullopt;
    return bw.bad[who];
}

template <class T>
void gather_state(const BlockedWorld<T>& bw, State<T>& out) {
    out.resize(bw.first.back());
    for (std::size_t b = 0; b < bw.size(); ++b) {
        const State<T>& s = bw.worlds[b].state;
        const auto at = static_cast<std::ptrdiff_t>(bw.first[b]);
        std::copy(s.x.begin(), s.x.end(), out.x.begin() + at);
        std::copy(s.y.begin(), s.y.end(), out.y.begin() + at);
        std::copy(s.vx.begin(), s.vx.end(), out.vx.begin() + at);
        std::copy(s.vy.begin(), s.vy.end(), out.vy.begin() + at);
    }
}

template <class T>
long long substeps(const BlockedWorld<T>& bw) {
    long long n = 0;
    for (const World<T>& w : bw.worlds) n += w.substeps;
    return n;
}

template BlockedWorld<float> make_blocked_world(const Plan<float>&, bool, int);
template BlockedWorld<double> make_blocked_world(const Plan<double>&, bool, int);
template std::optional<Instability> advance(BlockedWorld<float>&, long long, bool, EventLog&);
template std::optional<Instability> advance(BlockedWorld<double>&, long long, bool, EventLog&);
template void gather_state(const BlockedWorld<float>&, State<float>&);
template void gather_state(const BlockedWorld<double>&, State<double>&);
template long long substeps(const BlockedWorld<float>&);
template long long substeps(const BlockedWorld<double>&);

}  // namespace eulerlab
