#pragma once
// Small analytic tables for tests.
#include "madem/table/analytic_table.hpp"

namespace madem::test {

inline table::AnalyticTableSpec silica_spec(table::AnalyticLaw law, double w_scale = 7.0, std::size_t n_radii = 6,
                                            std::size_t samples = 400) {
  table::AnalyticTableSpec s;
  s.law = law;
  s.work_of_adhesion = w_scale * 0.10962;
  s.equilibrium_gap_nm = 0.165;
  s.samples_per_branch = samples;
  s.path_points = 6000;
  table::AnalyticPairSpec p;
  p.name = "particle-particle";
  p.body1 = {"silica", 72.0, 0.17};
  p.body2 = {"silica", 72.0, 0.17};
  for (std::size_t i = 0; i < n_radii; ++i)
    p.radii_nm.push_back(3.0 * std::pow(13.0 / 3.0, static_cast<double>(i) / static_cast<double>(n_radii - 1)));
  p.max_force_nN = 2000.0;
  p.max_approach_over_radius = 0.6;
  s.pairs.push_back(p);
  p.name = "particle-substrate";
  p.body2 = {"silicon", 130.0, 0.28};
  s.pairs.push_back(p);
  s.description = "test table";
  return s;
}

inline table::ContactTable silica_table(table::AnalyticLaw law, double w_scale = 7.0, std::size_t n_radii = 6,
                                        std::size_t samples = 400) {
  return table::make_analytic_table(silica_spec(law, w_scale, n_radii, samples), "version: 1\n# test\n");
}

}  // namespace madem::test
