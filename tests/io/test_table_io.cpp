// Table files: bit-exact round trip with all attributes; every kind of bad file gives its
// own message naming file and dataset; a failed write leaves no file behind.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "madem/error.hpp"
#include "madem/hdf5/h5.hpp"
#include "madem/table/table_io.hpp"
#include "support/table_fixtures.hpp"

using namespace madem;
using namespace madem::table;
namespace fs = std::filesystem;

namespace {
fs::path temp_dir() {
  const fs::path d = fs::temp_directory_path() / ("madem_io_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}
std::string written(const std::string& name) {
  static const ContactTable t = test::silica_table(AnalyticLaw::jkr, 7.0, 3, 50);
  const std::string path = (temp_dir() / name).string();
  write_table(t, path);
  return path;
}
std::string error_of(const std::string& path) {
  try {
    read_table(path);
  } catch (const TableError& e) {
    return e.what();
  }
  return "";
}
// Edits a written file with the raw HDF5 API (to make bad fixtures).
void edit(const std::string& path, void (*f)(hid_t)) {
  hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  f(file);
  H5Fclose(file);
}
void set_string_attribute(hid_t obj, const char* name, const char* value) {
  H5Adelete(obj, name);
  hid_t t = H5Tcopy(H5T_C_S1);
  H5Tset_size(t, std::strlen(value));
  hid_t s = H5Screate(H5S_SCALAR);
  hid_t a = H5Acreate2(obj, name, t, s, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, t, value);
  H5Aclose(a);
  H5Sclose(s);
  H5Tclose(t);
}
}  // namespace

TEST(TableIO, RoundTripIsBitExact) {
  const ContactTable t = test::silica_table(AnalyticLaw::maugis_dugdale, 7.0, 4, 120);
  const std::string path = (temp_dir() / "roundtrip.h5").string();
  write_table(t, path);
  const ContactTable r = read_table(path);
  EXPECT_EQ(r.format_version_major, format_major);
  EXPECT_EQ(r.format_version_minor, format_minor);
  EXPECT_EQ(r.provenance.creator, t.provenance.creator);
  EXPECT_EQ(r.provenance.git_commit, t.provenance.git_commit);
  EXPECT_EQ(r.provenance.created_utc, t.provenance.created_utc);
  EXPECT_EQ(r.provenance.source, t.provenance.source);
  EXPECT_EQ(r.provenance.input_config, t.provenance.input_config);
  EXPECT_EQ(r.provenance.description, t.provenance.description);
  ASSERT_EQ(r.pairs.size(), t.pairs.size());
  for (const auto& p : t.pairs) {
    const PairTable& q = r.pair(p.name);
    EXPECT_EQ(q.body1.name, p.body1.name);
    EXPECT_EQ(q.body2.youngs_modulus_GPa, p.body2.youngs_modulus_GPa);
    EXPECT_EQ(q.body2.poisson_ratio, p.body2.poisson_ratio);
    EXPECT_EQ(q.effective_modulus_GPa, p.effective_modulus_GPa);
    EXPECT_EQ(q.work_of_adhesion, p.work_of_adhesion);
    EXPECT_EQ(q.equilibrium_gap_nm, p.equilibrium_gap_nm);
    EXPECT_EQ(q.lj_r0_nm, p.lj_r0_nm);
    EXPECT_EQ(q.lj_energy_density, p.lj_energy_density);
    EXPECT_EQ(q.normal_model, p.normal_model);
    EXPECT_EQ(q.mesh_info, p.mesh_info);
    ASSERT_EQ(q.radii.size(), p.radii.size());
    for (std::size_t i = 0; i < p.radii.size(); ++i) {
      const auto &a = p.radii[i], &b = q.radii[i];
      EXPECT_EQ(a.radius_nm, b.radius_nm);
      EXPECT_EQ(a.tabor_parameter, b.tabor_parameter);
      EXPECT_EQ(a.maugis_parameter, b.maugis_parameter);
      EXPECT_EQ(a.convergence_info, b.convergence_info);
      for (Branch br : {Branch::loading, Branch::retraction}) {
        EXPECT_EQ(a.branch(br).approach_nm, b.branch(br).approach_nm);  // vector ==: bitwise equal doubles
        EXPECT_EQ(a.branch(br).force_nN, b.branch(br).force_nN);
        EXPECT_EQ(a.branch(br).energy_aJ, b.branch(br).energy_aJ);
        EXPECT_EQ(a.branch(br).contact_radius_nm, b.branch(br).contact_radius_nm);
      }
      for (auto m : {&RadiusCurves::jump_in, &RadiusCurves::pull_off}) {
        EXPECT_EQ((a.*m).present, (b.*m).present);
        EXPECT_EQ((a.*m).approach_nm, (b.*m).approach_nm);
        EXPECT_EQ((a.*m).force_before_nN, (b.*m).force_before_nN);
        EXPECT_EQ((a.*m).force_after_nN, (b.*m).force_after_nN);
        EXPECT_EQ((a.*m).energy_before_aJ, (b.*m).energy_before_aJ);
        EXPECT_EQ((a.*m).energy_after_aJ, (b.*m).energy_after_aJ);
      }
    }
  }
}

TEST(TableIO, MissingFile) {
  const std::string e = error_of("/nonexistent/dir/table.h5");
  EXPECT_NE(e.find("/nonexistent/dir/table.h5: file not found"), std::string::npos) << e;
}

TEST(TableIO, NotHDF5) {
  const std::string path = (temp_dir() / "text.h5").string();
  std::ofstream(path) << "this is not an HDF5 file\n";
  const std::string e = error_of(path);
  EXPECT_NE(e.find(path + ": not an HDF5 file"), std::string::npos) << e;
}

TEST(TableIO, TruncatedFile) {
  const std::string path = written("truncated.h5");
  fs::resize_file(path, fs::file_size(path) / 2);
  const std::string e = error_of(path);
  EXPECT_NE(e.find(path), std::string::npos) << e;
  EXPECT_TRUE(e.find("truncated") != std::string::npos || e.find("corrupt") != std::string::npos) << e;
}

TEST(TableIO, WrongMajorVersion) {
  const std::string path = written("version.h5");
  edit(path, [](hid_t f) { set_string_attribute(f, "format_version", "2.0"); });
  const std::string e = error_of(path);
  EXPECT_NE(e.find("unsupported format_version 2.0"), std::string::npos) << e;
}

TEST(TableIO, NewerMinorVersionIsAccepted) {
  const std::string path = written("minor.h5");
  edit(path, [](hid_t f) { set_string_attribute(f, "format_version", "1.7"); });
  EXPECT_EQ(read_table(path).format_version_minor, 7);
}

TEST(TableIO, NotAContactTable) {
  const std::string path = written("format.h5");
  edit(path, [](hid_t f) { set_string_attribute(f, "format", "something-else"); });
  EXPECT_NE(error_of(path).find("not a MADEM contact table"), std::string::npos);
}

TEST(TableIO, MissingDatasetIsNamed) {
  const std::string path = written("missing.h5");
  edit(path, [](hid_t f) { H5Ldelete(f, "/pairs/particle-particle/radius_001/retraction/force", H5P_DEFAULT); });
  const std::string e = error_of(path);
  EXPECT_NE(e.find(path + ": /pairs/particle-particle/radius_001/retraction/force: missing dataset"), std::string::npos) << e;
}

TEST(TableIO, WrongUnitIsNamed) {
  const std::string path = written("unit.h5");
  edit(path, [](hid_t f) {
    hid_t d = H5Dopen2(f, "/pairs/particle-substrate/radius_000/loading/force", H5P_DEFAULT);
    set_string_attribute(d, "unit", "N");
    H5Dclose(d);
  });
  const std::string e = error_of(path);
  EXPECT_NE(e.find("radius_000/loading/force: unit is 'N', expected 'nN'"), std::string::npos) << e;
}

TEST(TableIO, MismatchedLengthsAreNamed) {
  const std::string path = written("length.h5");
  edit(path, [](hid_t f) {
    const char* name = "/pairs/particle-particle/radius_000/loading/energy";
    H5Ldelete(f, name, H5P_DEFAULT);
    const hsize_t n = 3;
    const double v[3] = {0, 0, 0};
    hid_t s = H5Screate_simple(1, &n, nullptr);
    hid_t d = H5Dcreate2(f, name, H5T_IEEE_F64LE, s, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v);
    set_string_attribute(d, "unit", "aJ");
    H5Dclose(d);
    H5Sclose(s);
  });
  const std::string e = error_of(path);
  EXPECT_NE(e.find("radius_000/loading: datasets approach/force/energy/contact_radius differ in length"), std::string::npos) << e;
}

TEST(TableIO, NonMonotoneApproachIsRejected) {
  const std::string path = written("order.h5");
  edit(path, [](hid_t f) {
    hid_t d = H5Dopen2(f, "/pairs/particle-particle/radius_002/retraction/approach", H5P_DEFAULT);
    double v[4];
    hsize_t start = 10, count = 4;
    hid_t fs_ = H5Dget_space(d);
    H5Sselect_hyperslab(fs_, H5S_SELECT_SET, &start, nullptr, &count, nullptr);
    hid_t ms = H5Screate_simple(1, &count, nullptr);
    H5Dread(d, H5T_NATIVE_DOUBLE, ms, fs_, H5P_DEFAULT, v);
    std::swap(v[0], v[3]);
    H5Dwrite(d, H5T_NATIVE_DOUBLE, ms, fs_, H5P_DEFAULT, v);
    H5Sclose(ms);
    H5Sclose(fs_);
    H5Dclose(d);
  });
  const std::string e = error_of(path);
  EXPECT_NE(e.find("pair 'particle-particle', radius"), std::string::npos) << e;
  EXPECT_NE(e.find("retraction: approach must be non-decreasing"), std::string::npos) << e;
}

TEST(TableIO, InvalidTableIsNotWritten) {
  ContactTable t = test::silica_table(AnalyticLaw::dmt, 7.0, 3, 40);
  t.pairs[0].radii[1].radius_nm = t.pairs[0].radii[0].radius_nm;  // not increasing
  const fs::path path = temp_dir() / "invalid.h5";
  EXPECT_THROW(write_table(t, path.string()), TableError);
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path.string() + ".tmp"));
}

TEST(TableIO, UnwritableDirectoryIsReported) {
  const ContactTable t = test::silica_table(AnalyticLaw::dmt, 7.0, 3, 40);
  try {
    write_table(t, "/nonexistent/dir/out.h5");
    FAIL();
  } catch (const TableError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/out.h5: cannot create the output file: No such file or directory"), std::string::npos) << e.what();
  }
}
