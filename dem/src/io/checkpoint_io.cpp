#include "madem/dem/io/checkpoint_io.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "array_io.hpp"
#include "madem/dem/io/sealed_file.hpp"
#include "madem/error.hpp"

namespace madem::dem {
namespace {
using namespace io_detail;

void write_vec_attr(const h5::Group& g, const std::string& name, const Vec3& v) {
  g.write_dataset(name, {v.x(), v.y(), v.z()}, "nm ns-1");
}
Vec3 read_vec_attr(const h5::Group& g, const std::string& name) {
  const auto v = g.read_dataset(name, "nm ns-1");
  if (v.size() != 3) g.fail(g.child_path(name), "3 components expected");
  return Vec3(v[0], v[1], v[2]);
}

void write_wall(const h5::Group& parent, const std::string& name, const EngineState::Wall& w) {
  const h5::Group g = parent.create_group(name);
  g.write_attribute("present", std::int64_t(w.present));
  g.write_attribute("height_nm", w.height_nm);
  g.write_attribute("velocity_z_m_per_s", w.velocity_z);
  g.write_attribute("force_z_nN", w.force_z_nN);
  write_histories(g.create_group("histories"), w.history);
}
EngineState::Wall read_wall(const h5::Group& parent, const std::string& name, std::size_t n) {
  const h5::Group g = parent.open_group(name);
  EngineState::Wall w;
  w.present = g.read_int_attribute("present") != 0;
  w.height_nm = g.read_double_attribute("height_nm");
  w.velocity_z = g.read_double_attribute("velocity_z_m_per_s");
  w.force_z_nN = g.read_double_attribute("force_z_nN");
  w.history = read_histories(g.open_group("histories"), w.present ? n : 0);
  return w;
}
}  // namespace

void write_engine_state(const h5::Group& g, const EngineState& s) {
  const Particles& p = s.particles;
  const h5::Group pg = g.create_group("particles");
  pg.write_int_dataset("id", p.id, "1");
  pg.write_dataset("radius", p.radius_nm, "nm");
  pg.write_dataset("mass", p.mass_fg, "fg");
  pg.write_dataset("inertia", p.inertia, "fg nm2");
  pg.write_int_dataset("material", std::vector<std::int64_t>(p.material.begin(), p.material.end()), "1");
  write_vec3(pg, "position", p.position_nm, "nm");
  write_vec3(pg, "velocity", p.velocity, "nm ns-1");
  write_vec3(pg, "angular_velocity", p.angular_velocity, "rad ns-1");
  write_vec3(pg, "force", p.force_nN, "nN");
  write_vec3(pg, "torque", p.torque_aJ, "aJ");
  std::vector<std::int64_t> img;
  for (const auto& i : p.image) img.insert(img.end(), {i.x(), i.y(), i.z()});
  pg.write_int_dataset("image", img, "1");

  const h5::Group q = g.create_group("pairs");
  std::vector<std::int64_t> pi, pj, in_contact;
  std::vector<double> fn, fs;
  for (std::size_t k = 0; k < s.pairs.size(); ++k) {
    pi.push_back(s.pairs[k].i);
    pj.push_back(s.pairs[k].j);
    fn.push_back(s.pair_forces[k].normal_force_nN);
    fs.push_back(s.pair_forces[k].sliding_force_nN);
    in_contact.push_back(s.pair_forces[k].in_contact ? 1 : 0);
  }
  q.write_int_dataset("i", pi, "1");
  q.write_int_dataset("j", pj, "1");
  q.write_dataset("normal_force", fn, "nN");
  q.write_dataset("sliding_force_magnitude", fs, "nN");
  q.write_int_dataset("in_contact", in_contact, "1");
  write_histories(q.create_group("histories"), s.pair_history);
  write_vec3(q, "positions_at_build", s.neighbor_positions_at_build, "nm");
  q.write_attribute("builds", s.neighbor_builds);

  write_wall(g, "substrate", s.substrate);
  write_wall(g, "top_wall", s.top_wall);
  const h5::Group ig = g.create_group("indenter");
  ig.write_attribute("present", std::int64_t(s.indenter.present));
  ig.write_attribute("radius_nm", s.indenter.radius_nm);
  write_vec_attr(ig, "center", s.indenter.center_nm);
  write_vec_attr(ig, "velocity", s.indenter.velocity);
  write_vec_attr(ig, "force", s.indenter.force_nN);
  write_histories(ig.create_group("histories"), s.indenter.history);

  const h5::Group eg = g.create_group("energy");
  for (const auto& f : energy_terms) eg.write_attribute(f.name, s.energy.*f.field);

  const h5::Group ev = g.create_group("events");
  std::vector<std::int64_t> step, kind, a, b;
  std::vector<double> t, efn, efs;
  for (const auto& e : s.events) {
    step.push_back(e.step);
    kind.push_back(static_cast<std::int64_t>(e.kind));
    a.push_back(e.id_i);
    b.push_back(e.id_j);
    t.push_back(e.time_ns);
    efn.push_back(e.normal_force_nN);
    efs.push_back(e.sliding_force_nN);
  }
  ev.write_int_dataset("step", step, "1");
  ev.write_int_dataset("kind", kind, "1");
  ev.write_int_dataset("id_i", a, "1");
  ev.write_int_dataset("id_j", b, "1");
  ev.write_dataset("time", t, "ns");
  ev.write_dataset("normal_force", efn, "nN");
  ev.write_dataset("sliding_force", efs, "nN");

  g.write_attribute("time_ns", s.time_ns);
  g.write_attribute("step", s.step);
  g.write_attribute("forces_valid", std::int64_t(s.forces_valid));
  g.write_attribute("viscous_damping_per_ns", s.viscous_damping_per_ns);
  g.write_attribute("cundall_damping", s.cundall_damping);
  write_vec_attr(g, "body_acceleration", s.body_acceleration);
}

namespace {
// A checkpoint restores a run only if every field is plausible: a step count or time below zero,
// a non-finite number, a pair naming a particle that is not there, or a flag outside 0/1 would
// continue "successfully" with different results.
void validate_engine_state(const h5::Group& g, const EngineState& s) {
  const Particles& p = s.particles;
  auto bad = [&](const std::string& m) { g.fail(g.path(), m); };
  if (s.step < 0) bad("step " + std::to_string(s.step) + " is negative");
  if (!(std::isfinite(s.time_ns) && s.time_ns >= 0.0)) bad("time_ns must be finite and >= 0");
  if (s.neighbor_builds < 0) bad("neighbour build count is negative");
  for (std::size_t k = 0; k < p.size(); ++k) {
    const std::string who = "particle " + std::to_string(p.id[k]) + ": ";
    if (!(std::isfinite(p.radius_nm[k]) && p.radius_nm[k] > 0.0 && std::isfinite(p.mass_fg[k]) && p.mass_fg[k] > 0.0 &&
          std::isfinite(p.inertia[k]) && p.inertia[k] > 0.0))
      bad(who + "radius, mass and inertia must be finite and > 0");
    if (!(p.position_nm[k].allFinite() && p.velocity[k].allFinite() && p.angular_velocity[k].allFinite() &&
          p.force_nN[k].allFinite() && p.torque_aJ[k].allFinite() && s.neighbor_positions_at_build[k].allFinite()))
      bad(who + "a position, velocity, spin, force or torque is not finite");
  }
  for (const auto& q : s.pairs)
    if (q.i >= p.size() || q.j >= p.size() || q.i == q.j) bad("a pair names particle index " + std::to_string(std::max(q.i, q.j)) + " of " + std::to_string(p.size()));
  for (const auto& f : s.pair_forces)
    if (!std::isfinite(f.normal_force_nN) || !std::isfinite(f.sliding_force_nN)) bad("a pair force is not finite");
  for (const auto* hs : {&s.pair_history, &s.substrate.history, &s.top_wall.history, &s.indenter.history})
    for (const auto& h : *hs)
      if (!h.all_finite()) bad("a contact history has a non-finite value");
  if (s.indenter.present && !(std::isfinite(s.indenter.radius_nm) && s.indenter.radius_nm > 0.0 &&
                              s.indenter.center_nm.allFinite() && s.indenter.velocity.allFinite()))
    bad("the indenter's radius, centre or velocity is not valid");
  for (const auto& f : energy_terms)
    if (!std::isfinite(s.energy.*f.field)) bad(std::string("energy term ") + f.name + " is not finite");
}
}  // namespace

EngineState read_engine_state(const h5::Group& g) {
  EngineState s;
  Particles& p = s.particles;
  const h5::Group pg = g.open_group("particles");
  p.id = pg.read_int_dataset("id", "1");
  const std::size_t n = p.id.size();
  p.radius_nm = read_reals(pg, "radius", "nm", n);
  p.mass_fg = read_reals(pg, "mass", "fg", n);
  p.inertia = read_reals(pg, "inertia", "fg nm2", n);
  const auto mat = read_ints(pg, "material", n);
  p.material.assign(mat.begin(), mat.end());
  p.position_nm = read_vec3(pg, "position", "nm", n);
  p.velocity = read_vec3(pg, "velocity", "nm ns-1", n);
  p.angular_velocity = read_vec3(pg, "angular_velocity", "rad ns-1", n);
  p.force_nN = read_vec3(pg, "force", "nN", n);
  p.torque_aJ = read_vec3(pg, "torque", "aJ", n);
  const auto img = read_ints(pg, "image", 3 * n);
  for (std::size_t k = 0; k < n; ++k)
    p.image.emplace_back(int(img[3 * k]), int(img[3 * k + 1]), int(img[3 * k + 2]));

  const h5::Group q = g.open_group("pairs");
  const auto pi = q.read_int_dataset("i", "1");
  const std::size_t m = pi.size();
  const auto pj = read_ints(q, "j", m), in_contact = read_ints(q, "in_contact", m);
  const auto fn = read_reals(q, "normal_force", "nN", m), fs = read_reals(q, "sliding_force_magnitude", "nN", m);
  for (std::size_t k = 0; k < m; ++k) {
    if (pi[k] < 0 || pj[k] < 0) q.fail(q.path(), "negative particle index");
    s.pairs.push_back({static_cast<std::uint32_t>(pi[k]), static_cast<std::uint32_t>(pj[k])});
    s.pair_forces.push_back({fn[k], fs[k], in_contact[k] != 0});
  }
  s.pair_history = read_histories(q.open_group("histories"), m);
  s.neighbor_positions_at_build = read_vec3(q, "positions_at_build", "nm", n);
  s.neighbor_builds = q.read_int_attribute("builds");

  s.substrate = read_wall(g, "substrate", n);
  s.top_wall = read_wall(g, "top_wall", n);
  const h5::Group ig = g.open_group("indenter");
  s.indenter.present = ig.read_int_attribute("present") != 0;
  s.indenter.radius_nm = ig.read_double_attribute("radius_nm");
  s.indenter.center_nm = read_vec_attr(ig, "center");
  s.indenter.velocity = read_vec_attr(ig, "velocity");
  s.indenter.force_nN = read_vec_attr(ig, "force");
  s.indenter.history = read_histories(ig.open_group("histories"), s.indenter.present ? n : 0);

  const h5::Group eg = g.open_group("energy");
  for (const auto& f : energy_terms) s.energy.*f.field = eg.read_double_attribute(f.name);

  const h5::Group ev = g.open_group("events");
  const auto step = ev.read_int_dataset("step", "1");
  const std::size_t ne = step.size();
  const auto kind = read_ints(ev, "kind", ne), a = read_ints(ev, "id_i", ne), b = read_ints(ev, "id_j", ne);
  const auto t = read_reals(ev, "time", "ns", ne), efn = read_reals(ev, "normal_force", "nN", ne);
  const auto efs = read_reals(ev, "sliding_force", "nN", ne);
  for (std::size_t k = 0; k < ne; ++k) {
    if (kind[k] < 0 || kind[k] > 4) ev.fail(ev.path(), "unknown event kind");
    s.events.push_back({step[k], t[k], static_cast<BondEventRecord::Kind>(kind[k]), a[k], b[k], efn[k], efs[k]});
  }

  s.time_ns = g.read_double_attribute("time_ns");
  s.step = g.read_int_attribute("step");
  s.forces_valid = g.read_int_attribute("forces_valid") != 0;
  s.viscous_damping_per_ns = g.read_double_attribute("viscous_damping_per_ns");
  s.cundall_damping = g.read_double_attribute("cundall_damping");
  s.body_acceleration = read_vec_attr(g, "body_acceleration");
  validate_engine_state(g, s);
  return s;
}

// A checkpoint is sealed (format 1.1, sealed_file.hpp): a restart must reproduce the
// uninterrupted run bit for bit, and much of a checkpoint — an indenter's velocity, the energy
// and load series so far — has no invariant a reader could check.
h5::File create_checkpoint(const std::string& path, const std::string& format, const std::string& resolved) {
  h5::File f = create_sealed(path);
  const h5::Group& root = f.root();
  root.write_attribute("format", format);
  root.write_attribute("format_version", std::string("1.1"));
  write_program_provenance(root, resolved);
  return f;
}

h5::File open_checkpoint(const std::string& path, const std::string& format, const std::string& resolved) {
  if (!std::filesystem::exists(path)) throw Error(path + ": no checkpoint to restart from");
  const bool sealed = verify_seal(path);  // (before the HDF5 library parses anything)
  h5::File f = h5::File::open_read_only(path);
  const h5::Group& root = f.root();
  if (!root.has_attribute("format") || root.read_string_attribute("format") != format)
    root.fail("/", "not a " + format + " file");
  // 1.1: sealed (create_checkpoint); 1.0 (before 2026-12-24): no seal, read as before
  const std::string version = root.has_attribute("format_version") ? root.read_string_attribute("format_version") : "";
  if (version != "1.0" && version != "1.1")
    root.fail("/", "format_version '" + version + "' is not one this program reads (1.0, 1.1)");
  if (version == "1.1" && !sealed)
    root.fail("/", "a sealed checkpoint (format 1.1) without its seal: the file is corrupt");
  if (root.read_string_attribute("input_config") != resolved)
    root.fail("/", "the checkpoint was written with a different configuration (compare its attribute input_config)");
  return f;
}

}  // namespace madem::dem
