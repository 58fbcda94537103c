// The independent runs of a sweep, executed in parallel, on one machine or split over
// shards for a batch scheduler (README, "Threads and shards of a sweep").
//
// A study (or `eulerlab tune`) hands each list of independent runs to Sweep::map: item i
// is a pure function of i and of inputs fixed before the call; its result is stored at
// index i and the caller aggregates in index order, so the output is the same for any
// number of threads and any split into shards.
//
// Modes:
//  - all: every item, on up to the process's worker threads (set_worker_threads);
//  - shard K/N: of every map call, only the items i with i mod N = K - 1, plus every item
//    of calls marked every_shard (runs later sweeps depend on, e.g. references). Item i
//    of two calls over the same list lands on the same shard, so a later sweep may use
//    item i of an earlier one. Their results are recorded (ShardRecord) and the other
//    items are left default-constructed: a shard stops before it aggregates (partial());
//  - replay: no item runs; the results come from the records of all N shards, and the
//    study aggregates them exactly as in one process (`eulerlab merge`).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "studies/archive.h"

namespace eulerlab {

// Worker threads of the whole process, shared by nested sweeps (a study's sweep inside
// the report's sweep of studies): at most this many items run at once. 0: the machine's cores.
void set_worker_threads(int threads);
int worker_threads();

// Runs fn(0..n-1) on the calling thread and as many helpers as the shared pool allows;
// the exception of the lowest failing index is rethrown after every item has finished.
void parallel_for(std::size_t n, const std::function<void(std::size_t)>& fn);

struct ShardSpec {
    int index = 1;   // K, 1-based
    int count = 1;   // N
};

// "K/N" with 1 <= K <= N; throws std::invalid_argument saying what is wrong.
ShardSpec parse_shard(const std::string& text);

// What one shard measured.
struct ShardRecord {
    std::string kind;        // "study" or "tune"
    std::string name;        // the study's name, or the scene's source for tune
    std::string identity;    // what every shard of one run shares (size, seed, options, scene)
    std::string setup;       // what the merge needs to aggregate (tune: its options, archived)
    ShardSpec shard;
    struct Call {
        std::uint64_t items = 0;
        bool every_shard = false;
        std::vector<std::pair<std::uint64_t, std::string>> results;  // (item, archived result)
    };
    std::vector<Call> calls;
};

// DIR/NAME/shard-K-of-N.bin, written through a temporary file.
std::string shard_file_name(const ShardSpec& s);
void write_shard_record(const ShardRecord& r, const std::string& path);
// Throws std::runtime_error("PATH: ...") when the file is not a shard record.
ShardRecord read_shard_record(const std::string& path);

// A set of shards that belong together: same kind, name, identity and count, each index
// 1..N exactly once. Throws std::invalid_argument naming the files at fault.
void check_shard_set(const std::vector<ShardRecord>& shards, const std::vector<std::string>& paths);

enum class Share { split, every_shard };

class Sweep {
public:
    Sweep() = default;                                        // every item, here
    static Sweep sharded(ShardSpec s);                        // this shard's items, recorded
    static Sweep replay(std::vector<ShardRecord> shards);     // the shards' results, no runs

    bool partial() const { return mode_ == Mode::shard; }
    bool replaying() const { return mode_ == Mode::replay; }
    const ShardRecord& record() const { return record_; }
    ShardRecord& record() { return record_; }

    // `start_order` only schedules: the items in the order they are started (a permutation
    // of 0..n-1, e.g. the heaviest first, so that no long item is left running alone at
    // the end); empty, the last item first. The results do not depend on it.
    template <class R, class F>
    std::vector<R> map(std::size_t n, F&& fn, Share share = Share::split,
                       const std::vector<std::size_t>& start_order = {}) {
        const std::size_t call = calls_++;
        std::vector<R> out(n);
        if (mode_ == Mode::replay) {
            const std::map<std::uint64_t, std::string> got = replayed(call, n, share);
            for (std::size_t i = 0; i < n; ++i) out[i] = archive::from_bytes<R>(got.at(i));
            return out;
        }
        std::vector<std::size_t> own;
        for (std::size_t i = 0; i < n; ++i)
            if (mode_ == Mode::all || share == Share::every_shard ||
                i % std::size_t(record_.shard.count) == std::size_t(record_.shard.index - 1))
                own.push_back(i);
        // By default the last item first: a sweep's later items are mostly its heavier ones
        // (smaller dt, split contacts), and started first they do not leave one thread
        // working alone at the end. The order of the results is the items' all the same.
        if (start_order.empty()) {
            std::reverse(own.begin(), own.end());
        } else {
            if (start_order.size() != n) throw std::logic_error("Sweep::map: start_order is not a permutation of the items");
            std::vector<std::size_t> rank(n, n);
            for (std::size_t r = 0; r < n; ++r)
                if (start_order[r] < n) rank[start_order[r]] = r;
            std::stable_sort(own.begin(), own.end(), [&](std::size_t a, std::size_t b) { return rank[a] < rank[b]; });
        }
        parallel_for(own.size(), [&](std::size_t j) {
            const std::size_t i = own[j];
            out[i] = fn(i);
        });
        if (mode_ == Mode::shard) {
            ShardRecord::Call c{n, share == Share::every_shard, {}};
            for (std::size_t i : own) c.results.emplace_back(i, archive::to_bytes(out[i]));
            record_.calls.push_back(std::move(c));
        }
        return out;
    }

private:
    enum class Mode { all, shard, replay };
    std::map<std::uint64_t, std::string> replayed(std::size_t call, std::size_t n, Share share) const;
    Mode mode_ = Mode::all;
    ShardRecord record_;
    std::vector<ShardRecord> shards_;   // replay
    std::size_t calls_ = 0;
};

// The results of a sweep whose items return several rows each, in item order.
template <class T>
std::vector<T> flatten(const std::vector<std::vector<T>>& parts) {
    std::vector<T> out;
    for (const std::vector<T>& p : parts) out.insert(out.end(), p.begin(), p.end());
    return out;
}

}  // namespace eulerlab
