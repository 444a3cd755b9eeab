#include "madem/contact_theory/maugis_dugdale.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "madem/numerics/root_finding.hpp"

namespace madem::contact_theory {
namespace {
using units::pi;

// Left side of (i) minus 1; strictly increasing in m ≥ 1 (d/dm > 0 term by term).
double equation_i(double m, double a, double lambda) {
  const double mu = std::sqrt(std::max(m * m - 1.0, 0.0));
  const double at = std::atan(mu);
  return 0.5 * lambda * a * a * (mu + (m * m - 2.0) * at) +
         4.0 / 3.0 * lambda * lambda * a * (mu * at - m + 1.0) - 1.0;
}

double solve_m(double a, double lambda) {
  double hi = 2.0;
  while (equation_i(hi, a, lambda) < 0.0) hi *= 2.0;
  return numerics::find_root([&](double m) { return equation_i(m, a, lambda); }, 1.0, hi);
}

// Golden-section minimisation of a unimodal f on [lo, hi].
template <class F>
double golden_minimum(F&& f, double lo, double hi) {
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  double f1 = f(x1), f2 = f(x2);
  for (int it = 0; it < 200 && (hi - lo) > 1e-14 * (std::fabs(lo) + std::fabs(hi)); ++it) {
    if (f1 < f2) { hi = x2; x2 = x1; f2 = f1; x1 = hi - g * (hi - lo); f1 = f(x1); }
    else { lo = x1; x1 = x2; f1 = f2; x2 = lo + g * (hi - lo); f2 = f(x2); }
  }
  return 0.5 * (lo + hi);
}
}  // namespace

MaugisDugdale::MaugisDugdale(const AdhesivePair& pair, double maugis_lambda)
    : pair_(pair), lambda_(maugis_lambda) {
  if (!(pair.radius_nm > 0.0 && pair.effective_modulus_GPa > 0.0 && pair.work_of_adhesion > 0.0))
    throw std::invalid_argument("Maugis-Dugdale: need R* > 0, E* > 0, w > 0");
  if (!(maugis_lambda > 0.0)) throw std::invalid_argument("Maugis-Dugdale: need lambda > 0");
  a_scale_ = maugis_radius_scale_nm(pair);
  p_scale_ = maugis_force_scale_nN(pair);
  d_scale_ = maugis_length_scale_nm(pair);
}

MaugisDugdale MaugisDugdale::from_dugdale_stress(const AdhesivePair& pair, double sigma0) {
  return MaugisDugdale(pair, maugis_parameter(pair, sigma0));
}

double MaugisDugdale::dugdale_stress_GPa() const {
  const double K = maugis_K(pair_);
  return 0.5 * lambda_ * std::cbrt(pi * pair_.work_of_adhesion * K * K / pair_.radius_nm);
}
double MaugisDugdale::dugdale_range_nm() const { return pair_.work_of_adhesion / dugdale_stress_GPa(); }

MaugisDugdale::NormalisedState MaugisDugdale::contact_normalised(double a) const {
  const double m = solve_m(a, lambda_);
  const double mu = std::sqrt(std::max(m * m - 1.0, 0.0));
  const double at = std::atan(mu);
  NormalisedState s{};
  s.a = a;
  s.c = m * a;
  s.force = a * a * a - lambda_ * a * a * (mu + m * m * at);
  s.approach = a * a - 4.0 / 3.0 * a * lambda_ * mu;
  return s;
}

double MaugisDugdale::junction_zone_radius_normalised() const {
  // c̄²/2 + (4λ/3)(1 − 2/π) c̄ − 2/(πλ) = 0, positive root
  const double b = 4.0 * lambda_ / 3.0 * (1.0 - 2.0 / pi);
  const double c0 = -2.0 / (pi * lambda_);
  return -b + std::sqrt(b * b - 2.0 * c0);
}

MaugisDugdale::NormalisedState MaugisDugdale::noncontact_normalised(double c) const {
  NormalisedState s{};
  s.a = 0.0;
  s.c = c;
  s.force = -0.5 * pi * lambda_ * c * c;
  s.approach = 0.5 * c * c - 8.0 * lambda_ / (3.0 * pi) * c - 2.0 / (pi * lambda_);
  return s;
}

MaugisDugdale::State MaugisDugdale::to_physical(const NormalisedState& s) const {
  return State{s.a * a_scale_, s.c * a_scale_, s.force * p_scale_, s.approach * d_scale_};
}
MaugisDugdale::State MaugisDugdale::contact_state(double a_nm) const {
  return to_physical(contact_normalised(a_nm / a_scale_));
}
MaugisDugdale::State MaugisDugdale::noncontact_state(double c_nm) const {
  return to_physical(noncontact_normalised(c_nm / a_scale_));
}

double MaugisDugdale::pull_off_force_load_control_nN() const {
  // P̄(Ā) has a single minimum on the contact regime; bracket it on a log grid, then refine.
  auto f = [&](double a) { return contact_normalised(a).force; };
  double best_a = 1e-6, best = f(best_a);
  double a_prev = best_a, a_next = best_a;
  for (double a = 1e-6; a < 50.0; a *= 1.05) {
    const double v = f(a);
    if (v < best) { best = v; best_a = a; }
  }
  a_prev = best_a / 1.05;
  a_next = best_a * 1.05;
  const double a_min = golden_minimum(f, a_prev, a_next);
  const double p_contact = std::min(f(a_min), best);
  const double p_junction = noncontact_normalised(junction_zone_radius_normalised()).force;
  return std::min(p_contact, p_junction) * p_scale_;
}

MaugisDugdale::State MaugisDugdale::pull_off_displacement_control() const {
  // Walk back from large Ā while Δ̄ decreases; the first minimum of Δ̄ is the jump-out point.
  auto d = [&](double a) { return contact_normalised(a).approach; };
  double a = 50.0, prev = d(a);
  while (a > 1e-6) {
    const double a_next = a / 1.02;
    const double v = d(a_next);
    if (v > prev) {
      const double a_min = golden_minimum(d, a_next, a * 1.02);
      return contact_state(a_min * a_scale_);
    }
    prev = v;
    a = a_next;
  }
  // Monotone down to Ā → 0: the contact regime ends at the junction a = 0 with the largest
  // tensile force of the retraction; beyond it the Dugdale zone shrinks and the force decays
  // continuously (Bradley-like) in the non-contact regime.
  return noncontact_state(junction_zone_radius_normalised() * a_scale_);
}

double MaugisDugdale::zero_load_contact_radius_nm() const {
  auto f = [&](double a) { return contact_normalised(a).force; };
  double hi = 1.0;
  while (f(hi) < 0.0) hi *= 2.0;
  // the stable root is the largest one: search from the load-controlled minimum upward
  double lo = hi / 2.0;
  while (lo > 1e-6 && f(lo) > 0.0) lo /= 2.0;
  return numerics::find_root(f, lo, hi) * a_scale_;
}

std::vector<MaugisDugdale::State> MaugisDugdale::equilibrium_path(double max_contact_radius_nm,
                                                                  int n_noncontact,
                                                                  int n_contact) const {
  if (n_noncontact < 2 || n_contact < 2) throw std::invalid_argument("equilibrium_path: too few points");
  std::vector<State> path;
  path.reserve(static_cast<std::size_t>(n_noncontact + n_contact));
  const double cj = junction_zone_radius_normalised();
  for (int k = 0; k < n_noncontact; ++k)
    path.push_back(to_physical(noncontact_normalised(cj * k / (n_noncontact - 1.0))));
  // Contact regime: Ā = Ā_max·t², dense near Ā → 0 where m and δ vary fastest.
  const double a_max = max_contact_radius_nm / a_scale_;
  for (int k = 1; k <= n_contact; ++k) {
    const double t = static_cast<double>(k) / n_contact;
    path.push_back(to_physical(contact_normalised(a_max * t * t)));
  }
  return path;
}

}  // namespace madem::contact_theory
