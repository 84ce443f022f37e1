#pragma once
/// `rtplan sim --traffic sumo`: interactive scenario folders run among SUMO's traffic, each
/// in a process of its own (cli/child_process.hpp).
#include <atomic>
#include <mutex>
#include <string>
#include <vector>

#include "sim/closed_loop.hpp"

namespace rtplan::host {

/// Whether this rtplan was built with SUMO (libsumo found at configure time).
bool have_sumo();

/// Every planning problem of the interactive scenario folder `dir` among SUMO's traffic
/// (its run files below `out`, with driven.xml); the folder's error row when it is not one
/// or SUMO refuses it. Runs in this process: call it in a child (run_in_child).
std::vector<sim::SimResult> run_interactive(const std::string& dir, const std::string& name, const sim::SimOptions& opt,
                                            const std::string& out);

/// The rows of `dir` (an interactive scenario folder, or a CommonRoad file to convert) among
/// SUMO's traffic, run by run_interactive in a child process of its own; the child keeps
/// them in `record` (each row's inputs `digest`), where this process reads them (empty:
/// interrupted, once `stop` is set; a child that dies is this file's error row). Throws
/// OutputError when the child could not write its files. `busy`: see run_in_child.
std::vector<sim::SimResult> run_folder(const std::string& dir, const std::string& name, const std::string& record,
                                       const std::string& digest, const sim::SimOptions& opt, const std::string& out,
                                       const std::atomic<bool>& stop, std::unique_lock<std::mutex>* busy = nullptr);

}  // namespace rtplan::host
