#include "madem/hdf5/h5.hpp"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "madem/error.hpp"
#include "madem/io/atomic_file.hpp"

namespace madem::h5 {
namespace {

// Silence HDF5's automatic error-stack printing once per process.
void quiet_hdf5() {
  static const bool done = [] {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    return true;
  }();
  (void)done;
}

herr_t iterate_names(hid_t, const char* name, const H5L_info_t*, void* out) {
  static_cast<std::vector<std::string>*>(out)->emplace_back(name);
  return 0;
}

}  // namespace

Handle& Handle::operator=(Handle&& o) noexcept {
  if (this != &o) {
    if (valid() && closer_) closer_(id_);
    id_ = o.id_;
    closer_ = o.closer_;
    o.id_ = H5I_INVALID_HID;
  }
  return *this;
}
Handle::~Handle() {
  if (valid() && closer_) closer_(id_);
}

void Group::fail(const std::string& object, const std::string& what) const {
  throw TableError(file_ + ": " + object + ": " + what);
}

Group Group::create_group(const std::string& name) const {
  // no object modification times in the headers: the same contents give the same bytes
  Handle gcpl(H5Pcreate(H5P_GROUP_CREATE), H5Pclose);
  if (H5Pset_obj_track_times(gcpl.id(), false) < 0) fail(child_path(name), "cannot set group properties");
  hid_t g = H5Gcreate2(id(), name.c_str(), H5P_DEFAULT, gcpl.id(), H5P_DEFAULT);
  if (g < 0) fail(child_path(name), "cannot create group");
  return Group(Handle(g, H5Gclose), file_, child_path(name));
}

Group Group::open_group(const std::string& name) const {
  if (!has_child(name)) fail(child_path(name), "missing group");
  hid_t g = H5Gopen2(id(), name.c_str(), H5P_DEFAULT);
  if (g < 0) fail(child_path(name), "cannot open group (not a group, or file corrupt)");
  return Group(Handle(g, H5Gclose), file_, child_path(name));
}

bool Group::has_child(const std::string& name) const {
  const htri_t r = H5Lexists(id(), name.c_str(), H5P_DEFAULT);
  if (r < 0) fail(child_path(name), "cannot query link (file corrupt?)");
  return r > 0;
}

std::vector<std::string> Group::child_names() const {
  std::vector<std::string> names;
  hsize_t idx = 0;
  if (H5Literate(id(), H5_INDEX_NAME, H5_ITER_INC, &idx, iterate_names, &names) < 0)
    fail(path_, "cannot list members (file corrupt?)");
  return names;
}

namespace {
herr_t attribute_name(hid_t, const char* name, const H5A_info_t*, void* out) {
  static_cast<std::vector<std::string>*>(out)->push_back(name);
  return 0;
}
}  // namespace

std::vector<std::string> Group::attribute_names() const {
  std::vector<std::string> names;
  hsize_t idx = 0;
  if (H5Aiterate2(id(), H5_INDEX_NAME, H5_ITER_INC, &idx, attribute_name, &names) < 0)
    fail(path_, "cannot list attributes (file corrupt?)");
  return names;
}

bool Group::has_attribute(const std::string& name) const {
  const htri_t r = H5Aexists(id(), name.c_str());
  if (r < 0) fail(path_, "cannot query attribute '" + name + "'");
  return r > 0;
}

namespace {
void write_scalar_attribute(const Group& g, const std::string& name, hid_t file_type, hid_t mem_type,
                            const void* value) {
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  if (!space.valid()) g.fail(g.path(), "cannot create dataspace for attribute '" + name + "'");
  Handle attr(H5Acreate2(g.id(), name.c_str(), file_type, space.id(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!attr.valid()) g.fail(g.path(), "cannot create attribute '" + name + "'");
  if (H5Awrite(attr.id(), mem_type, value) < 0) g.fail(g.path(), "cannot write attribute '" + name + "'");
}

Handle open_attribute(const Group& g, const std::string& name) {
  if (!g.has_attribute(name)) g.fail(g.path(), "missing attribute '" + name + "'");
  Handle a(H5Aopen(g.id(), name.c_str(), H5P_DEFAULT), H5Aclose);
  if (!a.valid()) g.fail(g.path(), "cannot open attribute '" + name + "'");
  return a;
}

H5T_class_t attribute_class(const Group& g, const Handle& a, const std::string& name) {
  Handle t(H5Aget_type(a.id()), H5Tclose);
  if (!t.valid()) g.fail(g.path(), "cannot read type of attribute '" + name + "'");
  return H5Tget_class(t.id());
}
}  // namespace

void Group::write_attribute(const std::string& name, double value) const {
  write_scalar_attribute(*this, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value);
}
void Group::write_attribute(const std::string& name, std::int64_t value) const {
  write_scalar_attribute(*this, name, H5T_STD_I64LE, H5T_NATIVE_INT64, &value);
}
void Group::write_attribute(const std::string& name, const std::string& value) const {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  if (!type.valid() || H5Tset_size(type.id(), value.empty() ? 1 : value.size()) < 0 ||
      H5Tset_cset(type.id(), H5T_CSET_UTF8) < 0 || H5Tset_strpad(type.id(), H5T_STR_NULLPAD) < 0)
    fail(path_, "cannot make string type for attribute '" + name + "'");
  const std::string padded = value.empty() ? std::string(1, '\0') : value;
  write_scalar_attribute(*this, name, type.id(), type.id(), padded.data());
}

double Group::read_double_attribute(const std::string& name) const {
  Handle a = open_attribute(*this, name);
  if (attribute_class(*this, a, name) != H5T_FLOAT) fail(path_, "attribute '" + name + "' is not a float");
  double v = 0.0;
  if (H5Aread(a.id(), H5T_NATIVE_DOUBLE, &v) < 0) fail(path_, "cannot read attribute '" + name + "'");
  return v;
}
std::int64_t Group::read_int_attribute(const std::string& name) const {
  Handle a = open_attribute(*this, name);
  if (attribute_class(*this, a, name) != H5T_INTEGER) fail(path_, "attribute '" + name + "' is not an integer");
  std::int64_t v = 0;
  if (H5Aread(a.id(), H5T_NATIVE_INT64, &v) < 0) fail(path_, "cannot read attribute '" + name + "'");
  return v;
}
std::string Group::read_string_attribute(const std::string& name) const {
  Handle a = open_attribute(*this, name);
  if (attribute_class(*this, a, name) != H5T_STRING) fail(path_, "attribute '" + name + "' is not a string");
  Handle t(H5Aget_type(a.id()), H5Tclose);
  if (H5Tis_variable_str(t.id()) > 0) {
    char* s = nullptr;
    Handle mem(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(mem.id(), H5T_VARIABLE);
    if (H5Aread(a.id(), mem.id(), &s) < 0) fail(path_, "cannot read attribute '" + name + "'");
    std::string out = s ? s : "";
    H5free_memory(s);
    return out;
  }
  const std::size_t n = H5Tget_size(t.id());
  std::string buf(n, '\0');
  if (H5Aread(a.id(), t.id(), buf.data()) < 0) fail(path_, "cannot read attribute '" + name + "'");
  const auto end = buf.find('\0');
  if (end != std::string::npos) buf.resize(end);
  return buf;
}

namespace {
// Creates and writes a dataset of rank 1 (cols == 0) or 2, compressed when not tiny, with a
// `unit` attribute.
void write_array(const Group& g, const std::string& name, const void* data, std::size_t n_values, std::size_t cols,
                 hid_t file_type, hid_t mem_type, const std::string& unit) {
  const std::string where = g.child_path(name);
  const int rank = cols == 0 ? 1 : 2;
  if (cols != 0 && n_values % cols != 0) g.fail(where, "data size is not a multiple of the column count");
  const hsize_t dims[2] = {cols == 0 ? n_values : n_values / cols, cols};
  Handle space(H5Screate_simple(rank, dims, nullptr), H5Sclose);
  if (!space.valid()) g.fail(where, "cannot create dataspace");
  Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  if (H5Pset_obj_track_times(dcpl.id(), false) < 0) g.fail(where, "cannot set dataset properties");
  if (n_values >= 64 && dims[0] > 0) {  // compact files: chunked + shuffle + deflate
    if (H5Pset_chunk(dcpl.id(), rank, dims) < 0 || H5Pset_shuffle(dcpl.id()) < 0 || H5Pset_deflate(dcpl.id(), 6) < 0)
      g.fail(where, "cannot set compression");
  }
  Handle ds(H5Dcreate2(g.id(), name.c_str(), file_type, space.id(), H5P_DEFAULT, dcpl.id(), H5P_DEFAULT), H5Dclose);
  if (!ds.valid()) g.fail(where, "cannot create dataset");
  if (n_values > 0 && H5Dwrite(ds.id(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    g.fail(where, "cannot write dataset");
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.id(), unit.size());
  H5Tset_strpad(type.id(), H5T_STR_NULLPAD);
  Handle aspace(H5Screate(H5S_SCALAR), H5Sclose);
  Handle attr(H5Acreate2(ds.id(), "unit", type.id(), aspace.id(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!attr.valid() || H5Awrite(attr.id(), type.id(), unit.data()) < 0) g.fail(where, "cannot write unit attribute");
}

// Opens a dataset, checks class, rank, column count and unit, returns its row count.
Handle open_array(const Group& g, const std::string& name, H5T_class_t cls, std::size_t cols,
                  const std::string& expected_unit, hsize_t& rows) {
  const std::string where = g.child_path(name);
  if (!g.has_child(name)) g.fail(where, "missing dataset");
  Handle ds(H5Dopen2(g.id(), name.c_str(), H5P_DEFAULT), H5Dclose);
  if (!ds.valid()) g.fail(where, "cannot open dataset (not a dataset, or file corrupt)");
  Handle type(H5Dget_type(ds.id()), H5Tclose);
  if (!type.valid() || H5Tget_class(type.id()) != cls)
    g.fail(where, cls == H5T_FLOAT ? "dataset is not floating point" : "dataset is not integer");
  Handle space(H5Dget_space(ds.id()), H5Sclose);
  const int rank = cols == 0 ? 1 : 2;
  if (!space.valid() || H5Sget_simple_extent_ndims(space.id()) != rank)
    g.fail(where, "dataset is not " + std::to_string(rank) + "-D");
  hsize_t dims[2] = {0, 0};
  H5Sget_simple_extent_dims(space.id(), dims, nullptr);
  if (cols != 0 && dims[1] != cols) g.fail(where, "dataset has " + std::to_string(dims[1]) + " columns, expected " + std::to_string(cols));
  rows = dims[0];
  // a corrupt extent must not become a huge allocation: bounded by what the file can hold
  constexpr hsize_t max_elements = hsize_t(1) << 30;  // 8 GiB of doubles
  const hsize_t storage = H5Dget_storage_size(ds.id());
  const hsize_t elements = rows * (cols == 0 ? 1 : cols);
  if (rows > max_elements || elements > max_elements || (elements > 0 && storage == 0 && elements > (hsize_t(1) << 20)))
    g.fail(where, "dataset extent " + std::to_string(rows) + " is not plausible (file corrupt?)");
  if (H5Aexists(ds.id(), "unit") <= 0) g.fail(where, "missing 'unit' attribute");
  Handle attr(H5Aopen(ds.id(), "unit", H5P_DEFAULT), H5Aclose);
  Handle atype(H5Aget_type(attr.id()), H5Tclose);
  if (!attr.valid() || !atype.valid() || H5Tget_class(atype.id()) != H5T_STRING) g.fail(where, "bad 'unit' attribute");
  std::string unit(H5Tget_size(atype.id()), '\0');
  if (H5Aread(attr.id(), atype.id(), unit.data()) < 0) g.fail(where, "cannot read 'unit' attribute");
  if (const auto e = unit.find('\0'); e != std::string::npos) unit.resize(e);
  if (unit != expected_unit) g.fail(where, "unit is '" + unit + "', expected '" + expected_unit + "'");
  return ds;
}
}  // namespace

void Group::write_matrix(const std::string& name, const std::vector<double>& flat, std::size_t cols, const std::string& unit) const {
  write_array(*this, name, flat.data(), flat.size(), cols, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, unit);
}
std::vector<double> Group::read_matrix(const std::string& name, std::size_t cols, const std::string& unit) const {
  hsize_t rows = 0;
  Handle ds = open_array(*this, name, H5T_FLOAT, cols, unit, rows);
  std::vector<double> out(rows * cols);
  if (!out.empty() && H5Dread(ds.id(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
    fail(child_path(name), "cannot read data (file truncated or corrupt?)");
  return out;
}
void Group::write_int_dataset(const std::string& name, const std::vector<std::int64_t>& v, const std::string& unit) const {
  write_array(*this, name, v.data(), v.size(), 0, H5T_STD_I64LE, H5T_NATIVE_INT64, unit);
}
std::vector<std::int64_t> Group::read_int_dataset(const std::string& name, const std::string& unit) const {
  hsize_t rows = 0;
  Handle ds = open_array(*this, name, H5T_INTEGER, 0, unit, rows);
  std::vector<std::int64_t> out(rows);
  if (!out.empty() && H5Dread(ds.id(), H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
    fail(child_path(name), "cannot read data (file truncated or corrupt?)");
  return out;
}

void Group::write_dataset(const std::string& name, const std::vector<double>& values, const std::string& unit) const {
  write_array(*this, name, values.data(), values.size(), 0, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, unit);
}
std::vector<double> Group::read_dataset(const std::string& name, const std::string& expected_unit) const {
  hsize_t rows = 0;
  Handle ds = open_array(*this, name, H5T_FLOAT, 0, expected_unit, rows);
  std::vector<double> out(rows);
  if (!out.empty() && H5Dread(ds.id(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
    fail(child_path(name), "cannot read data (file truncated or corrupt?)");
  return out;
}

// A file being written lives in memory (HDF5's core driver, no backing store) and reaches the
// disk only in commit(), as one image through the one write path (io/atomic_file.hpp: exclusive
// unpredictable temporary, full write, rename). HDF5 itself never writes to disk, so a full disk
// is an error of ours, with the reason, and never a failed H5Fclose that leaves the library with
// an object it cannot close (that ended in a SIGSEGV at exit).
File File::create(const std::string& path, std::size_t userblock_bytes) {
  quiet_hdf5();
  static std::atomic<unsigned long> serial{0};
  const std::string memory_name = path + ".in-memory." + std::to_string(serial++);
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  if (!fapl.valid() || H5Pset_fapl_core(fapl.id(), 1 << 20, 0) < 0)
    throw TableError(path + ": cannot set up the in-memory HDF5 file");
  Handle fcpl(H5Pcreate(H5P_FILE_CREATE), H5Pclose);  // the root group without modification times
  if (!fcpl.valid() || H5Pset_obj_track_times(fcpl.id(), false) < 0 ||
      (userblock_bytes > 0 && H5Pset_userblock(fcpl.id(), userblock_bytes) < 0))
    throw TableError(path + ": cannot set up the in-memory HDF5 file");
  hid_t f = H5Fcreate(memory_name.c_str(), H5F_ACC_TRUNC, fcpl.id(), fapl.id());
  if (f < 0) throw TableError(path + ": cannot create the HDF5 file");
  return File(Group(Handle(f, H5Fclose), path, "/"), path, memory_name, userblock_bytes);
}

File File::open_read_only(const std::string& path) {
  quiet_hdf5();
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);  // follows links
  if (ec && ec == std::errc::too_many_symbolic_link_levels) throw TableError(path + ": a loop of symbolic links");
  if (ec || !std::filesystem::exists(st)) throw TableError(path + ": file not found");
  if (std::filesystem::is_directory(st)) throw TableError(path + ": is a directory, not an HDF5 file");
  // a device or a pipe would be read for ever (or block): only regular files
  if (!std::filesystem::is_regular_file(st)) throw TableError(path + ": not a regular file (a device, pipe or socket)");
  const htri_t is_h5 = H5Fis_hdf5(path.c_str());
  if (is_h5 <= 0) throw TableError(path + ": not an HDF5 file (or truncated/corrupt)");
  hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) throw TableError(path + ": cannot open HDF5 file (truncated or corrupt?)");
  return File(Group(Handle(f, H5Fclose), path, "/"), path, "");
}

void File::commit() {
  if (tmp_path_.empty() || committed_) return;
  if (H5Fflush(root_.id(), H5F_SCOPE_GLOBAL) < 0) throw TableError(final_path_ + ": flush failed");
  const ssize_t size = H5Fget_file_image(root_.id(), nullptr, 0);
  if (size < 0) throw TableError(final_path_ + ": cannot take the file image");
  std::string image(static_cast<std::size_t>(size), '\0');
  if (H5Fget_file_image(root_.id(), image.data(), image.size()) != size)
    throw TableError(final_path_ + ": cannot take the file image");
  root_ = Group(Handle(), final_path_, "/");  // closes the in-memory file
  if (userblock_ > 0) {  // (the image starts at the superblock: the user block goes in front)
    std::string block(userblock_, '\0');
    if (seal_) {
      const std::string text = seal_(image);
      if (text.size() > userblock_) throw TableError(final_path_ + ": the seal does not fit the user block");
      std::copy(text.begin(), text.end(), block.begin());
    }
    image.insert(0, block);
  } else if (seal_) {
    throw TableError(final_path_ + ": no user block to seal");
  }
  try {
    io::write_atomically(final_path_, image);
  } catch (const Error& e) {
    throw TableError(e.what());
  }
  committed_ = true;
}

File::~File() {
  if (!tmp_path_.empty() && !committed_) root_ = Group(Handle(), final_path_, "/");  // nothing on disk to remove
}

}  // namespace madem::h5
