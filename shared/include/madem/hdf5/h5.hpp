#pragma once
// Thin RAII layer over the HDF5 C API (HighFive is not packaged in Debian 12).
// Every call is checked; failures throw madem::TableError naming the file and the object
// path. HDF5's own error printing is switched off: our messages replace it.
// Not thread-safe (Debian's HDF5 is built without --enable-threadsafe): keep I/O outside
// OpenMP regions.
#include <hdf5.h>

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace madem::h5 {

/// Owns one hid_t and closes it with the matching H5*close.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& o) noexcept : id_(o.id_), closer_(o.closer_) { o.id_ = H5I_INVALID_HID; }
  Handle& operator=(Handle&& o) noexcept;
  ~Handle();
  hid_t id() const { return id_; }
  bool valid() const { return id_ >= 0; }

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer closer_ = nullptr;
};

/// A group (or the file root) with the file name and path kept for error messages.
class Group {
 public:
  Group(Handle h, std::string file, std::string path) : h_(std::move(h)), file_(std::move(file)), path_(std::move(path)) {}
  hid_t id() const { return h_.id(); }
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  std::string child_path(const std::string& name) const { return path_ == "/" ? "/" + name : path_ + "/" + name; }

  Group create_group(const std::string& name) const;
  Group open_group(const std::string& name) const;
  bool has_child(const std::string& name) const;
  std::vector<std::string> child_names() const;

  // Attributes on this group.
  void write_attribute(const std::string& name, double value) const;
  void write_attribute(const std::string& name, std::int64_t value) const;
  void write_attribute(const std::string& name, const std::string& value) const;
  double read_double_attribute(const std::string& name) const;
  std::int64_t read_int_attribute(const std::string& name) const;
  std::string read_string_attribute(const std::string& name) const;
  bool has_attribute(const std::string& name) const;
  std::vector<std::string> attribute_names() const;

  // 1-D double datasets with a `unit` attribute (H5MD convention).
  void write_dataset(const std::string& name, const std::vector<double>& values, const std::string& unit) const;
  /// Reads a 1-D double dataset; checks its `unit` attribute equals `expected_unit`.
  std::vector<double> read_dataset(const std::string& name, const std::string& expected_unit) const;

  /// 2-D row-major double dataset [rows][cols] from a flat array (e.g. n×3 positions).
  void write_matrix(const std::string& name, const std::vector<double>& flat, std::size_t cols, const std::string& unit) const;
  std::vector<double> read_matrix(const std::string& name, std::size_t cols, const std::string& expected_unit) const;
  /// 1-D int64 dataset (ids, flags).
  void write_int_dataset(const std::string& name, const std::vector<std::int64_t>& values, const std::string& unit) const;
  std::vector<std::int64_t> read_int_dataset(const std::string& name, const std::string& expected_unit) const;

  [[noreturn]] void fail(const std::string& object, const std::string& what) const;

 private:
  Handle h_;
  std::string file_, path_;
};

/// An HDF5 file. create() builds it in memory and commit() writes it through the atomic write
/// path (madem/io/atomic_file.hpp): a crashed or failed writer never leaves a partial file under
/// the final name, nor a temporary, and a full disk is an Error with the reason.
class File {
 public:
  /// `userblock_bytes` > 0 (a power of two ≥ 512): the file starts with that many bytes the HDF5
  /// library ignores (its user block), which seal() fills at commit.
  static File create(const std::string& path, std::size_t userblock_bytes = 0);
  static File open_read_only(const std::string& path);
  Group& root() { return root_; }
  const Group& root() const { return root_; }
  /// At commit, the user block gets `text(rest)`, rest = the file's bytes after the user block
  /// (a digest of them, say); the text must fit the user block.
  void seal(std::function<std::string(std::string_view rest)> text) { seal_ = std::move(text); }
  /// Flushes, closes and writes the file to its final name atomically.
  void commit();
  ~File();
  File(File&& o) noexcept
      : root_(std::move(o.root_)), final_path_(std::move(o.final_path_)),
        tmp_path_(std::exchange(o.tmp_path_, std::string())), committed_(o.committed_),
        userblock_(o.userblock_), seal_(std::move(o.seal_)) {}
  File& operator=(File&&) = delete;

 private:
  File(Group root, std::string final_path, std::string tmp_path, std::size_t userblock = 0)
      : root_(std::move(root)), final_path_(std::move(final_path)), tmp_path_(std::move(tmp_path)),
        userblock_(userblock) {}
  Group root_;
  std::string final_path_, tmp_path_;
  bool committed_ = false;
  std::size_t userblock_ = 0;
  std::function<std::string(std::string_view)> seal_;
};

}  // namespace madem::h5
