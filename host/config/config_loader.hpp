#pragma once
/// YAML configuration (Frenetix users write YAML) mapped onto rtplan::PlannerConfig.
/// Unknown sections or keys, wrong types and out-of-range values are errors that name the
/// file, line, column and key.
#include <stdexcept>
#include <string>
#include <vector>

#include "rtplan/planner_config.hpp"

namespace rtplan::host {

/// A configuration error; what() reads "FILE:LINE:COL: key: problem".
class ConfigError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// One configurable field: its dotted key, unit and where it lives.
struct ConfigField {
  std::string key;        ///< e.g. "sampling.t_min"
  std::string unit;       ///< e.g. "s"
  double* real = nullptr;          ///< set for floating-point fields
  std::uint32_t* count = nullptr;  ///< set for integer fields
  bool* flag = nullptr;            ///< set for switches (YAML true / false)
};

/// Every field of `config`, in a fixed order.
std::vector<ConfigField> config_fields(PlannerConfig& config);
/// Loads FILE over the defaults and validates the result with the core's rules.
PlannerConfig load_config(const std::string& path);
/// Parses YAML text (`name` appears in messages) over the defaults and validates it.
PlannerConfig parse_config(const std::string& text, const std::string& name);
/// The configuration as YAML, every field with its unit as a comment.
std::string dump_config(const PlannerConfig& config);

}  // namespace rtplan::host
