#pragma once
/// Result files are written atomically: to a temporary file beside the target, flushed,
/// then renamed over it, so that an interrupted run never leaves a half-written file.
/// A symbolic link is followed (the file it names is written, the link stays); a device,
/// FIFO or socket at the path is written to as it is, never replaced by a file; a write
/// error (ENOSPC from /dev/full) is an OutputError.
#include <stdexcept>
#include <string>

namespace rtplan::host {

/// An output file could not be written; what() names the file and the reason.
class OutputError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// Writes `content` to `path` atomically; creates the parent directories.
void write_file_atomic(const std::string& path, const std::string& content);

}  // namespace rtplan::host
