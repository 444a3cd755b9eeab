#pragma once
// A text output: composed in memory, then written in one piece under an exclusive temporary name
// and renamed into place by commit() (madem/io/atomic_file.hpp): a failed or killed run never
// leaves a half-written result under the final name, a failed write leaves no temporary, and
// nothing planted at a temporary name is followed.
#include <filesystem>
#include <sstream>
#include <string>

#include "madem/io/atomic_file.hpp"

namespace madem::dem {

class OutputFile {
 public:
  explicit OutputFile(std::filesystem::path path) : path_(std::move(path)) { out_.precision(10); }
  std::ostream& stream() { return out_; }
  /// Writes the file; throws Error with the file and the reason (e.g. "No space left on device").
  void commit() { io::write_atomically(path_.string(), out_.str()); }

 private:
  std::filesystem::path path_;
  std::ostringstream out_;
};

/// `text` into `path` atomically.
inline void write_file_atomically(const std::filesystem::path& path, const std::string& text) {
  io::write_atomically(path.string(), text);
}

}  // namespace madem::dem
