// Normal laws and their registry.
#include "madem/dem/contact/normal_law.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include "madem/contact_theory/dmt.hpp"
#include "madem/contact_theory/hertz.hpp"
#include "madem/contact_theory/jkr.hpp"
#include "madem/error.hpp"
#include "madem/named_registry.hpp"

namespace madem::dem {
namespace ct = madem::contact_theory;
using units::pi;

namespace {

// ------------------------------------------------------------- tabulated (FE or analytic tables)
// Hysteresis from the table (tables/FORMAT.md): an unbonded pair follows the loading branch and
// bonds when δ ≥ δ_jump-in(R*); a bonded pair follows the retraction branch and breaks when
// δ < δ_pull-off(R*). Each jump dissipates the table's Π_before − Π_after. F_po is the most
// tensile retraction force (load-controlled pull-off) at R*.
class TabulatedNormal final : public NormalLaw {
 public:
  TabulatedNormal(std::shared_ptr<const table::TableInterpolator> t, const std::string& pair)
      : table_(std::move(t)), pair_(&table_->pair(pair)) {}
  LawCache cache(double R) const override { return {R, TabulatedCache{pair_->context(R), {}}}; }
  NormalResponse evaluate(LawCache& k, double delta, bool& bonded) const override {
    NormalResponse r;
    TabulatedCache& cache = std::get<TabulatedCache>(k.law);
    const auto& c = cache.context;
    const kernels::BondStep bond = kernels::table_bond_step(bonded, delta, c.pull_off_approach_nm, c.jump_in_approach_nm);
    bonded = bond.bonded;
    if (bond.broken) {
      r.event = BondEvent::broken;
      r.hysteresis_loss_aJ = c.pull_off_loss_aJ;
    } else if (bond.formed) {
      r.event = BondEvent::formed;
      r.hysteresis_loss_aJ = c.jump_in_loss_aJ;
    }
    if (delta < c.cutoff_approach_nm && !bonded) return r;  // beyond the interaction range
    const auto t = pair_->evaluate(c, delta, bonded ? table::Branch::retraction : table::Branch::loading, cache.hint);
    r.force_nN = t.force_nN;
    r.stiffness_nN_per_nm = t.stiffness_nN_per_nm;
    r.stored_energy_aJ = t.energy_aJ;
    r.in_contact = bonded;
    if (bonded) {  // friction inputs, needed only in contact
      r.contact_radius_nm = t.contact_radius_nm;
      r.pull_off_force_nN = c.pull_off_force_nN;
      r.zero_load_contact_radius_nm = c.zero_load_contact_radius_nm;
    }
    return r;
  }
  double interaction_range_nm(double R) const override { return -pair_->cutoff_approach_nm(R); }
  // bonded from the jump-in (loading) down to the pull-off (retraction)
  double bond_range_nm(double R) const override {
    return std::max({0.0, -pair_->jump_in_approach_nm(R), -pair_->pull_off_approach_nm(R)});
  }
  const char* name() const override { return "tabulated"; }
  bool cohesive() const override { return true; }
  const table::PairInterpolator* table() const override { return pair_; }

 private:
  std::shared_ptr<const table::TableInterpolator> table_;
  const table::PairInterpolator* pair_;
};

// ------------------------------------------------------------- Hertz (LAMMPS "hertz/material")
// F = (4/3) E* √R* δ^{3/2} for δ > 0 (Johnson eq. 4.23).
class HertzNormal final : public NormalLaw {
 public:
  explicit HertzNormal(double E) : E_(E) {}
  NormalResponse evaluate(LawCache& k, double delta, bool& bonded) const override {
    const double R = k.radius_nm;
    NormalResponse r;
    bonded = delta > 0.0;
    if (!bonded) return r;
    r.force_nN = ct::hertz::force_nN(R, E_, delta);
    r.stiffness_nN_per_nm = ct::hertz::stiffness_nN_per_nm(R, E_, delta);
    r.stored_energy_aJ = ct::hertz::energy_aJ(R, E_, delta);
    r.contact_radius_nm = ct::hertz::contact_radius_nm(R, delta);
    r.in_contact = true;
    return r;
  }
  double interaction_range_nm(double) const override { return 0.0; }
  const char* name() const override { return "hertz"; }
  bool cohesive() const override { return false; }

 private:
  double E_;
};

// ------------------------------------------------------------- DMT (LAMMPS "dmt")
// F = (4/3)E*√R* δ^{3/2} − 2πwR* for δ > 0, zero otherwise; F_po = 2πwR*.
class DMTNormal final : public NormalLaw {
 public:
  DMTNormal(double E, double w) : E_(E), w_(w) {}
  NormalResponse evaluate(LawCache& k, double delta, bool& bonded) const override {
    const double R = k.radius_nm;
    NormalResponse r;
    const bool touching = delta > 0.0;  // LAMMPS: r < Ri + Rj
    if (touching != bonded) r.event = touching ? BondEvent::formed : BondEvent::broken;
    bonded = touching;
    if (!touching) return r;
    const ct::AdhesivePair p{R, E_, w_};
    r.force_nN = ct::dmt::force_nN(p, delta);
    r.stiffness_nN_per_nm = ct::hertz::stiffness_nN_per_nm(R, E_, delta);
    r.stored_energy_aJ = ct::dmt::energy_aJ(p, delta);
    r.contact_radius_nm = ct::hertz::contact_radius_nm(R, delta);
    r.pull_off_force_nN = -ct::dmt::pull_off_force_nN(p);
    r.zero_load_contact_radius_nm = ct::dmt::contact_radius_from_force_nm(p, 0.0);
    r.in_contact = true;
    return r;
  }
  double interaction_range_nm(double) const override { return 0.0; }
  const char* name() const override { return "dmt"; }
  bool cohesive() const override { return true; }

