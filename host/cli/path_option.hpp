#pragma once
/// The checks of options whose values end up as files or source: every output path option
/// (--out, --json, --record-inputs, ...), where a path that names nothing is a usage error,
/// not the current or the root directory; and --record-name.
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

/// A C++ identifier ([A-Za-z_][A-Za-z0-9_]*): --record-name is pasted into generated source.
inline CLI::Validator cpp_identifier() {
  return CLI::Validator(
      [](const std::string& n) -> std::string {
        const auto word = [](unsigned char c) { return std::isalnum(c) != 0 || c == '_'; };
        if (n.empty() || std::isdigit(static_cast<unsigned char>(n[0])) != 0 || !std::all_of(n.begin(), n.end(), word))
          return "'" + n + "' is not a C++ identifier (letters, digits and _, not starting with a digit)";
        return "";
      },
      "NAME");
}

}  // namespace rtplan::host
