#pragma once
/// The stop flag of the long-running DDS commands (node, supervisor): set by SIGINT/SIGTERM.
#include <atomic>
#include <csignal>

namespace rtplan::host {

inline std::atomic<bool> g_stop_requested{false};
extern "C" inline void on_stop_requested(int) { g_stop_requested = true; }

/// Clears the flag and routes SIGINT and SIGTERM to it; the command polls it.
inline const std::atomic<bool>& install_stop_flag() {
  g_stop_requested = false;
  std::signal(SIGINT, on_stop_requested);
  std::signal(SIGTERM, on_stop_requested);
  return g_stop_requested;
}

}  // namespace rtplan::host
