#pragma once
/// The check every output path option takes (--out, --json, --record-inputs, ...): a path
/// that names nothing is a usage error, not the current or the root directory.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cctype>
#include <string>

namespace rtplan::host {

/// Rejects an empty path and one of blanks only (`--out ""` had written into `/`).
inline CLI::Validator output_path() {
  return CLI::Validator(
      [](const std::string& p) -> std::string {
        if (std::all_of(p.begin(), p.end(), [](unsigned char c) { return std::isspace(c) != 0; }))
          return "an empty path names no output: give a file or folder";
        return "";
      },
      "PATH");
}

}  // namespace rtplan::host
