// Serial-HDF5 side reads the table written by fe_contact's test (deal.II's MPI HDF5).
#include <gtest/gtest.h>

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
