#pragma once
// Tangential sub-models: sliding, rolling, twisting (one class each) and their registries.
// Each is a spring–dashpot–slider acting on the history of one contact, with the Coulomb-type
// limit scaled by F_n0 (= |F_ne + 2F_po| for cohesive normal laws; Thornton 1991, Marshall 2009
// eq. 43). Each reports its stored elastic energy and the work it dissipated this step:
// dissipated = work put into the spring by the relative motion − change of stored energy,
// which is the slip work when the limit is reached (and zero while sticking at constant k).
#include <memory>
#include <string>
#include <vector>

#include "madem/dem/contact/contact_result.hpp"
#include "madem/dem/contact/geometry.hpp"

namespace madem::dem {

struct FrictionParams {
  double sliding_friction = 0.3;        // μs
  double rolling_friction = 0.0;        // μr (dimensionless, × R* → rolling moment arm)
  double twisting_friction = -1.0;      // μt; < 0: Marshall/LAMMPS (2/3) a μs
  double shear_modulus_GPa = 0.0;       // G* for Mindlin k_t = 8G*a
  double rolling_stiffness_nN_per_nm = 0.0;  // k_roll (SDS)
  double rolling_damping = 0.0;         // γ_roll [nN ns/nm]
  double critical_rolling_displacement_nm = 0.3;  // ξ_crit (Marshall/Dominik–Tielens rolling)
  double tangential_damping_ratio = 0.0;// η_t / η_n
};

struct TangentialInput {
  const ContactGeometry& geometry;
  double contact_radius_nm;
  double fn0_nN;         // scale of the friction limits
  double pull_off_force_nN;           // F_C of the normal law
  double zero_load_contact_radius_nm; // a0 of the normal law
  double normal_damping; // η_n (nN ns/nm) for the tangential dashpot η_t = ratio × η_n
  double dt_ns;
};

/// The one interface of the tangential laws (sliding, rolling, twisting): a law updates its
/// history and adds its force/torques, dissipation and damping to `r`. The mode tag keeps the
/// three kinds distinct types (a rolling law cannot be registered as a sliding one). A sliding
/// law also sets r.slipping (at the limit this step) and r.sliding_load_ratio (|elastic force| /
/// limit), from which the contact model records stick/slip with its hysteresis band.
template <class Mode>
class TangentialLaw {
 public:
  virtual ~TangentialLaw() = default;
  virtual void apply(const TangentialInput& in, const FrictionParams& p, ContactHistory& h, ContactResult& r) const = 0;
  virtual const char* name() const = 0;
};
using SlidingLaw = TangentialLaw<struct SlidingMode>;
using RollingLaw = TangentialLaw<struct RollingMode>;
using TwistingLaw = TangentialLaw<struct TwistingMode>;

std::unique_ptr<SlidingLaw> make_sliding_law(const std::string& name);    // "mindlin", "none"
std::unique_ptr<RollingLaw> make_rolling_law(const std::string& name);    // "sds", "marshall", "none"
std::unique_ptr<TwistingLaw> make_twisting_law(const std::string& name);  // "marshall", "none"
std::vector<std::string> sliding_law_names();
std::vector<std::string> rolling_law_names();
std::vector<std::string> twisting_law_names();

}  // namespace madem::dem
