#pragma once
/// Work in a child process of its own: libsumo holds one simulation per process (and keeps
/// state between simulations), so each run among SUMO's traffic gets a fresh process, and
/// `--jobs` runs them side by side.
#include <atomic>
#include <functional>
#include <mutex>
#include <string>

namespace rtplan::host {

/// How a child ended: its exit code, or the signal that killed it.
struct ChildEnd {
  int exit_code = -1;  ///< when it exited
  int signal = 0;      ///< when a signal ended it (0: it exited)
  /// "exit code 3", "signal 11 (Segmentation fault)".
  [[nodiscard]] std::string describe() const;
};

/// Runs `body` in a forked child (its return value is the child's exit code; what it
/// throws is exit code 1 with the message on stderr) and waits for it. Once `stop` is set
/// the child gets SIGTERM (it ends its run within a step, as the parent would). Throws
/// std::runtime_error when no child can be made.
///
/// `busy`: a lock the caller holds, which every other thread of the process holds whenever
/// it may be inside the allocator (or any other lock): the fork happens under it, so the
/// child inherits no lock another thread held (a child forked while another thread
/// allocated waited forever on ASan's allocator lock); it is released while the child runs
/// (waiting allocates nothing) and held again on return. nullptr: the caller is the only
/// thread.
ChildEnd run_in_child(const std::function<int()>& body, const std::atomic<bool>& stop,
                      std::unique_lock<std::mutex>* busy = nullptr);

}  // namespace rtplan::host
