#pragma once
/// The batch's bookkeeping of `rtplan sim`: a name per scenario file or folder, where its
/// rows are kept as soon as it finishes (OUT/runs/<name>.json, what --resume reads), and the
/// error row of a file that could not run.
#include <string>
#include <vector>

#include "sim/closed_loop.hpp"

namespace rtplan::host {

/// A name per scenario file or folder, unique in the batch: the file's stem (a folder's
/// name, with or without a trailing slash), and where two share it (the same name in two
/// folders) the stem and a hash of the path as given. It names the run folder and the record.
std::vector<std::string> run_names(const std::vector<std::string>& files);

/// Where the rows of one scenario file are kept as soon as it finishes.
std::string run_record(const std::string& out, const std::string& name);

/// The rows a previous (interrupted) run kept at `path` for the argument `file`, if any,
/// readable and of this very file or folder (a record of another file of the same name is
/// run again, not reused; a folder's rows name the CommonRoad file in it).
bool load_record(const std::string& path, const std::string& file, std::vector<sim::SimResult>& rows);

/// The row of a file that could not run: outcome error, `message` says why.
sim::SimResult error_row(const std::string& name, const std::string& message);

}  // namespace rtplan::host
