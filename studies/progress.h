// Progress of a long sweep, on stderr. On a terminal: one live line, redrawn in place.
// Otherwise (CI logs, pipes, `make report > log`): plain lines, one when the sweep
// starts, one at each quarter with the elapsed time and an estimate of the rest, and one
// when it ends, so that a long run is never silent. Times shown here are wall-clock
// readings for the reader only; nothing is decided on them.
#pragma once

#include <chrono>
#include <mutex>
#include <string>

namespace eulerlab {

class Progress {
public:
    Progress(std::string label, long long total);
    ~Progress();
    Progress(const Progress&) = delete;
    Progress& operator=(const Progress&) = delete;
    void tick(long long n = 1);   // safe from several threads at once

private:
    double elapsed() const;
    std::string label_;
    long long total_, done_ = 0;
    int last_percent_ = -1;
    int last_quarter_ = 0;
    bool live_;
    std::chrono::steady_clock::time_point start_;
    std::mutex m_;
};

}  // namespace eulerlab
