// Serial-HDF5 side reads the table written by fe_contact's test (deal.II's MPI HDF5).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "madem/table/interpolator.hpp"
#include "madem/table/table_io.hpp"

using namespace madem::table;

TEST(TableExchange, ReadsTableWrittenByFeSide) {
  const ContactTable t = read_table(MADEM_FE_TABLE);
  ASSERT_EQ(t.pairs.size(), 1u);
  EXPECT_EQ(t.pairs[0].radii.size(), 3u);
  EXPECT_NE(t.provenance.input_config.find("fe_contact"), std::string::npos);
  const TableInterpolator ip(t, MADEM_FE_TABLE);
  EXPECT_LT(ip.pair("particle-particle").evaluate(4.0, 0.0, Branch::retraction).force_nN, 0.0);
}

// A table made by the fe_contact program itself (test fe.cli.small_table): FE provenance,
// the Sauer–Li model, and adhesion at zero approach through the DEM's interpolator.
TEST(TableExchange, ReadsTableWrittenByFeContactProgram) {
  const ContactTable t = read_table(MADEM_FE_CLI_TABLE);
  EXPECT_EQ(t.provenance.creator, "fe_contact");
  EXPECT_EQ(t.provenance.source, "fe");
  ASSERT_EQ(t.pairs.size(), 1u);
  EXPECT_EQ(t.pairs[0].normal_model, "fe_sauer_li");
  EXPECT_NE(t.pairs[0].radii[0].convergence_info.find("path points"), std::string::npos);
  EXPECT_NE(t.pairs[0].mesh_info.find("(BLAS /"), std::string::npos) << t.pairs[0].mesh_info;  // the loaded library's path
  EXPECT_NE(t.pairs[0].mesh_info.find("large strain: the R*/E* mapping"), std::string::npos) << t.pairs[0].mesh_info;
  const TableInterpolator ip(t, MADEM_FE_CLI_TABLE);
  const double f = ip.pair("particle-substrate").evaluate(3.1, 0.0, Branch::retraction).force_nN;
  const double pi_w_R = 3.141592653589793 * 0.10962 * 3.1;
  EXPECT_LT(f, -0.5 * pi_w_R);  // adhesive at δ = 0 ...
  EXPECT_GT(f, -2.0 * pi_w_R);  // ... and bounded by the rigid (Derjaguin) limit 2πwR
}

namespace {
// Every curve of two tables made from one specification agrees to `tolerance` × the curve's
// largest value (0: bit for bit).
void expect_same_curves(const ContactTable& a, const ContactTable& b, const double tolerance) {
  auto same = [&](const std::vector<double>& x, const std::vector<double>& y, const char* what) {
    ASSERT_EQ(x.size(), y.size()) << what;
    double scale = 0.0;
    for (double v : x) scale = std::max(scale, std::abs(v));
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (tolerance == 0.0) EXPECT_EQ(x[i], y[i]) << what << " [" << i << "]";
      else EXPECT_NEAR(x[i], y[i], tolerance * scale) << what << " [" << i << "]";
    }
  };
  ASSERT_EQ(a.pairs.size(), b.pairs.size());
  for (std::size_t p = 0; p < a.pairs.size(); ++p) {
    ASSERT_EQ(a.pairs[p].radii.size(), b.pairs[p].radii.size());
    for (std::size_t r = 0; r < a.pairs[p].radii.size(); ++r) {
      const RadiusCurves &x = a.pairs[p].radii[r], &y = b.pairs[p].radii[r];
      EXPECT_EQ(x.radius_nm, y.radius_nm);
      same(x.loading.approach_nm, y.loading.approach_nm, "loading approach");
      same(x.loading.force_nN, y.loading.force_nN, "loading force");
      same(x.retraction.force_nN, y.retraction.force_nN, "retraction force");
      same(x.retraction.energy_aJ, y.retraction.energy_aJ, "retraction energy");
      same(x.retraction.contact_radius_nm, y.retraction.contact_radius_nm, "retraction contact radius");
      EXPECT_EQ(x.pull_off.present, y.pull_off.present);
      same({x.pull_off.force_before_nN}, {y.pull_off.force_before_nN}, "pull-off force");
    }
  }
}
}  // namespace

// The same run with every freed heap block overwritten (MALLOC_PERTURB_): the same bits, so no
// result depends on freed memory (path_following.cc once read a state after the vector holding
// it had moved: this comparison then differed by 14 % in a jump-in approach).
TEST(TableExchange, TableDoesNotDependOnFreedMemory) {
  expect_same_curves(read_table(MADEM_FE_CLI_TABLE), read_table(MADEM_FE_CLI_PERTURBED_TABLE), 0.0);
}

// The same specification on two MPI ranks (radii distributed) gives the same numbers.
TEST(TableExchange, TwoRankTableEqualsSerialTable) {
  expect_same_curves(read_table(MADEM_FE_CLI_TABLE), read_table(MADEM_FE_CLI_NP2_TABLE), 0.0);
}

// Each radius with its cells split over two ranks (fe.cli.two_ranks_per_radius): the sums run in
// another order, so the serial numbers to round-off — within 1e-9 of each curve's largest value.
TEST(TableExchange, RadiusSplitOverTwoRanksEqualsSerialTableToRoundOff) {
  const ContactTable split = read_table(MADEM_FE_CLI_SPLIT_TABLE);
  for (const auto& r : split.pairs[0].radii)
    EXPECT_NE(r.convergence_info.find("on 2 MPI processes"), std::string::npos) << r.convergence_info;
  expect_same_curves(read_table(MADEM_FE_CLI_TABLE), split, 1e-9);
}

// ... and the same command again gives the same bits (every process factorises the whole
// matrix with sequential MUMPS; distributed MUMPS differed from run to run by ~1e-12).
TEST(TableExchange, RadiusSplitOverTwoRanksRepeatsItsBits) {
  expect_same_curves(read_table(MADEM_FE_CLI_SPLIT_TABLE), read_table(MADEM_FE_CLI_SPLIT_AGAIN_TABLE), 0.0);
}
