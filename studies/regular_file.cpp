#include "studies/regular_file.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace eulerlab {

namespace {

const char* kind_of(mode_t m) {
    if (S_ISDIR(m)) return "a directory";
    if (S_ISFIFO(m)) return "a FIFO";
    if (S_ISCHR(m)) return "a character device";
    if (S_ISBLK(m)) return "a block device";
    if (S_ISSOCK(m)) return "a socket";
    return "not a regular file";
}

struct Fd {
    int fd;
    ~Fd() { ::close(fd); }
};

}  // namespace

std::string read_regular_file(const std::string& path, std::size_t max_bytes) {
    // O_NONBLOCK makes opening a FIFO return at once instead of waiting for a writer.
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) throw InputFileError(path + ": cannot open: " + std::strerror(errno));
    const Fd guard{fd};
    struct stat st {};
    if (::fstat(fd, &st) != 0) throw InputFileError(path + ": cannot stat: " + std::strerror(errno));
    if (!S_ISREG(st.st_mode)) throw InputFileError(path + ": is " + kind_of(st.st_mode) + ", not a regular file");
    if (static_cast<unsigned long long>(st.st_size) > max_bytes)
        throw InputFileError(path + ": " + std::to_string(st.st_size) + " bytes, more than the limit of " +
                             std::to_string(max_bytes));
    std::string text;
    char buf[65536];
    for (;;) {
        const ssize_t n = ::read(fd, buf, sizeof buf);
        if (n < 0) {
            if (errno == EINTR) continue;
            throw InputFileError(path + ": cannot read: " + std::strerror(errno));
        }
        if (n == 0) break;
        // The size is checked again as read: the file may grow after fstat.
        if (text.size() + static_cast<std::size_t>(n) > max_bytes)
            throw InputFileError(path + ": more than the limit of " + std::to_string(max_bytes) + " bytes");
        text.append(buf, static_cast<std::size_t>(n));
    }
    return text;
}

}  // namespace eulerlab
