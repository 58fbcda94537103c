#include "cli/temp_cleanup.h"

#include <climits>
#include <csignal>
#include <cstring>
#include <initializer_list>
#include <unistd.h>

namespace eulerlab::cli {

namespace {

// A command writes at most a handful of files (compare: eleven, with both plots); room for a few more.
constexpr int slots = 16;
char temp_paths[slots][PATH_MAX];
volatile std::sig_atomic_t in_use[slots];

extern "C" void remove_temps_and_exit(int sig) {
    for (int i = 0; i < slots; ++i)
        if (in_use[i]) ::unlink(temp_paths[i]);
    ::_exit(128 + sig);
}

}  // namespace

void install_temp_cleanup() {
    for (const int sig : {SIGINT, SIGTERM, SIGHUP, SIGPIPE}) {
        struct sigaction old {};
        if (::sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
        struct sigaction sa {};
        sa.sa_handler = remove_temps_and_exit;
        sigemptyset(&sa.sa_mask);
        // Every fatal signal is blocked while the handler runs, so it runs once.
        sigaddset(&sa.sa_mask, SIGINT);
        sigaddset(&sa.sa_mask, SIGTERM);
        sigaddset(&sa.sa_mask, SIGHUP);
        sigaddset(&sa.sa_mask, SIGPIPE);
        ::sigaction(sig, &sa, nullptr);
    }
}

int register_temp(const char* path) {
    const std::size_t n = std::strlen(path);
    if (n >= PATH_MAX) return -1;
    for (int i = 0; i < slots; ++i) {
        if (in_use[i]) continue;
        std::memcpy(temp_paths[i], path, n + 1);
        in_use[i] = 1;  // only after the path is complete: the handler may run any time
        return i;
    }
    return -1;
}

void unregister_temp(int slot) {
    if (slot >= 0 && slot < slots) in_use[slot] = 0;
}

}  // namespace eulerlab::cli
