#include "studies/progress.h"

#include <cstdio>
#include <unistd.h>

namespace eulerlab {

Progress::Progress(std::string label, long long total)
    : label_(std::move(label)), total_(total > 0 ? total : 1), enabled_(::isatty(STDERR_FILENO) != 0) {}

Progress::~Progress() {
    if (enabled_ && last_percent_ >= 0) std::fprintf(stderr, "\r\033[K");
}

void Progress::tick(long long n) {
    done_ += n;
    if (!enabled_) return;
    const int percent = static_cast<int>(100 * done_ / total_);
    if (percent == last_percent_) return;
    last_percent_ = percent;
    std::fprintf(stderr, "\r\033[K%s: %3d%% (%lld/%lld)", label_.c_str(), percent, done_, total_);
    std::fflush(stderr);
}

}  // namespace eulerlab
