#pragma once
// The one write path of every output: a file is written under a temporary name beside its final
// name and renamed into place when complete, so a failed or killed run never leaves a partial
// result under a final name. The temporary is created exclusively (O_CREAT | O_EXCL, by
// mkstemp) with an unpredictable name, `<final>.tmp.XXXXXX`: a file or link planted at a
// predictable temporary name is never followed or overwritten.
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
