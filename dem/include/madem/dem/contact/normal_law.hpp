#pragma once
// Normal contact laws (one class each) and their registry. A law maps (R*, δ, bond state) to
// the elastic normal force and the quantities the friction models and the energy budget need.
// The bond state is the adhesive hysteresis: a law decides when a contact forms and breaks.
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "madem/contact_theory/jkr.hpp"
#include "madem/table/interpolator.hpp"

namespace madem::dem {

enum class BondEvent { none = 0, formed = 1, broken = -1 };

struct NormalResponse {
  double force_nN = 0.0;          // elastic normal force F_ne (> 0 repulsive)
  double pull_off_force_nN = 0.0; // F_po ≥ 0, for F_n0 = |F_ne + 2 F_po| (Thornton 1991; Marshall 2009 eq. 43)
  double contact_radius_nm = 0.0;
  double zero_load_contact_radius_nm = 0.0;  // a0 at F = 0 (adhesive rolling stiffness)
  double stiffness_nN_per_nm = 0.0;
  double stored_energy_aJ = 0.0;  // Π of the state (zero at infinite separation)
  double hysteresis_loss_aJ = 0.0;// energy dissipated by a jump this step
  bool in_contact = false;        // friction acts only in contact
  BondEvent event = BondEvent::none;
};

namespace kernels {
/// A law's hysteresis step: the new bonded flag, and whether the bond broke or formed. Plain values
/// (the normal lanes run these too).
struct BondStep {
  bool bonded, broken, formed;
};
/// The tabulated law's (tables/FORMAT.md): an unbonded pair bonds when δ ≥ δ_jump-in, a bonded
/// one breaks when δ < δ_pull-off.
inline BondStep table_bond_step(bool bonded, double approach_nm, double pull_off_nm, double jump_in_nm) {
  const bool broken = bonded & (approach_nm < pull_off_nm);  // (& |: no short-circuit branches in lanes)
  const bool formed = !bonded & (approach_nm >= jump_in_nm);
  const bool now = (bonded & !broken) | formed;
  return {now, broken, formed};
}
/// The JKR law's hysteresis (LAMMPS "jkr"): an unbonded pair bonds when δ > 0, a bonded one breaks
/// when δ ≤ −δ_po.
inline BondStep jkr_bond_step(bool bonded, double approach_nm, double pull_off_distance_nm) {
  const bool broken = bonded & (approach_nm <= -pull_off_distance_nm);
  const bool formed = !bonded & (approach_nm > 0.0);
  const bool now = (bonded & !broken) | formed;
  return {now, broken, formed};
}
}  // namespace kernels

/// What the tabulated law keeps per contact: its table context at R* (radius bracket, scales,
/// blended jump points, limits, losses) and the contact's lookup hint.
struct TabulatedCache {
  table::PairInterpolator::RadiusContext context{};
  table::LookupHint hint{};
};
/// What the JKR law keeps per contact: its curve constants and branch thresholds at R*.
struct JkrCache {
  contact_theory::jkr::Curve curve{};
  double pull_off_distance_nm = 0.0, pull_off_loss_aJ = 0.0, jump_in_loss_aJ = 0.0;
  double pull_off_force_nN = 0.0, zero_load_radius_nm = 0.0;
};

/// What a law keeps per contact besides its physics state (ContactHistory): what it derives
/// from R* alone (a pair's R* never changes) and lookup hints. The engine holds one per pair
/// and wall contact and passes it back every step; results never depend on it beyond R*.
/// One alternative per law that needs one (the others use R* only): a contact's memory is
/// that of the largest, not their sum.
struct LawCache {
  double radius_nm = 0.0;  // 0: not yet computed
  std::variant<std::monostate, TabulatedCache, JkrCache> law{};
};

class NormalLaw {
 public:
  virtual ~NormalLaw() = default;
  virtual LawCache cache(double radius_nm) const { return {radius_nm, {}}; }
  /// `bonded` is the contact's history flag, updated by the law; `k` = cache(R*) (its hints
  /// are updated).
  virtual NormalResponse evaluate(LawCache& k, double approach_nm, bool& bonded) const = 0;
  NormalResponse evaluate(double radius_nm, double approach_nm, bool& bonded) const {
    LawCache k = cache(radius_nm);
    return evaluate(k, approach_nm, bonded);
  }
  /// Largest separation (−δ) at which the law can still act at this R* (neighbour cutoff).
  virtual double interaction_range_nm(double radius_nm) const = 0;
  /// Largest separation (−δ) at which a contact of this R* can be in contact, bonded (≥ 0; 0 for
  /// laws in contact only at δ > 0). The neighbour list puts the pairs within it first.
  virtual double bond_range_nm(double /*radius_nm*/) const { return 0.0; }
  virtual const char* name() const = 0;
  /// True if F_n0 = |F_ne + 2F_po| (cohesive laws); false: F_n0 = |F_n|.
  virtual bool cohesive() const = 0;
  /// The table a tabulated law evaluates (the engine then runs it as lanes over per-pair
  /// columns, table_columns.hpp); null for the analytic laws.
  virtual const table::PairInterpolator* table() const { return nullptr; }
  /// Whether this is the adhesive JKR law, which the engine runs as lanes over per-pair columns
  /// (jkr_columns.hpp).
  virtual bool jkr_lanes() const { return false; }
};

/// What a law may need. Materials give E*; adhesive laws w; `table` the tabulated law.
struct NormalLawSpec {
  std::string name;                  // registry key
  double effective_modulus_GPa = 0;  // E*
  double work_of_adhesion = 0;       // w [J/m²]
  std::shared_ptr<const table::TableInterpolator> table;
  std::string table_pair;            // pair group in the table
};

/// Registry: name → factory. Adding a law = one class + one line in normal_law.cpp.
std::unique_ptr<NormalLaw> make_normal_law(const NormalLawSpec& spec);
std::vector<std::string> normal_law_names();
/// Compatibility of a law with adhesive rolling (Marshall): whether it reports, in contact, a
/// pull-off force and a zero-load contact radius (jkr, dmt with w > 0; a tabulated adhesive table
/// with contact radii). Hertz does not: with it k_R would silently be 0. Checked at config time.
bool provides_adhesive_contact(const NormalLawSpec& s);

}  // namespace madem::dem
