#include "studies/sweep.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>

namespace eulerlab {

namespace {

// The pool: a helper thread runs an item only while it holds a token; the thread that
// called parallel_for needs none, so nested sweeps always progress and at most
// worker_threads() items run at once.
struct Pool {
    std::mutex m;
    std::condition_variable cv;
    int threads = 0;   // 0: not set yet
    int free_tokens = 0;
};

Pool& pool() {
    static Pool p;
    return p;
}

int machine_cores() { return std::max(1, int(std::thread::hardware_concurrency())); }

}  // namespace

void set_worker_threads(int threads) {
    Pool& p = pool();
    const std::lock_guard<std::mutex> lock(p.m);
    p.threads = threads > 0 ? threads : machine_cores();
    p.free_tokens = p.threads - 1;
}

int worker_threads() {
    Pool& p = pool();
    const std::lock_guard<std::mutex> lock(p.m);
    if (p.threads == 0) {
        p.threads = machine_cores();
        p.free_tokens = p.threads - 1;
    }
    return p.threads;
}

void parallel_for(std::size_t n, const std::function<void(std::size_t)>& fn) {
    if (n == 0) return;
    const std::size_t helpers = std::min<std::size_t>(n - 1, std::size_t(worker_threads() - 1));
    std::atomic<std::size_t> next{0};
    std::vector<std::exception_ptr> errors(n);
    auto run = [&](std::size_t i) {
        try {
            fn(i);
        } catch (...) {
            errors[i] = std::current_exception();
        }
    };
    Pool& p = pool();
    auto helper = [&] {
        for (;;) {
            {
                std::unique_lock<std::mutex> lock(p.m);
                p.cv.wait(lock, [&] { return p.free_tokens > 0 || next.load() >= n; });
                if (next.load() >= n) return;
                --p.free_tokens;
            }
            const std::size_t i = next++;
            if (i < n) run(i);
            {
                const std::lock_guard<std::mutex> lock(p.m);
                ++p.free_tokens;
            }
            p.cv.notify_all();
            if (i >= n) return;
        }
    };
    std::vector<std::thread> team;
    for (std::size_t h = 0; h < helpers; ++h) team.emplace_back(helper);
    for (std::size_t i = next++; i < n; i = next++) run(i);
    {
        const std::lock_guard<std::mutex> lock(p.m);  // wakes helpers waiting for a token
    }
    p.cv.notify_all();
    for (std::thread& t : team) t.join();
    for (const std::exception_ptr& e : errors)
        if (e) std::rethrow_exception(e);
}

ShardSpec parse_shard(const std::string& text) {
    const std::size_t slash = text.find('/');
    auto whole = [&](const std::string& s) {
        if (s.empty() || s.size() > 9 || s.find_first_not_of("0123456789") != std::string::npos)
            throw std::invalid_argument("--shard " + text + ": expected K/N, two whole numbers with 1 <= K <= N");
        return std::stoi(s);
    };
    if (slash == std::string::npos)
        throw std::invalid_argument("--shard " + text + ": expected K/N, two whole numbers with 1 <= K <= N");
    ShardSpec s{whole(text.substr(0, slash)), whole(text.substr(slash + 1))};
    if (s.count < 1) throw std::invalid_argument("--shard " + text + ": N must be at least 1");
    if (s.index < 1) throw std::invalid_argument("--shard " + text + ": K must be at least 1 (shards count from 1)");
    if (s.index > s.count) throw std::invalid_argument("--shard " + text + ": K must be at most N");
    return s;
}

template <class A>
void fields(A& a, ShardSpec& s) { a(s.index, s.count); }

template <class A>
void fields(A& a, ShardRecord::Call& c) { a(c.items, c.every_shard, c.results); }

template <class A>
void fields(A& a, ShardRecord& r) { a(r.kind, r.name, r.identity, r.setup, r.shard, r.calls); }

namespace {

const std::string magic = "eulerlab shard record 1\n";

std::string shard_text(const ShardRecord& r) {
    return "shard " + std::to_string(r.shard.index) + "/" + std::to_string(r.shard.count) + " of " + r.kind + " " + r.name;
}

}  // namespace

std::string shard_file_name(const ShardSpec& s) {
    return "shard-" + std::to_string(s.index) + "-of-" + std::to_string(s.count) + ".bin";
}

void write_shard_record(const ShardRecord& r, const std::string& path) {
    std::filesystem::create_directories(std::filesystem::path(path).parent_path());
    const std::string tmp = path + ".tmp";
    {
        std::ofstream f(tmp, std::ios::binary);
        f << magic << archive::to_bytes(r);
        if (!f) throw std::runtime_error(path + ": cannot write");
    }
    std::filesystem::rename(tmp, path);
}

ShardRecord read_shard_record(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    if (!f) throw std::runtime_error(path + ": cannot read");
    std::ostringstream all;
    all << f.rdbuf();
    const std::string bytes = all.str();
    if (bytes.compare(0, magic.size(), magic) != 0) throw std::runtime_error(path + ": not a shard record of eulerlab");
    try {
        return archive::from_bytes<ShardRecord>(bytes.substr(magic.size()));
    } catch (const std::exception& e) {
        throw std::runtime_error(path + ": damaged shard record (" + e.what() + ")");
    }
}

void check_shard_set(const std::vector<ShardRecord>& shards, const std::vector<std::string>& paths) {
    if (shards.empty()) throw std::invalid_argument("no shard records given");
    const ShardRecord& r0 = shards.front();
    std::vector<std::string> seen(std::size_t(r0.shard.count) + 1);
    for (std::size_t i = 0; i < shards.size(); ++i) {
        const ShardRecord& r = shards[i];
        const std::string& at = paths[i];
        if (r.kind != r0.kind || r.name != r0.name)
            throw std::invalid_argument(at + ": " + shard_text(r) + ", but " + paths[0] + " is " + shard_text(r0) +
                                        ": shards of different runs cannot be merged");
        if (r.identity != r0.identity)
            throw std::invalid_argument(at + ": " + shard_text(r) + " was run with " + r.identity + ", but " + paths[0] +
                                        " with " + r0.identity + ": shards of different runs cannot be merged");
        if (r.shard.count != r0.shard.count)
            throw std::invalid_argument(at + ": " + shard_text(r) + ", but " + paths[0] + " is " + shard_text(r0) +
                                        ": the runs were split differently");
        std::string& prev = seen[std::size_t(r.shard.index)];
        if (!prev.empty()) throw std::invalid_argument(at + " and " + prev + " are both " + shard_text(r));
        prev = at;
    }
    for (int k = 1; k <= r0.shard.count; ++k)
        if (seen[std::size_t(k)].empty())
            throw std::invalid_argument("shard " + std::to_string(k) + "/" + std::to_string(r0.shard.count) + " of " +
                                        r0.kind + " " + r0.name + " is missing (" + std::to_string(shards.size()) +
                                        " of " + std::to_string(r0.shard.count) + " given)");
}

Sweep Sweep::sharded(ShardSpec s) {
    Sweep w;
    w.mode_ = Mode::shard;
    w.record_.shard = s;
    return w;
}

Sweep Sweep::replay(std::vector<ShardRecord> shards) {
    Sweep w;
    w.mode_ = Mode::replay;
    w.shards_ = std::move(shards);
    return w;
}

std::map<std::uint64_t, std::string> Sweep::replayed(std::size_t call, std::size_t n, Share share) const {
    std::map<std::uint64_t, std::string> got;
    const bool every = share == Share::every_shard;
    for (const ShardRecord& r : shards_) {
        if (call >= r.calls.size() || r.calls[call].items != n || r.calls[call].every_shard != every)
            throw std::runtime_error(shard_text(r) + ": its sweeps do not match this program's (made by another "
                                     "version of eulerlab?)");
        // A run every shard made is taken from the first shard (its measured CPU may differ).
        for (const auto& [i, bytes] : r.calls[call].results) got.emplace(i, bytes);
    }
    for (std::size_t i = 0; i < n; ++i)
        if (!got.count(i)) throw std::runtime_error("merge: run " + std::to_string(i) + " of sweep " +
                                                    std::to_string(call) + " is in no shard");
    return got;
}

}  // namespace eulerlab
