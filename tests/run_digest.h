// A hash of everything a run hands out (every sample's time and state, every event), so
// that "the same output" can be required of runs that should not differ in any bit: split
// over threads (test_threads.cpp), on another instruction set path (test_isa.cpp).
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "sim/run.h"
#include "sim/scene_toml.h"

namespace eulerlab::test {

struct Fnv1a {
    std::uint64_t h = 14695981039346656037ull;
    void bytes(const void* p, std::size_t n) {
        const auto* c = static_cast<const unsigned char*>(p);
        for (std::size_t i = 0; i < n; ++i) h = (h ^ c[i]) * 1099511628211ull;
    }
    template <class V>
    void value(const V& v) { bytes(&v, sizeof v); }
    template <class T>
    void array(const std::vector<T>& v) { bytes(v.data(), v.size() * sizeof(T)); }
};

struct RunDigest {
    std::uint64_t samples = 0, events = 0;
    std::size_t sample_count = 0, event_count = 0, threads = 0, blocks = 0;
    long long steps = 0;
};

// A sample every step; record_events false takes the stages' event-free (vectorised) forms.
template <class T>
RunDigest digest_run(Scene s, int threads, bool record_events = true) {
    s.run.threads = threads;
    const Plan<T> plan = compile_plan<T>(s);
    Fnv1a hs;
    RunDigest d;
    const RunOutcome r = run_simulation<T>(plan, RunOptions{1, record_events}, [&](double t, const State<T>& st) {
        hs.value(t);
        hs.array(st.x); hs.array(st.y); hs.array(st.vx); hs.array(st.vy);
        ++d.sample_count;
    });
    EXPECT_FALSE(r.instability.has_value());
    Fnv1a he;
    for (const ImpactEvent& e : r.events) {
        he.value(e.t); he.value(e.id); he.value(e.kind); he.value(e.target); he.value(e.vn_in); he.value(e.vn_out);
    }
    d.samples = hs.h;
    d.events = he.h;
    d.event_count = r.events.size();
    d.threads = r.threads;
    d.blocks = r.blocks;
    d.steps = r.steps;
    return d;
}

inline Scene preset(const char* name, int particles, double t_end) {
    Scene s = load_scene_file(std::string(EULERLAB_SCENES_DIR) + "/" + name);
    s.particles->count = particles;
    s.run.t_end = t_end;
    return s;
}

}  // namespace eulerlab::test
