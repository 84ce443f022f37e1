#pragma once
/// The --config option shared by the subcommands: load it, or report the error.
#include <cstdio>
#include <optional>
#include <string>

#include "config/config_loader.hpp"

namespace rtplan::host {

/// The configuration of FILE (the defaults when empty); on error prints
/// "rtplan COMMAND: FILE:LINE:COL: key: problem" and returns nothing.
inline std::optional<PlannerConfig> load_config_option(const char* command, const std::string& file) {
  try {
    return file.empty() ? PlannerConfig{} : load_config(file);
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "rtplan %s: %s\n", command, e.what());
    return std::nullopt;
  }
}

}  // namespace rtplan::host
