#include "madem/contact_theory/lj_elastic_sphere.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace madem::contact_theory {
namespace {

// 16-point Gauss–Legendre on [0, 1]
struct Gauss16 {
  std::array<double, 16> x, w;
  Gauss16() {
    const int n = 16;
    for (int i = 0; i < n; ++i) {  // Newton on P_n from the Chebyshev guess
      double t = std::cos(units::pi * (i + 0.75) / (n + 0.5)), dp = 0.0;
      for (int it = 0; it < 100; ++it) {
        double p0 = 1.0, p1 = t;
        for (int k = 2; k <= n; ++k) {
          const double p2 = ((2.0 * k - 1.0) * t * p1 - (k - 1.0) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        dp = n * (t * p1 - p0) / (t * t - 1.0);
        const double dt = p1 / dp;
        t -= dt;
        if (std::abs(dt) < 1e-15) break;
      }
      x[i] = 0.5 * (1.0 - t);
      w[i] = 1.0 / ((1.0 - t * t) * dp * dp);  // = ½ · 2/((1−t²)P′²)
    }
  }
};

// Dense LU with partial pivoting, in place; solves A x = b.
bool lu_solve(std::vector<double>& A, std::vector<double>& b, int n) {
  for (int k = 0; k < n; ++k) {
    int piv = k;
    for (int i = k + 1; i < n; ++i)
      if (std::abs(A[i * n + k]) > std::abs(A[piv * n + k])) piv = i;
    if (A[piv * n + k] == 0.0) return false;
    if (piv != k) {
      for (int j = 0; j < n; ++j) std::swap(A[k * n + j], A[piv * n + j]);
      std::swap(b[k], b[piv]);
    }
    const double inv = 1.0 / A[k * n + k];
    for (int i = k + 1; i < n; ++i) {
      const double f = A[i * n + k] * inv;
      if (f == 0.0) continue;
      for (int j = k + 1; j < n; ++j) A[i * n + j] -= f * A[k * n + j];
      b[i] -= f * b[k];
    }
  }
  for (int i = n - 1; i >= 0; --i) {
    double s = b[i];
    for (int j = i + 1; j < n; ++j) s -= A[i * n + j] * b[j];
    b[i] = s / A[i * n + i];
  }
  return true;
}

}  // namespace

LJElasticSphere::LJElasticSphere(const AdhesivePair& pair, double z0, double r_max, int n)
    : pair_(pair), z0_(z0) {
  if (n < 8 || !(r_max > 0.0) || !(z0 > 0.0)) throw std::invalid_argument("LJElasticSphere: bad discretisation");
  r_.resize(n);
  for (int i = 0; i < n; ++i) r_[i] = r_max * i / (n - 1);
  G_.assign(static_cast<std::size_t>(n) * n, 0.0);
  static const Gauss16 g;
  const double c = 4.0 / (units::pi * pair.effective_modulus_GPa);
  auto kernel = [&](double r, double s) {  // s/(r+s) K(k), k = 2√(rs)/(r+s)
    const double k = 2.0 * std::sqrt(r * s) / (r + s);
    return s / (r + s) * std::comp_ellint_1(std::min(k, 1.0 - 1e-16));
  };
  for (int i = 0; i < n; ++i) {
    const double ri = r_[i];
    for (int e = 0; e + 1 < n; ++e) {  // segment [s_a, s_b], hats of nodes e and e+1
      const double sa = r_[e], sb = r_[e + 1], L = sb - sa;
      double ga = 0.0, gb = 0.0;
      for (int q = 0; q < 16; ++q) {
        double s, wq;
        if (i == e) {  // singular at s = sa: s = sa + L u²
          s = sa + L * g.x[q] * g.x[q];
          wq = g.w[q] * 2.0 * L * g.x[q];
        } else if (i == e + 1) {  // singular at s = sb
          s = sb - L * g.x[q] * g.x[q];
          wq = g.w[q] * 2.0 * L * g.x[q];
        } else {
          s = sa + L * g.x[q];
          wq = g.w[q] * L;
        }
        const double kv = kernel(ri, s) * wq, t = (s - sa) / L;
        ga += (1.0 - t) * kv;
        gb += t * kv;
      }
      G_[static_cast<std::size_t>(i) * n + e] += c * ga;
      G_[static_cast<std::size_t>(i) * n + e + 1] += c * gb;
    }
  }
}

double LJElasticSphere::traction(double h) const {
  const double s3 = std::pow(z0_ / h, 3);
  return 8.0 * pair_.work_of_adhesion / (3.0 * z0_) * (s3 * s3 * s3 - s3);
}
double LJElasticSphere::traction_derivative(double h) const {
  const double s = z0_ / h, s3 = s * s * s;
  return 8.0 * pair_.work_of_adhesion / (3.0 * z0_ * z0_) * (-9.0 * s3 * s3 * s3 * s + 3.0 * s3 * s);
}

std::vector<double> LJElasticSphere::displacement(const std::vector<double>& p) const {
  const std::size_t n = r_.size();
  std::vector<double> u(n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) u[i] += G_[i * n + j] * p[j];
  return u;
}

// Newton on x = (D, h_1 … h_{n−1}) with h_0 = central gap:
//   e_i = h_i − D − r_i²/2R − Σ_j G_ij p(h_j) = 0.
bool LJElasticSphere::solve(double h0, std::vector<double>& h, double& D) const {
  const int n = static_cast<int>(r_.size());
  h[0] = h0;
  std::vector<double> A(static_cast<std::size_t>(n) * n), b(n), p(n), dp(n);
  for (int it = 0; it < 60; ++it) {
    for (int j = 0; j < n; ++j) {
      if (!(h[j] > 0.0)) return false;
      p[j] = traction(h[j]);
      dp[j] = traction_derivative(h[j]);
    }
    double norm = 0.0;
    for (int i = 0; i < n; ++i) {
      double up = 0.0;
      for (int j = 0; j < n; ++j) up += G_[static_cast<std::size_t>(i) * n + j] * p[j];
      b[i] = -(h[i] - D - r_[i] * r_[i] / (2.0 * pair_.radius_nm) - up);
      norm = std::max(norm, std::abs(b[i]));
      A[static_cast<std::size_t>(i) * n + 0] = -1.0;  // ∂e_i/∂D
      for (int j = 1; j < n; ++j)
        A[static_cast<std::size_t>(i) * n + j] = (i == j ? 1.0 : 0.0) - G_[static_cast<std::size_t>(i) * n + j] * dp[j];
    }
    if (norm < 1e-12 * z0_) return true;
    if (!lu_solve(A, b, n)) return false;
    double alpha = 1.0;  // keep every gap positive
    for (int j = 1; j < n; ++j)
      if (h[j] + alpha * b[j] < 0.2 * h[j]) alpha = std::min(alpha, 0.8 * h[j] / std::abs(b[j]));
    D += alpha * b[0];
    for (int j = 1; j < n; ++j) h[j] += alpha * b[j];
  }
  return false;
}

LJElasticSphere::State LJElasticSphere::state_of(const std::vector<double>& h, double D) const {
  const std::size_t n = r_.size();
  double F = 0.0;
  for (std::size_t e = 0; e + 1 < n; ++e) {  // ∫ p s ds exactly for linear p
    const double a = r_[e], b = r_[e + 1], pa = traction(h[e]), pb = traction(h[e + 1]), L = b - a;
    F += L * (pa * (2.0 * a + b) + pb * (a + 2.0 * b)) / 6.0;
  }
  F *= 2.0 * units::pi;
  // attractive tail beyond r_max with h ≈ h(r_max) + (r² − r_max²)/2R: −8πwRz0²/(3 h_m²)
  F -= 8.0 * units::pi * pair_.work_of_adhesion * pair_.radius_nm * z0_ * z0_ / (3.0 * h[n - 1] * h[n - 1]);
  double a = 0.0;
  if (h[0] <= z0_)
    for (std::size_t i = 1; i < n; ++i)
      if (h[i] > z0_) {
        a = r_[i - 1] + (z0_ - h[i - 1]) / (h[i] - h[i - 1]) * (r_[i] - r_[i - 1]);
        break;
      }
  return {z0_ - D, F, h[0], a};
}

std::vector<LJElasticSphere::State> LJElasticSphere::equilibrium_path(double start_gap, double max_force,
                                                                      double min_gap, double resolution) const {
  const std::size_t n = r_.size();
  std::vector<double> h(n), h_try;
  for (std::size_t i = 0; i < n; ++i) h[i] = start_gap + r_[i] * r_[i] / (2.0 * pair_.radius_nm);
  double D = start_gap;
  if (!solve(start_gap, h, D)) throw std::runtime_error("LJElasticSphere: no equilibrium at the start gap");
  std::vector<State> path{state_of(h, D)};
  const double f_scale = units::pi * pair_.work_of_adhesion * pair_.radius_nm;
  const double d_scale = maugis_length_scale_nm(pair_);
  double step = 0.01 * z0_, h0 = start_gap;
  while (path.back().force_nN < max_force && h0 > min_gap) {
    h_try = h;
    double D_try = D;
    const double h0_try = std::max(min_gap, h0 - step);
    if (!solve(h0_try, h_try, D_try)) {
      step *= 0.5;
      if (step < 1e-9 * z0_) throw std::runtime_error("LJElasticSphere: path following failed");
      continue;
    }
    const State s = state_of(h_try, D_try);
    // step length in the table sampler's metric (asinh δ/δ_s, asinh F/F_s)
    const double change = std::hypot(std::asinh(s.approach_nm / d_scale) - std::asinh(path.back().approach_nm / d_scale),
                                     std::asinh(s.force_nN / f_scale) - std::asinh(path.back().force_nN / f_scale)) /
                          resolution;
    if (change > 2.0) {
      step *= 0.5;
      continue;
    }
    h = h_try;
    D = D_try;
    h0 = h0_try;
    path.push_back(s);
    if (change < 0.5) step *= 1.5;
  }
  return path;
}

}  // namespace madem::contact_theory
