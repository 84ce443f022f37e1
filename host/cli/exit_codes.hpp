#pragma once
/// Exit codes of the rtplan CLI (documented in README.md).

namespace rtplan::host {

inline constexpr int kExitOk = 0;            ///< success (a fallback plan counts as success)
inline constexpr int kExitInternal = 1;      ///< internal failure (a bug: please report)
inline constexpr int kExitBadInput = 2;      ///< bad command line, configuration or input file
inline constexpr int kExitOutput = 3;        ///< an output file could not be written
inline constexpr int kExitPlanError = 4;     ///< the planner returned an error status
inline constexpr int kExitInterrupted = 130; ///< stopped by SIGINT/SIGTERM; finished work is kept (128 + SIGINT)

}  // namespace rtplan::host
