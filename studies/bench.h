// `eulerlab bench`: the literal port of the chapter (sim/book_port.h, one thread, as the
// program runs) against the fast path (sim/step.h, in run.threads blocks) on the same
// plan, alternated in one process so that both see the same machine load, several
// repetitions, the median wall time of each. Speed is a ratio within one run; the
// absolute figures say what this machine did at that moment.
#pragma once

#include <string>
#include <vector>

#include "sim/scene.h"

namespace eulerlab {

struct BenchOptions {
    long long steps = 300;    // steps of each timed run
    int repetitions = 5;      // timed runs of each path; the median is reported
};

struct BenchResult {
    double port_mps = 0.0;    // million particle-steps per second, literal port (median)
    double fast_mps = 0.0;    // the same, fast path
    double ratio = 0.0;       // fast_mps / port_mps
    int threads = 1;          // threads of the fast path (the port has one)
    bool identical = false;   // the final states of every repetition have the same bits
    std::size_t particles = 0, obstacles = 0;
    long long steps = 0;
    std::string scalar;
    int repetitions = 0;
    std::string isa;          // the fast path's instruction set path (sim/isa.h): baseline or avx2
    std::vector<double> port_seconds, fast_seconds;  // wall time of each repetition
};

// The scene must run the book's integrator with discrete contacts and the force
// response, which is what the port implements; std::invalid_argument says so otherwise.
BenchResult run_bench(const Scene& scene, const BenchOptions& opt);

}  // namespace eulerlab
