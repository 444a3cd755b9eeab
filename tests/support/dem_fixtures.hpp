#pragma once
// Contact models and packings for DEM tests.
#include <memory>
#include <random>

#include "madem/contact_theory/elastic_pair.hpp"
#include "madem/dem/contact/contact_model.hpp"
#include "madem/dem/engine.hpp"
#include "madem/table/interpolator.hpp"
#include "support/table_fixtures.hpp"

namespace madem::test {

inline const contact_theory::ElasticMaterial silica_material{"silica", 72.0, 0.17};
inline constexpr double silica_density = 2200.0 * 1e-9;  // fg/nm³

inline std::shared_ptr<const table::TableInterpolator> silica_interpolator(table::AnalyticLaw law) {
  static std::map<int, std::shared_ptr<const table::TableInterpolator>> cache;
  auto& ip = cache[static_cast<int>(law)];
  if (!ip) ip = std::make_shared<const table::TableInterpolator>(silica_table(law), "test-table");
  return ip;
}

/// Silica–silica model: `normal` is a registry name; friction as given.
inline dem::ContactModelSpec silica_spec(const std::string& normal, double mu_s = 0.3, double mu_r = 0.0) {
  dem::ContactModelSpec s;
  s.normal.name = normal;
  s.normal.effective_modulus_GPa = contact_theory::effective_modulus_GPa(silica_material, silica_material);
  s.normal.work_of_adhesion = 7 * 0.10962;
  if (normal == "tabulated") {
    s.normal.table = silica_interpolator(table::AnalyticLaw::jkr);
    s.normal.table_pair = "particle-particle";
  }
  s.friction.sliding_friction = mu_s;
  s.friction.rolling_friction = mu_r;
  s.friction.shear_modulus_GPa = contact_theory::effective_shear_modulus_GPa(silica_material, silica_material);
  s.friction.rolling_stiffness_nN_per_nm = 20.0;
  if (mu_r == 0.0) s.rolling = "none";
  return s;
}

/// A vector of three draws of `u`, made in a stated order (z, y, x) on every compiler: as a
/// constructor's arguments their order is the compiler's (g++ right to left, clang left to right).
template <class Distribution, class Generator>
dem::Vec3 random_vec3(Distribution& u, Generator& rng) {
  const double z = u(rng), y = u(rng), x = u(rng);
  return dem::Vec3(x, y, z);
}

/// Random non-overlapping polydisperse spheres (diameter 20 ± 4.8 nm) in a periodic box.
inline dem::Particles random_packing(std::size_t n, double lx, double ly, double lz, unsigned seed,
                                     double min_gap_nm = 0.5) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(0, lx), uy(0, ly), uz(0, lz), ur(7.6, 12.4);
  dem::Particles p;
  dem::Box box{lx, ly};
  std::size_t attempts = 0;
  while (p.size() < n && attempts++ < 200000) {
    const double z = uz(rng), y = uy(rng), x_ = ux(rng);  // (in this order on every compiler, as random_vec3)
    const dem::Vec3 x(x_, y, 12.5 + z);
    const double r = ur(rng);
    bool ok = true;
    for (std::size_t k = 0; k < p.size() && ok; ++k)
      ok = box.separation(x, p.position_nm[k]).norm() > r + p.radius_nm[k] + min_gap_nm;
    if (ok) p.add(static_cast<dem::ParticleId>(p.size() + 1), x, r, silica_density);
  }
  return p;
}

}  // namespace madem::test
