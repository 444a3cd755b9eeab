#pragma once
// Per-particle affine strain relative to a reference configuration (Shimizu, Ogata & Li 2007,
// Mater. Trans. 48:2923; as OVITO's atomic-strain modifier): over the neighbours j within a
// cutoff in the reference configuration, d0 = x_j⁰ − x_i⁰ (minimum image), d = d0 + u_j − u_i,
//   F = (Σ d d0ᵀ)(Σ d0 d0ᵀ)⁻¹,  E = ½(FᵀF − I),
//   η_vM = √(E_xy² + E_xz² + E_yz² + [(E_xx−E_yy)² + (E_xx−E_zz)² + (E_yy−E_zz)²]/6).
// A particle with fewer than 3 neighbours, or a singular Σ d0 d0ᵀ, is flagged invalid (η = 0).
#include <vector>

#include "madem/dem/box.hpp"
#include "madem/dem/types.hpp"

namespace madem::dem {

struct AtomicStrain {
  double von_mises = 0.0;
  double volumetric = 0.0;  // tr(E)/3
  bool valid = false;
};

/// `displacement[k]` is the unwrapped displacement of particle k since the reference.
std::vector<AtomicStrain> atomic_strain(const std::vector<Vec3>& reference_positions,
                                        const std::vector<Vec3>& displacement, const Box& box, double cutoff_nm);

/// η_vM of a Green–Lagrange strain tensor.
double von_mises_strain(const Mat3& E);

}  // namespace madem::dem
