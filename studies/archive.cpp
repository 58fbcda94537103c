#include "studies/archive.h"

#include <mutex>
#include <set>

namespace eulerlab::archive {

const char* intern(const std::string& s) {
    // A set never moves its nodes: the pointers stay valid as it grows.
    static std::mutex m;
    static std::set<std::string> pool;
    const std::lock_guard<std::mutex> lock(m);
    return pool.insert(s).first->c_str();
}

}  // namespace eulerlab::archive
