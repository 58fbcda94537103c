// A one-line progress display for long sweeps: on stderr when it is a terminal, silent
// otherwise (CI logs, pipes).
#pragma once

#include <string>

namespace eulerlab {

class Progress {
public:
    Progress(std::string label, long long total);
    ~Progress();
    Progress(const Progress&) = delete;
    Progress& operator=(const Progress&) = delete;
    void tick(long long n = 1);

private:
    std::string label_;
    long long total_, done_ = 0;
    int last_percent_ = -1;
    bool enabled_;
};

}  // namespace eulerlab
