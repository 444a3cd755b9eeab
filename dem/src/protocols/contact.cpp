// `contact`: one contact of the run's laws, two bodies driven along the normal through approach,
// jump-in, compression to a set δ or force, an optional tangential slide, retraction and pull-off.
// What is written is the force the *engine* applies (its pair loop or wall kernel, the table's
// branch bookkeeping, its events and energy budget), not a direct call of the law: the check
// that the DEM sees a table (or an analytic law) as it is meant (tests/dem/check_contact_*.py).
//   particle_particle:  particle 1 driven, particle 2 held (both kinematic: Engine::set_driven_velocity)
//   particle_substrate: particle 1 driven above the flat substrate z = 0
//   particle_indenter:  particle 1 driven above the resting spherical indenter
// δ = R1 + R2 − d (flat: R1 − z); F_n = F·n on the driven particle (> 0 repulsive), n from the
// partner to it; the tangential force is F − F_n n (its x component: the slide direction).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>
#include <sstream>
#include <string>

#include "madem/contact_theory/elastic_pair.hpp"
#include "madem/dem/config/protocol_settings.hpp"
#include "madem/dem/io/packing_io.hpp"
#include "madem/dem/protocols/protocols.hpp"
#include "madem/error.hpp"
#include "madem/io/output_claim.hpp"
#include "madem/table/table_io.hpp"
#include "../io/output_file.hpp"
#include "indent_spot.hpp"  // one_line
#include "run_checks.hpp"

