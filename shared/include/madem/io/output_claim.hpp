#pragma once
// A run's claim on what it writes: an exclusive lock, and a refusal to replace a finished run's
// results unless asked. One rule for every program (madem-dem, fe_contact, madem-table):
//  - an output directory (indent's output_dir, fe_contact --paths) is locked by
//    `<dir>/.madem.lock`, an output file (a packing, a table, an export) by `<file>.lock`:
//    a second run fails at once, naming the holder's pid (flock(2): a killed holder releases it);
//  - fresh (the default): an output file that exists, or an output directory with any entry, is
//    refused — it holds an earlier run's results (or someone else's files);
//  - overwrite (`--overwrite`): the files a previous madem run listed in the directory's manifest
//    (`.madem-outputs`) are removed first, then replaced; files it did not write are kept and
//    named on stderr; an output file is replaced;
//  - restart (`--restart`): continues into the used directory or beside the checkpoint.
// At the end of a successful run the directory's manifest lists every file the run wrote there
// (io::written_files(), recorded by the one write path; after --restart, every file in the
// directory, since the interrupted invocations wrote the others). A run that fails (the claim
// released without finish(): a full disk, a bad input found late) leaves no empty directory it
// created: each one made by the claim or create_output_directory is removed if it is still empty
// (a checkpoint inside keeps it).
#include <string>
#include <vector>

namespace madem::io {

enum class Reuse { fresh, overwrite, restart };

/// Problems that would stop a claim on `path` (a directory if `directory`), without creating or
/// locking anything: for --check. Each is a sentence naming the path.
std::vector<std::string> output_problems(const std::string& path, bool directory, Reuse reuse);

/// Held for the run; releases (and removes) its lock file when destroyed.
class OutputClaim {
 public:
  /// Creates the directory (directory) or checks its parent (file), takes the lock and applies
  /// the reuse rule. Throws Error naming the path and the reason.
  OutputClaim(const std::string& path, bool directory, Reuse reuse);
  ~OutputClaim();
  OutputClaim(const OutputClaim&) = delete;
  OutputClaim& operator=(const OutputClaim&) = delete;

  /// Writes the manifest of a claimed directory: every file io::written_files() lists under it.
  void finish();

 private:
  std::string path_, lock_path_;
  bool directory_ = false, restart_ = false, finished_ = false;
  std::vector<std::string> made_;  // the directories the claim created (the claimed one and parents)
  int fd_ = -1;
};

/// Creates `dir` and its missing parents, recording each directory it made (removed again if a
/// claim is released without finish() and the directory is still empty). Throws Error naming it.
/// Returns the directories it made, deepest last.
std::vector<std::string> create_output_directory(const std::string& dir);

/// Bytes a run may still write at `path` (the nearest existing ancestor's file system, as an
/// unprivileged user: statvfs f_bavail), plus, unless `fresh`, the regular files already in the
/// directory (an --overwrite or --restart may replace them; counted whole, so that the estimate
/// errs towards free). The largest value if it cannot be told (nothing is refused on a guess).
unsigned long long writable_bytes(const std::string& path, Reuse reuse);

/// Every final path written by this process through the one write path (write_atomically).
std::vector<std::string> written_files();
void record_written(const std::string& final_path);

/// Name of a claimed directory's manifest and lock (left out of "is it empty").
inline constexpr const char* manifest_name = ".madem-outputs";
inline constexpr const char* lock_name = ".madem.lock";

}  // namespace madem::io
