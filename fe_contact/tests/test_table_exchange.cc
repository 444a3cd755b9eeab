// HDF5 interoperability between the two sides: this binary links deal.II's MPI HDF5. It reads
// the shipped table written by the serial-HDF5 side and writes one that the top-level
// (serial) test io.reads_fe_written_table reads back.
#include <gtest/gtest.h>

#include "madem/table/analytic_table.hpp"
#include "madem/table/interpolator.hpp"
#include "madem/table/table_io.hpp"

using namespace madem::table;

TEST(TableExchange, ReadsTableWrittenWithSerialHDF5) {
  const std::string path = std::string(MADEM_SOURCE_DIR) + "/tables/silica_md_w7.h5";
  const ContactTable t = read_table(path);
  EXPECT_EQ(t.provenance.creator, "madem-table");
  const TableInterpolator ip(t, path);
  const auto r = ip.pair("particle-particle").evaluate(5.0, 0.0, Branch::retraction);
  EXPECT_LT(r.force_nN, 0.0);  // adhesive at zero approach
}

TEST(TableExchange, WritesTableForTheSerialSide) {
  AnalyticTableSpec s;
  s.law = AnalyticLaw::jkr;
  s.work_of_adhesion = 0.7673;
  s.equilibrium_gap_nm = 0.165;
  s.samples_per_branch = 80;
  s.path_points = 2000;
  AnalyticPairSpec p;
  p.name = "particle-particle";
  p.body1 = {"silica", 72.0, 0.17};
  p.body2 = {"silica", 72.0, 0.17};
  p.radii_nm = {3.0, 5.0, 8.0};
  p.max_force_nN = 500.0;
  p.max_approach_over_radius = 0.5;
  s.pairs.push_back(p);
  const ContactTable t = make_analytic_table(s, "version: 1\n# written by fe_contact's test_table_exchange\n");
  write_table(t, "fe_written_table.h5");
  const ContactTable back = read_table("fe_written_table.h5");
  EXPECT_EQ(back.pairs[0].radii[1].retraction.force_nN, t.pairs[0].radii[1].retraction.force_nN);
}
