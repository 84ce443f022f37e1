// libFuzzer target: the YAML configuration loader. It either returns a configuration that
// the core's validate() accepts or throws ConfigError; anything else is a defect.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "config/config_loader.hpp"
#include "rtplan/planner_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const rtplan::PlannerConfig c = rtplan::host::parse_config(text, "fuzz.yaml");
    rtplan::ErrorDetail detail;
    if (rtplan::validate(c, detail) != rtplan::PlanStatus::Ok) std::abort();  // returned but invalid
    (void)rtplan::host::dump_config(c);
  } catch (const rtplan::host::ConfigError&) {
  }
  return 0;
}