namespace madem::dem {
namespace {
namespace fs = std::filesystem;

const ContactModelSpec& model_spec(const RunConfig& rc, ContactPair p) {
  switch (p) {
    case ContactPair::particle_particle: return rc.particle_particle;
    case ContactPair::particle_substrate: return rc.particle_substrate;
    case ContactPair::particle_indenter: return rc.particle_indenter;
  }
  return rc.particle_particle;
}

double effective_radius(const ContactSettings& s) {
  return s.pair == ContactPair::particle_substrate ? s.radius_nm
                                                   : contact_theory::effective_radius_nm(s.radius_nm, s.partner_radius_nm);
}

// The start gap: as given, or 0.2 nm beyond the law's interaction range at this R*.
double start_gap(const ContactSettings& s, const ContactModel& m) {
  return s.start_gap_nm >= 0.0 ? s.start_gap_nm : m.interaction_range_nm(effective_radius(s)) + 0.2;
}

std::string fmt_nm(double x) {
  char b[48];
  std::snprintf(b, sizeof b, "%.10g nm", x);
  return b;
}

// One sample of the drive.
struct Sample {
  std::int64_t step = 0;
  double time_ns = 0.0;
  const char* phase = "approach";
  double approach_nm = 0.0, normal_force_nN = 0.0, tangential_force_x_nN = 0.0, tangential_force_nN = 0.0;
  double slide_nm = 0.0;
  bool bonded = false;
  double normal_stored_aJ = 0.0, imbalance_aJ = 0.0;
};

void put_row(std::ostream& o, const Sample& s) {
  char line[512];
  std::snprintf(line, sizeof line, "%lld,%.9g,%s,%.12g,%.12g,%.12g,%.12g,%.9g,%d,%.12g,%.6g\n",
                static_cast<long long>(s.step), s.time_ns, s.phase, s.approach_nm, s.normal_force_nN,
                s.tangential_force_x_nN, s.tangential_force_nN, s.slide_nm, s.bonded ? 1 : 0, s.normal_stored_aJ,
                s.imbalance_aJ);
  o << line;
}

// A change of the contact state (bond formed: jump-in or contact onset; bond broken: pull-off)
// between two samples.
struct Jump {
  bool seen = false;
  double approach_before_nm = 0.0, approach_after_nm = 0.0, force_before_nN = 0.0, force_after_nN = 0.0;
};

}  // namespace

void check_contact_inputs(const RunConfig& rc, const ProtocolOptions& opt, config::Document& doc) {
  ContactSettings s;
  if (!checks::attempt(doc, [&] { s = read_contact_settings(rc); })) return;
  // the table must cover this contact's R* (the same message as a run's coverage check)
  const ContactModelSpec& spec = model_spec(rc, s.pair);
  if (const double R = effective_radius(s); !checks::law_covers(spec, R, R)) {
    const auto& pair = spec.normal.table->pair(spec.normal.table_pair);
    char m[400];
    std::snprintf(m, sizeof m, ": contact.radius_nm: this contact has R* = %.4g nm, but table pair '%s' covers %.4g–%.4g nm",
                  R, spec.normal.table_pair.c_str(), pair.min_radius_nm(), pair.max_radius_nm());
    doc.add_problem(config::ErrorCode::out_of_range, config_position(rc, rc.root["contact"]["radius_nm"]) + m);
  }
  checks::output_usable(rc, doc, "contact", "output_dir", s.output_dir, true, opt.reuse());
}

int run_contact(const RunConfig& rc, const ProtocolOptions& opt) {
  const ContactSettings s = read_contact_settings(rc);
  io::OutputClaim claim(s.output_dir, /*directory=*/true, opt.reuse());
  const auto model = std::make_shared<const ContactModel>(model_spec(rc, s.pair));
  const double R_star = effective_radius(s);
  const double gap0 = start_gap(s, *model), gap_end = s.end_gap_nm >= 0.0 ? s.end_gap_nm : gap0;
  const bool pp = s.pair == ContactPair::particle_particle, flat = s.pair == ContactPair::particle_substrate;
  const double R1 = s.radius_nm, R2 = flat ? 0.0 : s.partner_radius_nm;

  // bodies: the partner at the centre of a box wide enough that no periodic image interacts
  const double L = std::max(200.0, 20.0 * (R1 + R2 + gap0));
  const Box box{L, L};
  const Vec3 partner(0.5 * L, 0.5 * L, flat ? 0.0 : R2 + 10.0);
  Particles p;
  p.add(1, partner + Vec3(0, 0, (flat ? 0.0 : R2) + R1 + gap0), R1, rc.particle_density);
  if (pp) p.add(2, partner, R2, rc.particle_density);
  EngineSettings es = rc.engine;
  es.viscous_damping_per_ns = 0.0;
  es.cundall_damping = 0.0;
  Engine e(std::move(p), box, model, es);  // (one particle: no pairs; the pair model enters only the
                                           // time-step check, which skips radii outside a table)
  if (flat) e.set_substrate(partner.z(), model);
  if (s.pair == ContactPair::particle_indenter) e.set_indenter(partner, R2, Vec3::Zero(), model);
  const double v = s.velocity_m_per_s;
  e.set_driven_velocity(0, Vec3(0, 0, -v));
  if (pp) e.set_driven_velocity(1, Vec3::Zero());

  auto sample = [&](const char* phase, double slide_nm) {
    const Particles& q = e.particles();
    Vec3 n = Vec3::UnitZ();
    Sample r;
    if (flat) {
      r.approach_nm = R1 - (q.position_nm[0].z() - partner.z());
    } else {
      const Vec3 d = box.separation(q.position_nm[0], pp ? q.position_nm[1] : e.indenter()->center_nm);
      n = d.normalized();
      r.approach_nm = R1 + R2 - d.norm();
    }
    const Vec3& F = q.force_nN[0];
    r.step = e.step_count();
    r.time_ns = e.time_ns();
    r.phase = phase;
    r.normal_force_nN = F.dot(n);
    const Vec3 Ft = F - r.normal_force_nN * n;
    r.tangential_force_x_nN = Ft.x();
    r.tangential_force_nN = Ft.norm();
    r.slide_nm = slide_nm;
    if (pp) r.bonded = !e.pair_histories().empty() && e.pair_histories()[0].bonded;
    else if (flat) r.bonded = e.substrate()->history[0].bonded;
    else r.bonded = e.indenter()->history[0].bonded;
    r.normal_stored_aJ = e.energy().normal_stored;
    r.imbalance_aJ = e.energy().imbalance();
    return r;
  };

  std::ostringstream csv;
  csv << "# madem-dem contact " << table::madem_version() << " (git " << table::madem_git_commit() << "), config "
      << indent_detail::one_line(rc.file) << "\n# table " << indent_detail::one_line(rc.table_file.empty() ? "(none)" : rc.table_file) << " sha256 "
      << (rc.table_file.empty() ? "-" : sha256_of_file(rc.table_file)) << "\n# pair " << contact_pair_name(s.pair)
      << ", R1 = " << fmt_nm(R1) << ", R2 = " << (flat ? std::string("flat") : fmt_nm(R2)) << ", R* = " << R_star
      << " nm, v = " << v << " m/s, dt = " << es.time_step_ns * 1e3 << " ps\n"
      << "step,time_ns,phase,approach_nm,normal_force_nN,tangential_force_x_nN,tangential_force_nN,slide_nm,bonded,"
         "normal_stored_aJ,energy_imbalance_aJ\n";

  // the drive: approach until max_approach / max_force, slide, retract to the end gap
  const double dt = es.time_step_ns;
  const double path_nm = 2.0 * (gap0 + gap_end + (s.max_approach_nm > 0.0 ? s.max_approach_nm : R_star)) + 1.0;
  const auto max_steps = static_cast<std::int64_t>(path_nm / (v * dt) + (s.slide_distance_nm > 0.0 ? s.slide_distance_nm / (s.slide_velocity_m_per_s * dt) : 0.0)) + 1000;
  const char* phase = "approach";
  double slide_x0 = 0.0, slide = 0.0;
  e.step();  // forces exist from the first step on (the engine evaluates them in step())
  Sample last = sample(phase, 0.0), prev = last;
  put_row(csv, last);
  Jump jump_in, pull_off;
  double max_approach = last.approach_nm, max_force = last.normal_force_nN, min_force_retraction = 0.0;
  bool wrote_prev = true;
  std::int64_t rows = 1;
  while (true) {
    e.step();
    prev = last;
    last = sample(phase, slide);
    bool formed = false, broken = false;
    for (const BondEventRecord& ev : e.take_events()) {
      formed = formed || ev.kind == BondEventRecord::Kind::formed;
      broken = broken || ev.kind == BondEventRecord::Kind::broken;
    }
    if (formed && !jump_in.seen) jump_in = {true, prev.approach_nm, last.approach_nm, prev.normal_force_nN, last.normal_force_nN};
    if (broken && std::string(phase) == "retract")
      pull_off = {true, prev.approach_nm, last.approach_nm, prev.normal_force_nN, last.normal_force_nN};
    const bool event = formed || broken;
    if (event && !wrote_prev) put_row(csv, prev), ++rows;
    wrote_prev = event || e.step_count() % s.output_every_steps == 0;
    if (wrote_prev) put_row(csv, last), ++rows;
    max_approach = std::max(max_approach, last.approach_nm);
    max_force = std::max(max_force, last.normal_force_nN);
    const std::string ph = phase;
    if (ph == "retract") min_force_retraction = std::min(min_force_retraction, last.normal_force_nN);
    if (ph == "approach") {
      const bool at_depth = s.max_approach_nm > 0.0 && last.approach_nm >= s.max_approach_nm;
      const bool at_force = s.max_force_nN > 0.0 && last.normal_force_nN >= s.max_force_nN;
      if (!(s.max_approach_nm > 0.0) && last.approach_nm > R_star)
        throw Error(rc.file + ": contact: the drive reached δ = R* = " + std::to_string(R_star) +
                    " nm without reaching max_force_nN");
      if (at_depth || at_force) {
        if (s.slide_distance_nm > 0.0) {
          phase = "slide";
          slide_x0 = e.particles().position_nm[0].x();
          e.set_driven_velocity(0, Vec3(s.slide_velocity_m_per_s, 0, 0));
        } else {
          phase = "retract";
          e.set_driven_velocity(0, Vec3(0, 0, v));
        }
      }
    } else if (ph == "slide") {
      slide = e.particles().position_nm[0].x() - slide_x0;
      if (slide >= s.slide_distance_nm) {
        phase = "retract";
        e.set_driven_velocity(0, Vec3(0, 0, v));
      }
    } else if (-last.approach_nm >= gap_end) {
      break;
    }
    if (e.step_count() > max_steps)
      throw Error(rc.file + ": contact: the drive did not end within " + std::to_string(max_steps) + " steps");
  }
  if (!wrote_prev) put_row(csv, last), ++rows;

  const EnergyBudget& en = e.energy();
  std::ostringstream sum;
  auto line = [&](const char* key, double x) {
    char b[160];
    std::snprintf(b, sizeof b, "%s = %.12g\n", key, x);
    sum << b;
  };
  const ContactModelSpec& ms = model_spec(rc, s.pair);
  sum << "# madem-dem contact: " << contact_pair_name(s.pair) << " (" << ms.normal.name
      << (ms.normal.name == "tabulated" ? ", table pair " + ms.normal.table_pair : std::string()) << ")\n";
  sum << "pair = " << contact_pair_name(s.pair) << "\n";
  line("radius_nm", R1);
  line("partner_radius_nm", R2);
  line("effective_radius_nm", R_star);
  line("effective_modulus_GPa", ms.normal.effective_modulus_GPa);
  line("work_of_adhesion_J_per_m2", ms.normal.work_of_adhesion);
  line("velocity_m_per_s", v);
  line("time_step_ps", dt * 1e3);
  line("start_gap_nm", gap0);
  line("end_gap_nm", gap_end);
  line("steps", static_cast<double>(e.step_count()));
  line("rows", static_cast<double>(rows));
  line("max_approach_nm", max_approach);
  line("max_normal_force_nN", max_force);
  auto put_jump = [&](const std::string& key, const Jump& j) {
    line(key.c_str(), j.seen ? 1 : 0);
    line((key + "_approach_before_nm").c_str(), j.approach_before_nm);
    line((key + "_approach_nm").c_str(), j.approach_after_nm);
    line((key + "_force_before_nN").c_str(), j.force_before_nN);
    line((key + "_force_after_nN").c_str(), j.force_after_nN);
  };
  put_jump("bond_formed", jump_in);
  put_jump("bond_broken", pull_off);
  line("min_force_retraction_nN", min_force_retraction);
  line("bonded_at_end", last.bonded ? 1 : 0);
  line("driver_work_aJ", en.wall_work);
  line("hysteresis_dissipated_aJ", en.hysteresis_dissipated);
  line("sliding_dissipated_aJ", en.sliding_dissipated);
  line("normal_stored_end_aJ", en.normal_stored);
  line("energy_imbalance_aJ", en.imbalance());
  if (const std::string u = checks::stated_uncertainty(model_spec(rc, s.pair), R_star, R_star); !u.empty())
    sum << "table_uncertainty = " << u << "\n";
  sum << "# resolved configuration:\n";
  std::istringstream cfg(rc.resolved_yaml);
  for (std::string l; std::getline(cfg, l);) sum << "#   " << l << "\n";

  const fs::path dir = s.output_dir;
  madem::io::create_output_directory(dir.string());
  write_file_atomically(dir / "curve.csv", csv.str());
  write_file_atomically(dir / "summary.txt", sum.str());
  claim.finish();
  std::printf("contact: %s, R* = %.4g nm: max δ %.4g nm, max F %.4g nN; bond formed %s, broken %s; results in %s\n",
              contact_pair_name(s.pair), R_star, max_approach, max_force, jump_in.seen ? "yes" : "no",
              pull_off.seen ? "yes" : "no", dir.string().c_str());
  return 0;
}

}  // namespace madem::dem
