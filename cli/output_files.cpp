#include "cli/output_files.h"

#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <limits>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include "cli/cli_common.h"
#include "cli/temp_cleanup.h"

namespace eulerlab::cli {

namespace {

std::string directory_of(const std::string& path) {
    const std::size_t slash = path.rfind('/');
    if (slash == std::string::npos) return ".";
    return slash == 0 ? "/" : path.substr(0, slash);
}

std::string name_of(const std::string& path) {
    const std::size_t slash = path.rfind('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

// Follows symbolic links from path to the name that is not a link (which may not exist
// yet: a dangling link names the file to create). nullopt-like "" on a loop.
std::string follow_links(std::string p) {
    for (int hop = 0; hop < 40; ++hop) {  // 40: the kernel's own limit (MAXSYMLINKS)
        struct stat st {};
        if (::lstat(p.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return p;
        char buf[PATH_MAX];
        const ssize_t n = ::readlink(p.c_str(), buf, sizeof buf - 1);
        if (n <= 0) return p;
        const std::string to(buf, static_cast<std::size_t>(n));
        p = to[0] == '/' ? to : directory_of(p) + "/" + to;
    }
    return "";
}

}  // namespace

OutputSet::~OutputSet() {
    if (!committed_) discard();
}

void OutputSet::discard() {
    for (Output& o : outputs_) {
        if (o.f && o.f != stdout) std::fclose(o.f);
        o.f = nullptr;
        if (!o.tmp.empty()) ::unlink(o.tmp.c_str());
        unregister_temp(o.slot);
        o.slot = -1;
    }
}

OutputSet::Output OutputSet::resolve(const std::string& option, const std::string& path) const {
    Output o;
    o.option = option;
    o.path = path;
    const auto refuse = [&](const std::string& why) { OutputSet::refuse(o, why); };
    struct stat st {};
    if (path == "-") {
        o.through = true;
        if (::fstat(STDOUT_FILENO, &st) == 0) o.exists = true;
    } else if (::stat(path.c_str(), &st) == 0) {
        if (S_ISDIR(st.st_mode)) refuse("is a directory");
        o.exists = true;
        o.through = !S_ISREG(st.st_mode);
        if (!o.through) o.target = follow_links(path);
    } else if (errno == ENOENT) {
        o.target = follow_links(path);
        if (o.target.empty()) refuse("too many levels of symbolic links");
        char dir[PATH_MAX];
        if (!::realpath(directory_of(o.target).c_str(), dir)) refuse(std::string("cannot write: ") + std::strerror(errno));
        o.key = std::string(dir) + "/" + name_of(o.target);
    } else {
        refuse(std::string("cannot write: ") + std::strerror(errno));
    }
    if (o.exists) {
        o.dev = st.st_dev;
        o.ino = st.st_ino;
    }
    struct stat null_dev {};
    const bool is_null = o.exists && S_ISCHR(st.st_mode) && ::stat("/dev/null", &null_dev) == 0 &&
                         null_dev.st_dev == o.dev && null_dev.st_ino == o.ino;
    for (const Output& other : outputs_) {
        const bool same = o.exists ? (other.exists && other.dev == o.dev && other.ino == o.ino)
                                   : (!other.exists && other.key == o.key);
        if (same && !is_null) refuse("the same file as " + other.option + " " + other.path);
    }
    if (o.exists && !o.through) o.mode = st.st_mode & 07777;
    return o;
}

[[noreturn]] void OutputSet::refuse(const Output& o, const std::string& why) {
    throw CommandError(exit_usage, o.option + " " + o.path + ": " + why + "; nothing was written");
}

std::FILE* OutputSet::add(const std::string& option, const std::string& path) {
    if (path.empty()) return nullptr;
    Output o = resolve(option, path);
    const auto refuse = [&](const std::string& why) { OutputSet::refuse(o, why); };
    if (path == "-") {
        o.f = stdout;
    } else if (o.through) {
        o.f = std::fopen(path.c_str(), "w");
        if (!o.f) refuse(std::string("cannot write: ") + std::strerror(errno));
    } else {
        o.tmp = o.target + ".tmp." + std::to_string(::getpid());
        o.slot = register_temp(o.tmp.c_str());
        if (o.slot < 0) refuse("path too long or too many outputs");
        outputs_.push_back(o);  // from here on the set removes the temporary
        Output& added = outputs_.back();
        const int fd = ::open(added.tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd < 0) {
            const std::string why = std::strerror(errno);
            added.tmp.clear();  // not ours to remove (it may exist already)
            refuse("cannot write " + o.tmp + ": " + why);
        }
        // Replacing a file keeps its permissions (the umask applies to a new one).
        if (added.exists) ::fchmod(fd, added.mode);
        added.f = ::fdopen(fd, "w");
        if (!added.f) {
            ::close(fd);
            refuse(std::string("cannot write: ") + std::strerror(errno));
        }
        return added.f;
    }
    outputs_.push_back(o);
    return o.f;
}

void OutputSet::adopt(const std::string& option, const std::string& path, const std::string& written) {
    Output o = resolve(option, path);
    if (o.through) refuse(o, "must be a regular file");
    o.tmp = written;
    o.slot = register_temp(o.tmp.c_str());
    if (o.slot < 0) refuse(o, "path too long or too many outputs");
    outputs_.push_back(o);
}

void OutputSet::commit() {
    // Every file complete before the first rename: a write error leaves none of them.
    std::string failed;
    for (Output& o : outputs_) {
        if (!o.f) {  // adopted: written by another program
            struct stat st {};
            if (::stat(o.tmp.c_str(), &st) != 0 && failed.empty()) failed = o.path;
            continue;
        }
        const bool write_error = std::ferror(o.f) != 0;
        const bool close_error = o.f == stdout ? std::fflush(stdout) != 0 : std::fclose(o.f) != 0;
        if (o.f != stdout) o.f = nullptr;
        if ((write_error || close_error) && failed.empty()) failed = o.path;
    }
    if (!failed.empty()) {
        discard();
        committed_ = true;
        throw CommandError(exit_failure, failed + ": write failed; nothing was written");
    }
    for (Output& o : outputs_) {
        if (o.tmp.empty()) continue;
        if (std::rename(o.tmp.c_str(), o.target.c_str()) != 0) {
            const std::string why = std::strerror(errno);
            discard();
            committed_ = true;
            throw CommandError(exit_failure, o.path + ": cannot rename into place: " + why);
        }
        unregister_temp(o.slot);
        o.slot = -1;
        o.tmp.clear();
    }
    committed_ = true;
}

std::string OutputSet::describe() const {
    std::string s;
    for (const Output& o : outputs_) s += (s.empty() ? "" : ", ") + (o.path == "-" ? std::string("stdout") : o.path);
    return s;
}

double OutputSet::free_bytes(std::FILE* f) const {
    for (const Output& o : outputs_) {
        if (o.f != f || o.through) continue;
        struct statvfs vfs {};
        if (::fstatvfs(::fileno(f), &vfs) != 0) break;
        return double(vfs.f_bavail) * double(vfs.f_frsize);
    }
    return std::numeric_limits<double>::infinity();
}

}  // namespace eulerlab::cli
