#pragma once
// The one write path of every output: a file is written complete before it gets its final name,
// so a failed or killed run never leaves a partial result under a final name. Where the file
// system allows it the file is written unnamed (O_TMPFILE, in the target directory) and linked
// at the final name when complete — a run killed by SIGKILL in the middle of a write leaves
// nothing; when it replaces an earlier file it is linked at a fresh unpredictable name
// `<final>.tmp.XXXXXXXX` and renamed over it (a kill in the two system calls between is the only
// way to leave that name). Elsewhere a temporary is created exclusively (O_CREAT | O_EXCL, by
// mkstemp) as `<final>.tmp.XXXXXX` and renamed into place. A file or link planted at a
// predictable temporary name is never followed or overwritten. Files get 0666 less the umask.
#include <string>

namespace madem::io {

/// An empty file beside `final_path`, created exclusively, and its open descriptor (the
/// caller closes it). Throws Error naming `final_path` and the reason (errno text).
struct Temporary {
  std::string path;
  int fd = -1;
};
Temporary create_temporary_beside(const std::string& final_path);

/// Writes `text` to `final_path` atomically: temporary, full write, close, rename. On any
/// failure the temporary is removed, the previous file of that name is left as it was, and an
/// Error names the file and the reason ("No space left on device").
void write_atomically(const std::string& final_path, const std::string& text);

/// Renames `from` over `to`; on failure removes `from` and throws Error naming `to`.
void move_into_place(const std::string& from, const std::string& to);

/// strerror(e) as a string (thread-safe).
std::string errno_text(int e);

}  // namespace madem::io
