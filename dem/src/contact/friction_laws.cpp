#include "madem/dem/contact/friction_laws.hpp"

#include <cmath>
#include <functional>

#include "madem/dem/contact/spring_kernels.hpp"
#include "madem/error.hpp"
#include "madem/named_registry.hpp"

namespace madem::dem {
namespace {

kernels::ContactLoad lane_load(const ContactResult& r) {
  return {to_lane(r.force_on_i_nN), to_lane(r.torque_on_i_aJ), to_lane(r.torque_on_j_aJ)};
}
void store_load(const kernels::ContactLoad& load, ContactResult& r) {
  r.force_on_i_nN = to_vec3(load.force_on_i);
  r.torque_on_i_aJ = to_vec3(load.torque_on_i);
  r.torque_on_j_aJ = to_vec3(load.torque_on_j);
}

// ------------------------------------------------------------- sliding: Mindlin, incremental force
// k_t = 8 G* a (Mindlin 1949; LAMMPS "mindlin/force"): the elastic force F is the history,
// rotated onto the current tangent plane, incremented by −k_t v_slip dt (so a change of a
// changes the stiffness, not the stored force), and capped at μs F_n0 (Coulomb; the spring
// is reset to the capped elastic force, Luding 2008 eqs. 20–21). Stored energy ½|F|²/k_t.
// Viscous dashpot −η_t v_slip acts in parallel, outside the slider.
class MindlinSliding final : public SlidingLaw {
 public:
  void apply(const TangentialInput& in, const FrictionParams& p, ContactHistory& h, ContactResult& r) const override {
    const ContactGeometry& g = in.geometry;
    const kernels::ContactLoad load = lane_load(r);
    const kernels::MindlinStep m = kernels::mindlin_step(
        to_lane(h.sliding_force), h.stored_sliding, to_lane(g.normal), to_lane(g.slip_velocity), in.dt_ns,
        g.lever_i_nm, g.lever_j_nm, p.shear_modulus_GPa, in.contact_radius_nm, p.sliding_friction, in.fn0_nN,
        p.tangential_damping_ratio * in.normal_damping, load);
    r.slipping = r.slipping || m.spring.slipping != 0.0;
    r.sliding_load_ratio = m.spring.load_ratio;
    r.dissipated_sliding = m.spring.dissipated;
    r.dissipated_damping += m.damping;
    r.sliding_force_nN = m.sliding_force;
    h.sliding_force = to_vec3(m.spring.force);
    h.stored_sliding = m.spring.stored;
    store_load(m.load, r);
  }
  const char* name() const override { return "mindlin"; }
};

// ------------------------------------------------------------- rolling: spring–dashpot–slider
// Rolling spring on the rolling displacement ξ_r (ξ_r += v_roll dt on the tangent plane,
// v_roll = R*(ωi − ωj) × n, Wang et al. 2015 eq. 31), force F_r = −k ξ_r capped at f_crit
// (ξ_r reset to the capped force), torque on i τ = R* n × F_r, on j −τ. Stored ½k|ξ_r|².
// The work over a step is the trapezoid of the forces the integrator applied, the previous one
// −k_prev ξ_old: a stiffness that follows the contact (Marshall) changes between steps, and the
// work with the new k for both ends would miss ½(k − k_prev) ξ_old·ds.
void rolling_spring(const TangentialInput& in, double k, double k_prev, double f_crit, double damping, ContactHistory& h,
                    ContactResult& r) {
  const ContactGeometry& g = in.geometry;
  const kernels::ContactLoad load = lane_load(r);
  const kernels::RollingLawStep s =
      kernels::rolling_law_step(to_lane(h.rolling_displacement), h.stored_rolling, to_lane(g.normal),
                                to_lane(g.rolling_velocity), in.dt_ns, g.radius_nm, k, k_prev, f_crit, damping, load);
  r.dissipated_rolling = s.dissipated;
  r.dissipated_damping += s.damping;
  h.rolling_displacement = to_vec3(s.displacement);
  h.stored_rolling = s.stored;
  store_load(s.load, r);
}

// LAMMPS "rolling sds" (Luding 2008): constant k_roll, limit μr F_n0 — critical rolling
// moment M_r = μr F_n0 R* (adhesion enters through F_n0 = |F_ne + 2F_po|).
class SDSRolling final : public RollingLaw {
 public:
  void apply(const TangentialInput& in, const FrictionParams& p, ContactHistory& h, ContactResult& r) const override {
    const double k = p.rolling_stiffness_nN_per_nm;
    rolling_spring(in, k, k, p.rolling_friction * in.fn0_nN, p.rolling_damping, h, r);
  }
  const char* name() const override { return "sds"; }
};

// Adhesive rolling resistance of Dominik & Tielens (1995, Phil. Mag. A 72:783) in the form
// used by Marshall 2009 (J. Comput. Phys. 228:1541) and Li, Marshall, Liu & Yao 2011 (Prog.
// Energy Combust. Sci. 37:633): rolling moment M = −k_R ξ_r with k_R = 4 F_C (a/a0)^{3/2}
// (F_C pull-off force, a0 zero-load contact radius of the normal law), limited at the
// critical rolling displacement ξ_crit: M_crit = k_R ξ_crit. Written as the rolling spring
// above with k = k_R/R* and f_crit = k_R ξ_crit/R*. (Expressions as recalled from those
// papers; the originals were not available to check — see ARCHITECTURE.md.)
class MarshallRolling final : public RollingLaw {
 public:
  void apply(const TangentialInput& in, const FrictionParams& p, ContactHistory& h, ContactResult& r) const override {
    const double a0 = in.zero_load_contact_radius_nm;
    const double k_R = kernels::marshall_rolling_stiffness(in.pull_off_force_nN, in.contact_radius_nm, a0);
    const kernels::RollingSpring s = kernels::marshall_rolling_spring(
        k_R, in.geometry.radius_nm, to_lane(h.rolling_displacement), h.stored_rolling,
        p.critical_rolling_displacement_nm);
    rolling_spring(in, s.k, s.k_prev, s.f_crit, p.rolling_damping, h, r);
  }
  const char* name() const override { return "marshall"; }
};

// ------------------------------------------------------------- twisting: Marshall 2009
// Marshall 2009 (J. Comput. Phys. 228:1541) eqs. 32–33 as in LAMMPS "twisting marshall":
// k_tw = ½ k_t a² with k_t = 8G*a (the Mindlin stiffness; LAMMPS uses the coefficient 8G*
// here, which is not dimensionally a stiffness), η_tw = ½ η_t a², limit M_crit = μt F_n0
// with μt = (2/3) a μs unless given. ξ_tw += Ω dt, M = −k_tw ξ_tw, torque on i M n.
class MarshallTwisting final : public TwistingLaw {
 public:
  void apply(const TangentialInput& in, const FrictionParams& p, ContactHistory& h, ContactResult& r) const override {
    const ContactGeometry& g = in.geometry;
    const kernels::ContactLoad load = lane_load(r);
    const kernels::TwistingLawStep s = kernels::twisting_law_step(
        h.twist_angle, h.stored_twisting, to_lane(g.normal), g.twist_rate, in.dt_ns, p.shear_modulus_GPa,
        in.contact_radius_nm, p.sliding_friction, p.twisting_friction, in.fn0_nN, p.tangential_damping_ratio,
        in.normal_damping, load);
    r.dissipated_twisting = s.dissipated;
    r.dissipated_damping += s.damping;
    h.twist_angle = s.angle;
    h.stored_twisting = s.stored;
    store_load(s.load, r);
  }
  const char* name() const override { return "marshall"; }
};

template <class Base>
class NoFriction final : public Base {
 public:
  void apply(const TangentialInput&, const FrictionParams&, ContactHistory&, ContactResult&) const override {}
  const char* name() const override { return "none"; }
};

template <class Base>
using Registry = NamedRegistry<std::unique_ptr<Base> (*)()>;
const Registry<SlidingLaw> sliding_registry{"sliding law", {{"mindlin", [] { return std::unique_ptr<SlidingLaw>(std::make_unique<MindlinSliding>()); }},
                                                            {"none", [] { return std::unique_ptr<SlidingLaw>(std::make_unique<NoFriction<SlidingLaw>>()); }}}};
const Registry<RollingLaw> rolling_registry{"rolling law", {{"marshall", [] { return std::unique_ptr<RollingLaw>(std::make_unique<MarshallRolling>()); }},
                                                            {"none", [] { return std::unique_ptr<RollingLaw>(std::make_unique<NoFriction<RollingLaw>>()); }},
                                                            {"sds", [] { return std::unique_ptr<RollingLaw>(std::make_unique<SDSRolling>()); }}}};
const Registry<TwistingLaw> twisting_registry{"twisting law", {{"marshall", [] { return std::unique_ptr<TwistingLaw>(std::make_unique<MarshallTwisting>()); }},
                                                               {"none", [] { return std::unique_ptr<TwistingLaw>(std::make_unique<NoFriction<TwistingLaw>>()); }}}};

}  // namespace

std::unique_ptr<SlidingLaw> make_sliding_law(const std::string& n) { return sliding_registry.at(n)(); }
std::unique_ptr<RollingLaw> make_rolling_law(const std::string& n) { return rolling_registry.at(n)(); }
std::unique_ptr<TwistingLaw> make_twisting_law(const std::string& n) { return twisting_registry.at(n)(); }
std::vector<std::string> sliding_law_names() { return sliding_registry.names(); }
std::vector<std::string> rolling_law_names() { return rolling_registry.names(); }
std::vector<std::string> twisting_law_names() { return twisting_registry.names(); }

}  // namespace madem::dem
