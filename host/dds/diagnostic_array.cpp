#include "dds/diagnostic_array.hpp"

#include <cstdarg>
#include <cstdio>

#include "dds/input_readers.hpp"
#include "rtplan/plan_status.hpp"

namespace rtplan::dds {

DiagnosticArrayBuffer::DiagnosticArrayBuffer(const char* name) {
  copy_text(name_.data(), name_.size(), name);
  status_.name = name_.data();
  status_.message = message_.data();
  status_.hardware_id = const_cast<char*>("rtplan");
  for (std::size_t i = 0; i < kValues; ++i) {
    values_[i].key = keys_[i].data();
    values_[i].value = texts_[i].data();
  }
  bind_sequence(status_.values, values_.data(), kValues, kValues);
  bind_sequence(msg_.status, &status_, 1, 1);
  msg_.header.frame_id = const_cast<char*>("");
}

void DiagnosticArrayBuffer::set(std::size_t i, const char* key, const char* fmt, ...) {
  copy_text(keys_[i].data(), keys_[i].size(), key);
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(texts_[i].data(), texts_[i].size(), fmt, args);
  va_end(args);
}

void DiagnosticArrayBuffer::fill(const DiagnosticsMsg& d) {
  msg_.header.stamp = d.header.stamp;
  const auto st = static_cast<PlanStatus>(d.status);
  if (st == PlanStatus::Ok && !d.stale_state) status_.level = kDiagOk;
  else if (st == PlanStatus::Fallback || st == PlanStatus::BudgetExhausted || (st == PlanStatus::Ok && d.stale_state))
    status_.level = kDiagWarn;
  else status_.level = kDiagError;
  copy_text(message_.data(), message_.size(), d.message[0] != '\0' ? d.message : d.status_name);
  std::size_t i = 0;
  set(i++, "status", "%s", d.status_name);
  set(i++, "cycle", "%llu", static_cast<unsigned long long>(d.cycle));
  set(i++, "cycle_time_us", "%.1f", d.cycle_time_us);
  set(i++, "candidates", "%u", d.candidates);
  set(i++, "feasible", "%u", d.feasible);
  for (std::size_t r = 1; r < kRejectReasonCount; ++r) {
    char key[40];
    std::snprintf(key, sizeof key, "rejected_%s", to_string(static_cast<RejectReason>(r)));
    set(i++, key, "%u", d.rejected[r]);
  }
  set(i++, "stale_state", "%s", d.stale_state ? "true" : "false");
  set(i++, "rejected_inputs", "%u", d.rejected_inputs);
}

}  // namespace rtplan::dds
