#pragma once
/// rtplan's cycle diagnostics as ROS's standard diagnostic_msgs/DiagnosticArray on
/// /diagnostics, the topic Autoware's and every ROS monitoring tool reads. Fixed storage:
/// filling allocates nothing.
#include <array>

#include "dds/ros_messages.hpp"
#include "rtplan/reject_reason.hpp"

namespace rtplan::dds {

/// diagnostic_msgs/DiagnosticStatus levels.
enum DiagnosticLevel : std::uint8_t { kDiagOk = 0, kDiagWarn = 1, kDiagError = 2, kDiagStale = 3 };

/// One DiagnosticStatus named `name` ("rtplan: planner") per message.
class DiagnosticArrayBuffer {
public:
  explicit DiagnosticArrayBuffer(const char* name);
  DiagnosticArrayBuffer(const DiagnosticArrayBuffer&) = delete;
  DiagnosticArrayBuffer& operator=(const DiagnosticArrayBuffer&) = delete;
  /// The level from the status (Ok: OK; Fallback or a stale state: WARN; Emergency or an
  /// error: ERROR), the message, and as values the status name, cycle, cycle time,
  /// candidates, feasible, the rejections per reason, stale state and rejected inputs.
  void fill(const DiagnosticsMsg& d);
  [[nodiscard]] const DiagnosticArrayMsg& msg() const { return msg_; }

private:
  static constexpr std::size_t kValues = 7 + kRejectReasonCount - 1;
  void set(std::size_t i, const char* key, const char* fmt, ...);
  DiagnosticArrayMsg msg_{};
  DiagnosticStatusMsg status_{};
  std::array<KeyValueMsg, kValues> values_{};
  std::array<std::array<char, 40>, kValues> keys_{};
  std::array<std::array<char, 40>, kValues> texts_{};
  std::array<char, 128> message_{};
  std::array<char, 48> name_{};
};

}  // namespace rtplan::dds
