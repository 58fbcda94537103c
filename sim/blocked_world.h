// A world split into contiguous blocks of particles, each stepped by its own thread.
//
// Particles do not interact within a step (obstacles are static, forces depend on the
// particle's own velocity), so a block stepped alone through the whole fixed sequence of
// stages gives the bits the block would get inside the whole world: each block is an
// ordinary World over a plan holding only its particles. What a run reads across blocks
// is merged in an order that does not depend on the split: the state by particle id, the
// events of each step by (time, id) with a particle's own events in the order its step
// made them, the first unstable state by (step, id).
//
// Blocks are also what keeps a step in cache: a thread runs all k steps of one block,
// then of its next, so a block of cache_block_particles stays in the core's L2 cache for
// the whole chunk instead of every array streaming from memory once per step. A run has
// the same number of blocks on every thread (so that no thread waits for another's
// extra block) and at most that many particles per block; the blocks are shared out to
// the threads in contiguous runs.
//
// Substep shares one step size over all particles (the worst particle sets it), so
// splitting it would change its numbers: it always runs as one block. The adaptive
// integrator keeps one step size per particle (sim/adaptive_step.h) and splits like the
// others: a particle's steps do not depend on which block it is in.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include "sim/stability.h"
#include "sim/worker_pool.h"
#include "sim/world.h"

namespace eulerlab {

// Threads a run uses. requested > 0: that many (at most one per particle); 0: the
// machine's cores, but at most one per auto_block_particles particles, because a block
// smaller than that costs more in hand-over than it saves. 1 for substep.
inline constexpr std::size_t auto_block_particles = 1000;
int resolve_threads(int requested, std::size_t particles, IntegratorKind integrator);

// At most this many particles per block (float: about 60 bytes of state, scratch and
// properties each, so a block fills a quarter of a 512 KiB L2 cache).
inline constexpr std::size_t cache_block_particles = 2048;

template <class T>
struct BlockedWorld {
    std::vector<std::size_t> first;                 // blocks + 1 bounds: block b is [first[b], first[b+1])
    std::vector<std::unique_ptr<Plan<T>>> plans;     // one per block (empty for a single block)
    std::vector<World<T>> worlds;
    std::vector<std::vector<std::size_t>> marks;    // per block: its event count after each step of a chunk
    std::vector<long long> bad_step;                // per block: step of its first unstable state, or -1
    std::vector<std::optional<Instability>> bad;
    std::unique_ptr<WorkerPool> pool;
    int threads = 1;                                // blocks [b0(t), b0(t+1)) run on thread t
    long long steps = 0;                            // steps every block has completed
    std::size_t size() const { return worlds.size(); }
};

template <class T>
BlockedWorld<T> make_blocked_world(const Plan<T>& plan, bool record_events, int threads);

// Advances every block by k steps. With check, a block stops at its first unstable
// state; the earliest (step, id) of those is returned and the world's steps end there.
// Events of the steps are appended to log (when recorded) in the split-free order.
template <class T>
std::optional<Instability> advance(BlockedWorld<T>& bw, long long k, bool check, EventLog& log);

// The whole state, by particle id.
template <class T>
void gather_state(const BlockedWorld<T>& bw, State<T>& out);

// Inner steps (substep, adaptive) summed over the blocks.
template <class T>
long long substeps(const BlockedWorld<T>& bw);

extern template BlockedWorld<float> make_blocked_world(const Plan<float>&, bool, int);
extern template BlockedWorld<double> make_blocked_world(const Plan<double>&, bool, int);
extern template std::optional<Instability> advance(BlockedWorld<float>&, long long, bool, EventLog&);
extern template std::optional<Instability> advance(BlockedWorld<double>&, long long, bool, EventLog&);
extern template void gather_state(const BlockedWorld<float>&, State<float>&);
extern template void gather_state(const BlockedWorld<double>&, State<double>&);
extern template long long substeps(const BlockedWorld<float>&);
extern template long long substeps(const BlockedWorld<double>&);

}  // namespace eulerlab
