#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

namespace rtplan::host {
namespace {

/// Symbolic links followed before giving up (the kernel's own limit, ELOOP).
constexpr int kMaxSymlinks = 40;

/// The path a write to `path` reaches: symbolic links followed (also a dangling one, whose
/// target is then created), so that the link itself is never replaced by a file.
std::filesystem::path resolve_links(const std::string& path) {
  namespace fs = std::filesystem;
  fs::path p(path);
  for (int i = 0; i < kMaxSymlinks; ++i) {
    std::error_code ec;
    if (!fs::is_symlink(fs::symlink_status(p, ec))) return p;
    const fs::path to = fs::read_symlink(p, ec);
    if (ec) throw OutputError(path + ": cannot read the symbolic link: " + ec.message());
    p = to.is_absolute() ? to : p.parent_path() / to;
  }
  throw OutputError(path + ": too many levels of symbolic links");
}

void write_all(int fd, const std::string& content, const std::string& path, const std::string& unlink_on_error) {
  std::size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : ENOSPC;
      ::close(fd);
      if (!unlink_on_error.empty()) ::unlink(unlink_on_error.c_str());
      throw OutputError(path + ": write failed: " + std::strerror(err));
    }
    done += static_cast<std::size_t>(n);
  }
}

/// A device, FIFO or socket is written to as it is (a rename would replace it by a file).
void write_through(const std::string& path, const std::string& content) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) throw OutputError(path + ": cannot write: " + std::strerror(errno));
  write_all(fd, content, path, "");
  if (::close(fd) != 0) throw OutputError(path + ": write failed: " + std::strerror(errno));
}

}  // namespace

void write_file_atomic(const std::string& path, const std::string& content) {
  namespace fs = std::filesystem;
  const fs::path target = resolve_links(path);
  struct stat st {};
  if (::stat(target.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) throw OutputError(path + ": is a directory");
    if (!S_ISREG(st.st_mode)) return write_through(target.string(), content);
  }
  std::error_code ec;
  if (target.has_parent_path()) {
    fs::create_directories(target.parent_path(), ec);
    if (ec) throw OutputError(path + ": cannot create directory: " + ec.message());
  }
  const std::string tmp = target.string() + ".tmp." + std::to_string(::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw OutputError(path + ": cannot write: " + std::strerror(errno));
  write_all(fd, content, path, tmp);
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw OutputError(path + ": flush failed: " + std::strerror(err));
  }
  if (::rename(tmp.c_str(), target.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw OutputError(path + ": rename failed: " + std::strerror(err));
  }
}

}  // namespace rtplan::host
