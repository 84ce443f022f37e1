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

/// A digest of what the runs of `file` are made from: `settings` (the configuration and the
/// options, as text) and the bytes of the file (of a folder: each file's name and bytes, in
/// name order); 16 hex digits (FNV-1a, 64 bits). Empty when the file cannot be read.
std::string input_digest(const std::string& file, const std::string& settings);

/// The rows a previous (interrupted) run kept at `path` for the argument `file`, if any,
/// readable, of this very file or folder (a record of another file of the same name is run
/// again, not reused; a folder's rows name the CommonRoad file in it) and made from the
/// same inputs (`digest`: another configuration, other options or an edited file run again,
/// with a line on stderr saying so).
bool load_record(const std::string& path, const std::string& file, const std::string& digest, std::vector<sim::SimResult>& rows);

/// Takes OUT/.lock for this process (created with OUT): one batch at a time writes into an
/// output folder (two had left the summary of the last one only). False with `error` saying
/// so when another process holds it (a folder that cannot hold a lock is left to the
/// writes to report); the lock holds to the process's end.
bool lock_output(const std::string& out, std::string& error);

/// The row of a file that could not run: outcome error, `message` says why.
sim::SimResult error_row(const std::string& name, const std::string& message);

}  // namespace rtplan::host
