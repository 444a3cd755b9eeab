// Error estimates stored with a table (format 1.1; shared/…/table/error_estimates.hpp): the
// Richardson mesh error against an error of known size, the node check against the analytic
// JKR table (exact between radii in Maugis' variables) and against a known misfit, and the
// round trip of both through the file, with validate() refusing inconsistent records.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <filesystem>

#include "madem/error.hpp"
#include "madem/table/error_estimates.hpp"
#include "madem/table/table_io.hpp"
#include "madem/units.hpp"
#include "support/table_fixtures.hpp"

using namespace madem;
using namespace madem::table;

namespace {

// One JKR pair with radii {R0, the midpoint in R*^{1/3}, R1}.
PairTable jkr_with_midpoint(double r0, double r1) {
  AnalyticTableSpec s = test::silica_spec(AnalyticLaw::jkr, 7.0, 2, 400);
  s.pairs.resize(1);
  s.pairs[0].radii_nm = {r0, midpoint_radius(r0, r1), r1};
  return make_analytic_table(s, "version: 1\n# test\n").pairs[0];
}

// A copy of `r` with every force scaled by `factor` (what a mesh error ∝ h² does to a curve in this test).
RadiusCurves scaled(const RadiusCurves& r, double factor) {
  RadiusCurves c = r;
  for (BranchCurve* b : {&c.loading, &c.retraction})
    for (double& f : b->force_nN) f *= factor;
  return c;
}

// A JKR table whose first pair carries synthetic estimates: mesh errors from a run 0.4 % off,
// node checks of force error 0.002 (passes) and 0.02 (fails) at δ = 1.5 nm.
ContactTable table_with_estimates(std::size_t samples) {
  ContactTable t = test::silica_table(AnalyticLaw::jkr, 7.0, 3, samples);
  PairTable& p = t.pairs[0];
  for (RadiusCurves& r : p.radii) r.mesh_error = mesh_error_estimate(p, r, scaled(r, 1.0 + 4e-3), 2.0, 2.0);
  p.mesh_error_method = "test: synthetic";
  p.node_force_tolerance = 0.01;
  p.node_jump_tolerance_nm = 0.0165;
  for (std::size_t i = 0; i + 1 < p.radii.size(); ++i) {
    NodeCheck c;
    c.radius_low_nm = p.radii[i].radius_nm;
    c.radius_high_nm = p.radii[i + 1].radius_nm;
    c.radius_mid_nm = midpoint_radius(c.radius_low_nm, c.radius_high_nm);
    c.force_error = i == 0 ? 0.002 : 0.02;
    c.force_error_approach_nm = 1.5;
    c.jump_in_error_nm = 1e-4;
    c.pull_off_error_nm = 2e-4;
    c.passed = c.force_error <= 0.01;
    p.node_checks.push_back(c);
  }
  return t;
}

}  // namespace

TEST(ErrorEstimates, MidpointIsTheMiddleInCubeRootRadius) {
  const double m = midpoint_radius(3.0, 6.0);
  EXPECT_NEAR(std::cbrt(m), 0.5 * (std::cbrt(3.0) + std::cbrt(6.0)), 1e-15);
}