 private:
  double E_, w_;
};

// ------------------------------------------------------------- JKR (LAMMPS "jkr")
// Contact forms at δ > 0 (jump-in onto the JKR curve, dissipating −Π(a_jump)); it persists
// while δ > −δ_po with LAMMPS's pull-off distance δ_po = (3π²/16)^{1/3}(R*γ²/E*²)^{1/3},
// γ = w/2, which is the load-controlled pull-off point (F = −1.5πwR*, a³ = 9πwR*²/8E*).
// F = 4E*a³/(3R*) − √(8πwE*a³) with a from δ = a²/R* − √(2πwa/E*) (Johnson eq. 5.3).
class JKRNormal final : public NormalLaw {
 public:
  JKRNormal(double E, double w) : E_(E), w_(w) {}
  double pull_off_distance(double R) const {
    const double gamma = 0.5 * w_;
    return std::cbrt(3.0 * pi * pi / 16.0) * std::cbrt(R * gamma * gamma / (E_ * E_));
  }
  // per-R* constants (JkrCache): the curve and what the branch tests and friction inputs need
  LawCache cache(double R) const override {
    const ct::AdhesivePair p{R, E_, w_};
    JkrCache j;
    j.curve = ct::jkr::Curve(p);
    j.pull_off_distance_nm = pull_off_distance(R);
    const double a_off = j.curve.contact_radius_from_approach_nm(-j.pull_off_distance_nm);
    j.pull_off_loss_aJ = j.curve.energy_from_contact_radius_aJ(a_off);  // Π_contact − Π_free(0)
    j.jump_in_loss_aJ = -j.curve.energy_from_contact_radius_aJ(ct::jkr::jump_in_contact_radius_nm(p));
    j.pull_off_force_nN = -ct::jkr::pull_off_force_load_control_nN(p);
    j.zero_load_radius_nm = ct::jkr::zero_load_contact_radius_nm(p);
    return {R, j};
  }
  NormalResponse evaluate(LawCache& k, double delta, bool& bonded) const override {
    NormalResponse r;
    const JkrCache& j = std::get<JkrCache>(k.law);
    const kernels::BondStep bond = kernels::jkr_bond_step(bonded, delta, j.pull_off_distance_nm);  // LAMMPS: r < Ri + Rj
    bonded = bond.bonded;
    if (bond.broken) {
      r.event = BondEvent::broken;
      r.hysteresis_loss_aJ = j.pull_off_loss_aJ;
    } else if (bond.formed) {
      r.event = BondEvent::formed;
      r.hysteresis_loss_aJ = j.jump_in_loss_aJ;
    }
    if (!bonded) return r;
    const ct::jkr::Curve& c = j.curve;
    const double a = c.contact_radius_from_approach_nm(delta);
    r.force_nN = c.force_from_contact_radius_nN(a);
    r.stiffness_nN_per_nm = c.dforce_dcontact_radius(a) / c.dapproach_dcontact_radius(a);
    r.stored_energy_aJ = c.energy_from_contact_radius_aJ(a);
    r.contact_radius_nm = a;
    r.pull_off_force_nN = j.pull_off_force_nN;
    r.zero_load_contact_radius_nm = j.zero_load_radius_nm;
    r.in_contact = true;
    return r;
  }
  double interaction_range_nm(double R) const override { return pull_off_distance(R); }
  double bond_range_nm(double R) const override { return pull_off_distance(R); }
  const char* name() const override { return "jkr"; }
  bool jkr_lanes() const override { return w_ > 0.0; }
  bool cohesive() const override { return true; }

 private:
  double E_, w_;
};

using Factory = std::function<std::unique_ptr<NormalLaw>(const NormalLawSpec&)>;
const NamedRegistry<Factory>& registry() {
  static const NamedRegistry<Factory> r{"normal law", {
      {"dmt", [](const NormalLawSpec& s) -> std::unique_ptr<NormalLaw> { return std::make_unique<DMTNormal>(s.effective_modulus_GPa, s.work_of_adhesion); }},
      {"hertz", [](const NormalLawSpec& s) -> std::unique_ptr<NormalLaw> { return std::make_unique<HertzNormal>(s.effective_modulus_GPa); }},
      {"jkr", [](const NormalLawSpec& s) -> std::unique_ptr<NormalLaw> { return std::make_unique<JKRNormal>(s.effective_modulus_GPa, s.work_of_adhesion); }},
      {"tabulated", [](const NormalLawSpec& s) -> std::unique_ptr<NormalLaw> {
         if (!s.table) throw Error("normal law 'tabulated' needs a contact table");
         return std::make_unique<TabulatedNormal>(s.table, s.table_pair);
       }}}};
  return r;
}

}  // namespace

std::unique_ptr<NormalLaw> make_normal_law(const NormalLawSpec& spec) { return registry().at(spec.name)(spec); }

bool provides_adhesive_contact(const NormalLawSpec& s) {
  if (s.name == "jkr" || s.name == "dmt") return s.work_of_adhesion > 0.0;
  if (s.name == "tabulated") {
    if (!s.table) return true;  // (a missing table or pair is reported on its own)
    const auto& pair = s.table->pair(s.table_pair);
    return pair.has_contact_radius() && pair.work_of_adhesion() > 0.0;
  }
  return false;
}

std::vector<std::string> normal_law_names() { return registry().names(); }

}  // namespace madem::dem
