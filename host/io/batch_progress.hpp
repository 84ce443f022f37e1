#pragma once
/// Progress of a batch of runs on the terminal (issue 21): a line per finished item, as a
/// log keeps it, and on a terminal one status line under them, rewritten in place: done of
/// total, goals reached so far, elapsed time and the time left at the pace so far.
#include <chrono>
#include <cstddef>
#include <cstdio>
#include <string>

namespace rtplan::host {

/// What a status line shows after `done` of `total` items, `reached` of them goals, in
/// `elapsed_s` [s]: "12/254 done, 9 goals reached (75 %), 1m05s elapsed, about 21m51s left".
std::string batch_status(std::size_t done, std::size_t total, std::size_t reached, double elapsed_s);
/// A duration as the status line writes it: "42s", "3m07s", "2h05m" [s].
std::string short_duration(double seconds);

/// How a batch reports: Lines (a line per item, for logs), Terminal (and the status line),
/// Quiet (nothing).
enum class ProgressStyle { Lines, Terminal, Quiet };

/// Writes the progress of `total` items to `out`. Not thread-safe: the caller serialises.
class BatchProgress {
public:
  BatchProgress(std::size_t total, ProgressStyle style, std::FILE* out);
  /// Item `name` ended as `outcome` (a goal reached or not).
  void finished(const std::string& name, const std::string& outcome, bool reached);
  /// Clears the status line (Terminal): what follows starts on a clean line.
  void close();

private:
  std::size_t total_, done_ = 0, reached_ = 0;
  ProgressStyle style_;
  std::FILE* out_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  bool status_shown_ = false;
};

}  // namespace rtplan::host
