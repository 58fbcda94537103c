// The output files of one command, prepared before any work starts and committed
// together at its end, or not at all.
//
// add() validates an output and opens it at once, so that a bad output is exit 2 before
// the command computes anything:
//  - "-" is stdout; a file that is not a regular file (a device such as /dev/null, a
//    FIFO, a socket) is written through, never replaced;
//  - a directory is refused;
//  - a regular file, or a name that does not exist yet, is written under the temporary
//    name TARGET.tmp.PID beside TARGET, where TARGET is the name after following every
//    symbolic link (a link given as output stays a link and its target gets the data);
//  - two outputs that are the same file after resolving links are refused (/dev/null
//    may be named more than once).
// commit() finishes every file (write and close errors are exit 1, and remove every
// temporary) and only then renames the temporaries over their targets. Destroyed without
// commit(), the set removes its temporaries; a fatal signal does so too (temp_cleanup.h).
#pragma once

#include <cstdio>
#include <string>
#include <sys/types.h>
#include <vector>

namespace eulerlab::cli {

class OutputSet {
public:
    OutputSet() = default;
    OutputSet(const OutputSet&) = delete;
    OutputSet& operator=(const OutputSet&) = delete;
    ~OutputSet();

    // Prepares the output `path` given to `option` (named in messages); nullptr when path
    // is empty (the option was not given). Throws CommandError(exit_usage) when it cannot.
    std::FILE* add(const std::string& option, const std::string& path);

    // An output that another program (gnuplot) writes: it is to write `written`, which is
    // renamed over `path` at commit, or removed. Validated like add(); a file that is not
    // regular is refused.
    void adopt(const std::string& option, const std::string& path, const std::string& written);

    void commit();

    bool empty() const { return outputs_.empty(); }
    // "PATH" per output, "stdout" for "-": where the output went, for messages.
    std::string describe() const;
    // Bytes free for the output that f writes to; +inf for one written through.
    double free_bytes(std::FILE* f) const;

private:
    struct Output {
        std::string option, path;  // as given
        std::string target;        // the file renamed over (empty: written through)
        std::string tmp;           // target.tmp.PID
        std::FILE* f = nullptr;
        int slot = -1;             // temp_cleanup.h
        bool through = false;
        bool exists = false;       // dev/ino identify it; else key does
        dev_t dev = 0;
        ino_t ino = 0;
        std::string key;           // canonical directory + name of a file still to be created
        mode_t mode = 0;           // permissions of the regular file replaced
    };
    Output resolve(const std::string& option, const std::string& path) const;
    [[noreturn]] static void refuse(const Output& o, const std::string& why);
    void discard();
    std::vector<Output> outputs_;
    bool committed_ = false;
};

}  // namespace eulerlab::cli
