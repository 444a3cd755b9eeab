#pragma once
// An output file written as <name>.tmp and renamed into place by commit(): a failed or
// killed run never leaves a half-written result under the final name.
#include <filesystem>
#include <fstream>
#include <string>

#include "madem/error.hpp"

namespace madem::dem {

class OutputFile {
 public:
  explicit OutputFile(const std::filesystem::path& path)
      : path_(path), tmp_(path.string() + ".tmp"), out_(tmp_) {
    if (!out_) throw Error(path.string() + ": cannot write output file");
    out_.precision(10);
  }
  std::ofstream& stream() { return out_; }
  void commit() {
    out_.close();
    if (!out_) throw Error(path_.string() + ": write failed");
    std::filesystem::rename(tmp_, path_);
  }
  ~OutputFile() {
    if (out_.is_open()) {
      out_.close();
      std::error_code ec;
      std::filesystem::remove(tmp_, ec);
    }
  }

 private:
  std::filesystem::path path_;
  std::string tmp_;
  std::ofstream out_;
};

/// `text` into `path` through an OutputFile (temporary name, renamed when complete).
inline void write_file_atomically(const std::filesystem::path& path, const std::string& text) {
  OutputFile out(path);
  out.stream() << text;
  out.commit();
}

}  // namespace madem::dem