// Fine run F(1 + ε), coarse F(1 + 4ε) (order 2, cells twice as large): Richardson returns ε|F|
// at every sample, and a jump moved by 3Δ in the coarse run gives Δ.
TEST(ErrorEstimates, RichardsonRecoversAKnownSecondOrderError) {
  const PairTable p = jkr_with_midpoint(4.0, 5.0);
  const RadiusCurves& exact = p.radii[1];
  const double eps = 1e-3;
  const RadiusCurves fine = scaled(exact, 1.0 + eps);
  RadiusCurves coarse = scaled(exact, 1.0 + 4.0 * eps);
  coarse.pull_off.approach_nm += 3.0 * 2e-4;
  const MeshError m = mesh_error_estimate(p, fine, coarse, 2.0, 2.0);
  ASSERT_TRUE(m.present);
  ASSERT_EQ(m.loading_force_nN.size(), fine.loading.size());
  ASSERT_EQ(m.retraction_force_nN.size(), fine.retraction.size());
  for (std::size_t i = 0; i < fine.loading.size(); ++i)
    EXPECT_NEAR(m.loading_force_nN[i], eps * std::abs(exact.loading.force_nN[i]), 1e-12 * (1.0 + std::abs(exact.loading.force_nN[i])));
  for (std::size_t i = 0; i < fine.retraction.size(); ++i)
    EXPECT_NEAR(m.retraction_force_nN[i], eps * std::abs(exact.retraction.force_nN[i]),
                1e-12 * (1.0 + std::abs(exact.retraction.force_nN[i])));
  EXPECT_NEAR(m.pull_off_approach_nm, 2e-4, 1e-15);
  EXPECT_EQ(m.jump_in_approach_nm, 0.0);
  // most tensile force: |(1+ε) − (1+4ε)| F_min / 3 = ε |F_min|
  double f_min = 0.0;
  for (double f : exact.retraction.force_nN) f_min = std::min(f_min, f);
  EXPECT_NEAR(m.pull_off_force_nN, eps * std::abs(f_min), 1e-12 * std::abs(f_min));
  // relative to the stored (fine) force: ε|F| / ((1 + ε)|F|) wherever |F| ≥ πwR*, less elsewhere
  EXPECT_NEAR(m.max_relative_force, eps / (1.0 + eps), 1e-12);
}

// JKR in Maugis' variables is the same curve at every R*: the interpolated table at the
// midpoint agrees with the table computed there, to the curves' sampling in δ.
TEST(ErrorEstimates, NodeCheckPassesForJkrAndMeasuresAKnownMisfit) {
  const PairTable p = jkr_with_midpoint(3.5, 6.5);
  const RadiusCurves &lo = p.radii[0], &mid = p.radii[1], &hi = p.radii[2];
  const double z0 = p.equilibrium_gap_nm;
  const NodeCheck ok = check_interval(p, lo, hi, mid, 0.01, 0.1 * z0);
  EXPECT_TRUE(ok.passed);
  EXPECT_EQ(ok.radius_low_nm, lo.radius_nm);
  EXPECT_EQ(ok.radius_high_nm, hi.radius_nm);
  EXPECT_EQ(ok.radius_mid_nm, mid.radius_nm);
  EXPECT_LT(ok.force_error, 1e-4) << "at delta = " << ok.force_error_approach_nm;
  EXPECT_LT(ok.jump_in_error_nm, 1e-6);
  EXPECT_LT(ok.pull_off_error_nm, 1e-6);

  // a direct run 3 % stiffer: the check sees 3 % (to the same sampling error) and fails
  const NodeCheck off = check_interval(p, lo, hi, scaled(mid, 1.03), 0.01, 0.1 * z0);
  EXPECT_FALSE(off.passed);
  EXPECT_NEAR(off.force_error, 0.03 / 1.03, 2e-4);  // |F − 1.03F| / |1.03F| where |F| ≥ πwR*
  // a pull-off 0.02 nm away (more than 0.1 z0 = 0.0165 nm): fails on the jump point alone
  RadiusCurves moved = mid;
  moved.pull_off.approach_nm -= 0.02;
  const NodeCheck jump = check_interval(p, lo, hi, moved, 0.01, 0.1 * z0);
  EXPECT_FALSE(jump.passed);
  EXPECT_NEAR(jump.pull_off_error_nm, 0.02, 1e-6);
}

