#pragma once
// Output directories of the commands: never silently mixed with a previous run.

#include <optional>
#include <string>
#include <vector>

#include "mc/dir_lock.hpp"

namespace mast::cli {

/// The files `mast run` and `mast replay` write.
const std::vector<std::string>& run_output_names();
/// The files `mast mc` and `mast merge` write.
const std::vector<std::string>& campaign_output_names();

/// Makes dir ready for a new set of outputs. When dir already holds any of the named files (or their
/// temporaries NAME.part, NAME.tmp.PID), it is refused with a message on stderr unless force, in which
/// case those files (only those) are removed first. Returns false (after printing why) when
/// the directory is refused or cannot be created.
bool prepare_out_dir(const std::string& command, const std::string& dir,
                     const std::vector<std::string>& names, bool force);

/// Takes the exclusive lock on dir (creating it), held until the returned lock is destroyed.
/// When another process holds it, prints why (naming its PID) and returns nothing: the command
/// then exits 2.
std::optional<DirLock> lock_out_dir(const std::string& command, const std::string& dir);

/// The temporaries of `mast run` outputs in dir (NAME.part, NAME.tmp.PID), comma separated, or
/// "": what a run that could not finish leaves (for its message).
std::string unfinished_outputs(const std::string& dir);

}  // namespace mast::cli
