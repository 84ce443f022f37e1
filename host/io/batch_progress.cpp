#include "io/batch_progress.hpp"

#include <cmath>

namespace rtplan::host {

std::string short_duration(double seconds) {
  const long s = std::lround(seconds < 0.0 ? 0.0 : seconds);
  char buf[32];
  if (s < 60)
    std::snprintf(buf, sizeof buf, "%lds", s);
  else if (s < 3600)
    std::snprintf(buf, sizeof buf, "%ldm%02lds", s / 60, s % 60);
  else
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", s / 3600, (s % 3600) / 60);
  return buf;
}

std::string batch_status(std::size_t done, std::size_t total, std::size_t reached, double elapsed_s) {
  std::string s = std::to_string(done) + "/" + std::to_string(total) + " done, " + std::to_string(reached) +
                  " goals reached";
  if (done > 0) s += " (" + std::to_string(static_cast<int>(std::lround(100.0 * static_cast<double>(reached) / static_cast<double>(done)))) + " %)";
  s += ", " + short_duration(elapsed_s) + " elapsed";
  // The time left at the pace so far; nothing to say before the first item ends.
  if (done > 0 && done < total)
    s += ", about " + short_duration(elapsed_s / static_cast<double>(done) * static_cast<double>(total - done)) + " left";
  return s;
}

BatchProgress::BatchProgress(std::size_t total, ProgressStyle style, std::FILE* out)
    : total_(total), style_(style), out_(out) {}

void BatchProgress::finished(const std::string& name, const std::string& outcome, bool reached) {
  ++done_;
  reached_ += reached ? 1 : 0;
  if (style_ == ProgressStyle::Quiet) return;
  // "\r\033[K": back to the line's start and clear it, so the status line never mixes in.
  if (status_shown_) std::fputs("\r\033[K", out_);
  std::fprintf(out_, "[%zu/%zu] %s: %s\n", done_, total_, name.c_str(), outcome.c_str());
  if (style_ == ProgressStyle::Terminal) {
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    std::fputs(batch_status(done_, total_, reached_, elapsed).c_str(), out_);
    status_shown_ = true;
  }
  std::fflush(out_);
}

void BatchProgress::close() {
  if (status_shown_) std::fputs("\r\033[K", out_);
  status_shown_ = false;
  std::fflush(out_);
}

}  // namespace rtplan::host
