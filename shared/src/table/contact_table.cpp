#include "madem/table/contact_table.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "madem/contact_theory/elastic_pair.hpp"
#include "madem/error.hpp"
#include "madem/table/scales.hpp"

namespace madem::table {

const PairTable& ContactTable::pair(const std::string& name) const {
  for (const auto& p : pairs)
    if (p.name == name) return p;
  std::string known;
  for (const auto& p : pairs) known += (known.empty() ? "" : ", ") + p.name;
  throw TableError("contact table has no pair '" + name + "' (it has: " + known + ")");
}

namespace {

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw TableError(where + ": " + what);
}

bool all_finite(const std::vector<double>& v) {
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

void validate_branch(const BranchCurve& b, const JumpPoint& jump, const std::string& where,
                     double force_scale) {
  const std::size_t n = b.size();
  if (n < 4) fail(where, "needs at least 4 samples, has " + std::to_string(n));
  if (b.force_nN.size() != n || b.energy_aJ.size() != n)
    fail(where, "approach, force and energy must have the same length");
  if (b.has_contact_radius() && b.contact_radius_nm.size() != n)
    fail(where, "contact_radius must have the same length as approach");
  if (!all_finite(b.approach_nm) || !all_finite(b.force_nN) || !all_finite(b.energy_aJ) ||
      !all_finite(b.contact_radius_nm))
    fail(where, "contains non-finite values");
  std::size_t n_duplicates = 0;
  for (std::size_t i = 1; i < n; ++i) {
    if (b.approach_nm[i] < b.approach_nm[i - 1])
      fail(where, "approach must be non-decreasing (sample " + std::to_string(i) + ")");
    if (b.approach_nm[i] == b.approach_nm[i - 1]) {
      ++n_duplicates;
      if (i < 2 || i + 1 >= n) fail(where, "a jump may not sit at either end of the branch");
      if (!jump.present || b.approach_nm[i] != jump.approach_nm)
        fail(where, "duplicated approach node at sample " + std::to_string(i) +
                        " does not match the recorded jump point");
    }
  }
  if (n_duplicates > 1) fail(where, "more than one jump on one branch");
  if (jump.present && n_duplicates == 0) fail(where, "jump recorded but no duplicated approach node");
  for (double a : b.contact_radius_nm)
    if (a < 0.0) fail(where, "contact_radius must be >= 0");
  // Π = ∫F dδ from the cutoff (FORMAT.md): each segment between jumps against the trapezoid of
  // the force, to 2e-3 of the branch's energy range (the shipped tables: <= 2e-4)
  double e_lo = b.energy_aJ.front(), e_hi = e_lo;
  for (double e : b.energy_aJ) e_lo = std::min(e_lo, e), e_hi = std::max(e_hi, e);
  const double e_tol = 2e-3 * std::max(e_hi - e_lo, 1e-12) + 1e-9;
  double drift = 0.0;
  for (std::size_t i = 1; i < n; ++i) {
    if (b.approach_nm[i] == b.approach_nm[i - 1]) {  // a jump: the energy may step; a new segment
      drift = 0.0;
      continue;
    }
    const double work = 0.5 * (b.force_nN[i] + b.force_nN[i - 1]) * (b.approach_nm[i] - b.approach_nm[i - 1]);
    drift += (b.energy_aJ[i] - b.energy_aJ[i - 1]) - work;
    if (std::fabs(drift) > e_tol)
      fail(where, "energy disagrees with the integral of the force (by " + std::to_string(drift) + " aJ at sample " +
                      std::to_string(i) + ")");
  }
  if (std::fabs(b.force_nN.front()) > cutoff_force_tolerance * force_scale)
    fail(where, "force at the separated end (the cutoff) is not ~0: |F| = " +
                    std::to_string(std::fabs(b.force_nN.front())) + " nN");
}

// A jump record against its branch (FORMAT.md, "Branches, jumps, cutoff"). With a jump its forces
// and energies are the two samples of the duplicated node (the lower-δ side first: loading
// before/after jump-in, retraction after/before pull-off). Without one it marks the contact
// onset: equal values before and after, a sample's values where it sits on one (the writers
// take it from the dense path, which the sampling may thin away), and the contact radius zero
// at every sample below it and positive above it. The DEM bonds and breaks pairs at these
// approaches and books the energy steps as hysteresis: a record that left its curve (a flipped
// bit, an edit) would change both with no other check failing. Tolerance 1e-9 of the scales.
void validate_jump_record(const BranchCurve& b, const JumpPoint& j, bool lower_side_is_before,
                          const std::string& where, const Scales& sc) {
  const double tol_f = 1e-9 * sc.force_nN, tol_e = 1e-9 * sc.energy_aJ();
  const std::string kind = lower_side_is_before ? "jump-in" : "pull-off";
  auto disagree = [&](const char* what, double recorded, double curve) {
    std::ostringstream m;
    m.precision(17);
    m << kind << " record's " << what << " " << recorded << " disagrees with the branch's sample " << curve
      << " at its approach " << j.approach_nm << " nm";
    fail(where, m.str());
  };
  const std::vector<double>& d = b.approach_nm;
  if (!(j.approach_nm >= d.front() && j.approach_nm <= d.back()))
    fail(where, kind + " approach " + std::to_string(j.approach_nm) + " nm outside the branch's approach range");
  const std::size_t k = static_cast<std::size_t>(std::lower_bound(d.begin(), d.end(), j.approach_nm) - d.begin());
  const bool at_node = d[k] == j.approach_nm;
  // (present: validate_branch found the duplicated node k, k + 1 at the recorded approach)
  const std::size_t before = j.present && !lower_side_is_before ? k + 1 : k;
  const std::size_t after = j.present && lower_side_is_before ? k + 1 : k;
  if (!j.present && (std::fabs(j.force_before_nN - j.force_after_nN) > tol_f ||
                     std::fabs(j.energy_before_aJ - j.energy_after_aJ) > tol_e))
    fail(where, kind + " record without a jump (the contact onset) has different values before and after");
  if (j.present || at_node) {
    if (std::fabs(j.force_before_nN - b.force_nN[before]) > tol_f) disagree("force before", j.force_before_nN, b.force_nN[before]);
    if (std::fabs(j.force_after_nN - b.force_nN[after]) > tol_f) disagree("force after", j.force_after_nN, b.force_nN[after]);
    if (std::fabs(j.energy_before_aJ - b.energy_aJ[before]) > tol_e)
      disagree("energy before", j.energy_before_aJ, b.energy_aJ[before]);
    if (std::fabs(j.energy_after_aJ - b.energy_aJ[after]) > tol_e)
      disagree("energy after", j.energy_after_aJ, b.energy_aJ[after]);
  }
  if (j.present || !b.has_contact_radius()) return;
  for (std::size_t i = 0; i < d.size(); ++i)
    if ((d[i] < j.approach_nm && b.contact_radius_nm[i] != 0.0) || (d[i] > j.approach_nm && !(b.contact_radius_nm[i] > 0.0))) {
      std::ostringstream m;
      m.precision(17);
      m << kind << " record without a jump marks the contact onset at " << j.approach_nm << " nm, but the contact radius is "
        << b.contact_radius_nm[i] << " nm at sample " << i << " (approach " << d[i] << " nm)";
      fail(where, m.str());
    }
}

}  // namespace

void validate(const ContactTable& table, const std::string& origin) {
  if (table.format_version_major != format_major)
    fail(origin, "unsupported format_version major " + std::to_string(table.format_version_major) +
                     " (this reader supports " + std::to_string(format_major) + ".x)");
  if (table.pairs.empty()) fail(origin, "no material pairs");
  for (const auto& p : table.pairs) {
    const std::string pw = origin + ": pair '" + p.name + "'";
    if (p.name.empty() || p.name.find('/') != std::string::npos) fail(pw, "invalid pair name");
    if (!(p.effective_modulus_GPa > 0.0) || !std::isfinite(p.effective_modulus_GPa)) fail(pw, "effective modulus must be finite and > 0");
    if (!(p.work_of_adhesion >= 0.0) || !std::isfinite(p.work_of_adhesion)) fail(pw, "work of adhesion must be finite and >= 0");
    if (!std::isfinite(p.equilibrium_gap_nm) || !std::isfinite(p.lj_r0_nm) || !std::isfinite(p.lj_energy_density))
      fail(pw, "LJ parameters must be finite");
    if (p.body1.youngs_modulus_GPa > 0.0 && p.body2.youngs_modulus_GPa > 0.0) {
      const double e_star = contact_theory::effective_modulus_GPa(p.body1, p.body2);
      if (!(std::fabs(e_star - p.effective_modulus_GPa) <= 1e-3 * e_star))
        fail(pw, "effective modulus " + std::to_string(p.effective_modulus_GPa) + " GPa disagrees with the bodies' moduli (" +
                     std::to_string(e_star) + " GPa)");
    }
    if (p.radii.size() < 2) fail(pw, "needs at least 2 radii");
    for (std::size_t i = 0; i < p.radii.size(); ++i) {
      const auto& r = p.radii[i];
      std::ostringstream w;
      w << pw << ", radius " << r.radius_nm << " nm";
      if (!(r.radius_nm > 0.0) || !std::isfinite(r.radius_nm)) fail(w.str(), "radius must be finite and > 0");
      if (!std::isfinite(r.tabor_parameter) || !std::isfinite(r.maugis_parameter))
        fail(w.str(), "Tabor and Maugis parameters must be finite");
      for (const JumpPoint* j : {&r.jump_in, &r.pull_off})
        if (!std::isfinite(j->approach_nm) || !std::isfinite(j->force_before_nN) || !std::isfinite(j->force_after_nN) ||
            !std::isfinite(j->energy_before_aJ) || !std::isfinite(j->energy_after_aJ))
          fail(w.str(), std::string(j == &r.jump_in ? "jump-in" : "pull-off") + " point has a non-finite value");
      if (i > 0 && !(r.radius_nm > p.radii[i - 1].radius_nm)) fail(w.str(), "radii must increase strictly");
      const Scales sc = scales_for(p, r.radius_nm);
      validate_branch(r.loading, r.jump_in, w.str() + ", loading", sc.force_nN);
      validate_branch(r.retraction, r.pull_off, w.str() + ", retraction", sc.force_nN);
      validate_jump_record(r.loading, r.jump_in, true, w.str() + ", loading", sc);
      validate_jump_record(r.retraction, r.pull_off, false, w.str() + ", retraction", sc);
      if (p.work_of_adhesion > 0.0) {  // (FORMAT.md: μ and λ from R*, w, E*, z0; informational, but printed and plotted)
        const contact_theory::AdhesivePair ap = p.adhesive_pair(r.radius_nm);
        const double mu = contact_theory::tabor_parameter(ap, p.equilibrium_gap_nm);
        const double lambda = contact_theory::maugis_parameter(
            ap, contact_theory::lj_peak_stress_GPa(p.work_of_adhesion, p.equilibrium_gap_nm));
        if (!(std::fabs(r.tabor_parameter - mu) <= 1e-9 * mu) || !(std::fabs(r.maugis_parameter - lambda) <= 1e-9 * lambda)) {
          std::ostringstream m;
          m.precision(17);
          m << "Tabor and Maugis parameters " << r.tabor_parameter << ", " << r.maugis_parameter
            << " disagree with their definitions from R*, w, E* and z0 (" << mu << ", " << lambda << ")";
          fail(w.str(), m.str());
        }
      }
      if (r.loading.approach_nm.front() != r.retraction.approach_nm.front() ||
          r.loading.approach_nm.back() != r.retraction.approach_nm.back())
        fail(w.str(), "loading and retraction must span the same approach range");
      if (r.pull_off.approach_nm > r.jump_in.approach_nm)
        fail(w.str(), "pull-off approach must not exceed the jump-in approach");
      if (const MeshError& m = r.mesh_error; m.present) {
        if (m.loading_force_nN.size() != r.loading.size() || m.retraction_force_nN.size() != r.retraction.size())
          fail(w.str(), "mesh error estimate must have one value per sample of each branch");
        for (const auto* v : {&m.loading_force_nN, &m.retraction_force_nN})
          for (double e : *v)
            if (!(e >= 0.0) || !std::isfinite(e)) fail(w.str(), "mesh error estimates must be finite and >= 0");
        for (double e : {m.jump_in_approach_nm, m.pull_off_approach_nm, m.pull_off_force_nN, m.max_relative_force})
          if (!(e >= 0.0) || !std::isfinite(e)) fail(w.str(), "mesh error estimates must be finite and >= 0");
      }
    }
    const auto with_mesh_error = std::count_if(p.radii.begin(), p.radii.end(), [](const RadiusCurves& r) { return r.mesh_error.present; });
    if (with_mesh_error != 0 && static_cast<std::size_t>(with_mesh_error) != p.radii.size())
      fail(pw, "a mesh error estimate for some radii but not all (" + std::to_string(with_mesh_error) + " of " +
                   std::to_string(p.radii.size()) + ")");
    if (with_mesh_error != 0 && p.mesh_error_method.empty()) fail(pw, "mesh error estimates without mesh_error_method");
    if (!p.node_checks.empty()) {
      if (p.node_checks.size() + 1 != p.radii.size())
        fail(pw, "node check needs one record per radius interval (" + std::to_string(p.radii.size() - 1) + "), has " +
                     std::to_string(p.node_checks.size()));
      if (!(p.node_force_tolerance > 0.0) || !(p.node_jump_tolerance_nm > 0.0) || !std::isfinite(p.node_force_tolerance) ||
          !std::isfinite(p.node_jump_tolerance_nm))
        fail(pw, "node check tolerances must be finite and > 0");
      for (std::size_t i = 0; i < p.node_checks.size(); ++i) {
        const NodeCheck& c = p.node_checks[i];
        const std::string w = pw + ", node check " + std::to_string(i);
        if (c.radius_low_nm != p.radii[i].radius_nm || c.radius_high_nm != p.radii[i + 1].radius_nm)
          fail(w, "interval does not match the radius axis");
        if (!(c.radius_mid_nm > c.radius_low_nm && c.radius_mid_nm < c.radius_high_nm)) fail(w, "midpoint outside its interval");
        for (double e : {c.force_error, c.jump_in_error_nm, c.pull_off_error_nm})
          if (!(e >= 0.0) || !std::isfinite(e)) fail(w, "errors must be finite and >= 0");
        if (!std::isfinite(c.force_error_approach_nm)) fail(w, "force_error_approach must be finite");
        const bool within = c.force_error <= p.node_force_tolerance && c.jump_in_error_nm <= p.node_jump_tolerance_nm &&
                            c.pull_off_error_nm <= p.node_jump_tolerance_nm;
        if (within != c.passed) fail(w, "verdict 'passed' disagrees with its errors and the tolerances");
      }
    }
  }
}

}  // namespace madem::table