TEST(ErrorEstimates, RoundTripAndValidation) {
  ContactTable t = table_with_estimates(60);
  const PairTable& p = t.pairs[0];
  const std::string path = (std::filesystem::temp_directory_path() / ("madem_err_" + std::to_string(::getpid()) + ".h5")).string();
  write_table(t, path);
  const ContactTable r = read_table(path);
  std::filesystem::remove(path);
  EXPECT_EQ(r.format_version_minor, 1);
  const PairTable& q = r.pair(p.name);
  EXPECT_EQ(q.mesh_error_method, p.mesh_error_method);
  for (std::size_t i = 0; i < p.radii.size(); ++i) {
    const MeshError &a = p.radii[i].mesh_error, &b = q.radii[i].mesh_error;
    EXPECT_TRUE(b.present);
    EXPECT_EQ(a.loading_force_nN, b.loading_force_nN);
    EXPECT_EQ(a.retraction_force_nN, b.retraction_force_nN);
    EXPECT_EQ(a.max_relative_force, b.max_relative_force);
    EXPECT_EQ(a.pull_off_force_nN, b.pull_off_force_nN);
  }
  ASSERT_EQ(q.node_checks.size(), p.node_checks.size());
  for (std::size_t i = 0; i < p.node_checks.size(); ++i) {
    EXPECT_EQ(q.node_checks[i].force_error, p.node_checks[i].force_error);
    EXPECT_EQ(q.node_checks[i].force_error_approach_nm, 1.5);
    EXPECT_EQ(q.node_checks[i].passed, p.node_checks[i].passed);
  }
  EXPECT_EQ(q.node_jump_tolerance_nm, 0.0165);
  // the other pair has neither: still a valid table, nothing invented on reading
  EXPECT_FALSE(r.pairs[1].radii[0].mesh_error.present);
  EXPECT_TRUE(r.pairs[1].node_checks.empty());

  // what a run reports for a range: the radii bracketing it, the intervals overlapping it
  const StatedUncertainty u = stated_uncertainty(q, q.radii[0].radius_nm, 0.5 * (q.radii[0].radius_nm + q.radii[1].radius_nm));
  EXPECT_TRUE(u.has_mesh_error && u.has_node_check);
  EXPECT_EQ(u.intervals, 1u);
  EXPECT_EQ(u.intervals_failed, 0u);
  EXPECT_EQ(u.interpolation_force, 0.002);
  const StatedUncertainty all = stated_uncertainty(q, q.radii.front().radius_nm, q.radii.back().radius_nm);
  EXPECT_EQ(all.intervals, 2u);
  EXPECT_EQ(all.intervals_failed, 1u);
  EXPECT_EQ(all.interpolation_force, 0.02);

  // inconsistent records are refused with the pair and what is wrong
  auto refused = [&](ContactTable bad, const char* what) {
    try {
      validate(bad, "bad.h5");
    } catch (const TableError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
      return;
    }
    ADD_FAILURE() << "accepted: " << what;
  };
  ContactTable bad = t;
  bad.pairs[0].node_checks[1].passed = true;
  refused(bad, "verdict 'passed' disagrees");
  bad = t;
  bad.pairs[0].radii[1].mesh_error = MeshError{};
  refused(bad, "some radii but not all");
  bad = t;
  bad.pairs[0].node_checks.pop_back();
  refused(bad, "one record per radius interval");
  bad = t;
  bad.pairs[0].radii[0].mesh_error.loading_force_nN.pop_back();
  refused(bad, "one value per sample");
}

// A damaged 1.1 file: a missing node-check column and a per-radius column of the wrong length are
// named with the file and the dataset; a radius without its per-sample errors is refused.
TEST(ErrorEstimates, DamagedEstimatesAreNamed) {
  const ContactTable t = table_with_estimates(40);
  const std::string dir = (std::filesystem::temp_directory_path() / ("madem_errd_" + std::to_string(::getpid()))).string();
  std::filesystem::create_directories(dir);
  auto damaged = [&](const char* name, const char* link) {
    const std::string path = dir + "/" + name;
    write_table(t, path);
    hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    EXPECT_GE(H5Ldelete(f, link, H5P_DEFAULT), 0);
    H5Fclose(f);
    try {
      read_table(path);
    } catch (const TableError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  std::string e = damaged("no_column.h5", "/pairs/particle-particle/node_check/pull_off_error");
  EXPECT_NE(e.find("no_column.h5: /pairs/particle-particle/node_check/pull_off_error: missing dataset"), std::string::npos) << e;
  e = damaged("no_samples.h5", "/pairs/particle-particle/radius_001/retraction/force_error");
  EXPECT_NE(e.find("one value per sample"), std::string::npos) << e;
  e = damaged("no_method.h5", "/pairs/particle-particle/mesh_error_pull_off_force");
  EXPECT_NE(e.find("mesh_error_pull_off_force: missing dataset"), std::string::npos) << e;
  std::filesystem::remove_all(dir);
}
