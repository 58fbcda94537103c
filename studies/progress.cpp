#include "studies/progress.h"

#include <cstdio>
#include <unistd.h>

namespace eulerlab {

Progress::Progress(std::string label, long long total)
    : label_(std::move(label)),
      total_(total > 0 ? total : 1),
      live_(::isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()) {
    if (!live_) std::fprintf(stderr, "%s: started (%lld items)\n", label_.c_str(), total_);
}

Progress::~Progress() {
    if (live_) {
        if (last_percent_ >= 0) std::fprintf(stderr, "\r\033[K");
    } else {
        std::fprintf(stderr, "%s: done, %lld/%lld items in %.1f s\n", label_.c_str(), done_, total_, elapsed());
    }
}

double Progress::elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::tick(long long n) {
    const std::lock_guard<std::mutex> lock(m_);
    done_ += n;
    const int percent = static_cast<int>(100 * done_ / total_);
    if (live_) {
        if (percent == last_percent_) return;
        last_percent_ = percent;
        std::fprintf(stderr, "\r\033[K%s: %3d%% (%lld/%lld)", label_.c_str(), percent, done_, total_);
        std::fflush(stderr);
        return;
    }
    const int quarter = percent / 25;
    if (quarter <= last_quarter_ || quarter >= 4) return;
    last_quarter_ = quarter;
    const double t = elapsed();
    const double rest = done_ > 0 ? t * double(total_ - done_) / double(done_) : 0.0;
    std::fprintf(stderr, "%s: %d%% (%lld/%lld), %.1f s elapsed, about %.0f s to go\n", label_.c_str(), percent, done_,
                 total_, t, rest);
}

}  // namespace eulerlab
