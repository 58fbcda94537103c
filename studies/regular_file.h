// Reading an input file that `check` trusts only so far: it must be a regular file (a
// FIFO would block forever, a directory or a device is not a document) and of a bounded
// size (a summary or thresholds file is kilobytes, so a limit far above that only stops
// a mistake from filling memory).
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace eulerlab {

// what() is "PATH: message".
struct InputFileError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

constexpr std::size_t max_input_bytes = std::size_t{64} << 20;

// The whole content of the regular file at path. The file is opened without blocking and
// its type checked on the open descriptor, so a FIFO put in its place cannot hang the read.
// Throws InputFileError when the path is missing, unreadable, not a regular file or
// larger than max_bytes.
std::string read_regular_file(const std::string& path, std::size_t max_bytes = max_input_bytes);

}  // namespace eulerlab
