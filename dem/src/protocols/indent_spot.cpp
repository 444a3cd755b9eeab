#include "indent_spot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "../io/array_io.hpp"
#include "madem/dem/io/snapshot_io.hpp"
#include "madem/dem/protocols/indent_progress.hpp"
#include "madem/error.hpp"
#include "madem/io/output_claim.hpp"
#include "madem/table/table_io.hpp"
#include "../io/output_file.hpp"

namespace madem::dem::indent_detail {
namespace {

const char* event_name(BondEventRecord::Kind k) {
  static const char* names[] = {"formed", "broken", "sign_switch", "stick_to_slip", "slip_to_stick"};
  return names[static_cast<int>(k)];
}
const char* reason_name(SnapshotReason r) {
  static const char* names[] = {"time", "depth", "load", "maximum", "withdrawn"};
  return names[static_cast<int>(r)];
}

bool indenter_in_contact(const Engine& e) {  // every step: stops at the first bond
  for (const auto& h : e.indenter()->history)
    if (h.bonded) return true;
  return false;
}
std::int64_t particles_on_indenter(const Engine& e) {  // at the end of a cycle
  std::int64_t n = 0;
  for (const auto& h : e.indenter()->history) n += h.bonded ? 1 : 0;
  return n;
}

template <class Row, class T>
std::vector<T> column(const std::vector<Row>& rows, T (*get)(const Row&)) {
  std::vector<T> out;
  out.reserve(rows.size());
  for (const Row& r : rows) out.push_back(get(r));
  return out;
}

using io_detail::read_ints;
using io_detail::read_reals;

void write_curve(const h5::Group& g, const std::vector<CurveRow>& rows) {
  g.write_int_dataset("cycle", column<CurveRow, std::int64_t>(rows, [](const CurveRow& r) { return r.cycle; }), "1");
  g.write_int_dataset("phase", column<CurveRow, std::int64_t>(rows, [](const CurveRow& r) { return std::int64_t(r.phase); }), "1");
  g.write_dataset("time", column<CurveRow, double>(rows, [](const CurveRow& r) { return r.time_ns; }), "ns");
  g.write_dataset("indenter_z", column<CurveRow, double>(rows, [](const CurveRow& r) { return r.indenter_z_nm; }), "nm");
  g.write_dataset("depth", column<CurveRow, double>(rows, [](const CurveRow& r) { return r.depth_nm; }), "nm");
  g.write_dataset("load", column<CurveRow, double>(rows, [](const CurveRow& r) { return r.load_nN; }), "nN");
}

void write_energy(const h5::Group& g, const std::vector<EnergyRow>& rows) {
  g.write_dataset("time", column<EnergyRow, double>(rows, [](const EnergyRow& r) { return r.time_ns; }), "ns");
  for (const auto& c : energy_terms) {
    std::vector<double> v;
    for (const auto& r : rows) v.push_back(r.budget.*c.field);
    g.write_dataset(c.name, v, "aJ");
  }
}

void write_events(const h5::Group& g, const std::vector<EventRow>& rows) {
  g.write_int_dataset("cycle", column<EventRow, std::int64_t>(rows, [](const EventRow& r) { return r.cycle; }), "1");
  g.write_int_dataset("step", column<EventRow, std::int64_t>(rows, [](const EventRow& r) { return r.event.step; }), "1");
  g.write_int_dataset("kind", column<EventRow, std::int64_t>(rows, [](const EventRow& r) { return std::int64_t(r.event.kind); }), "1");
  g.write_int_dataset("id_i", column<EventRow, std::int64_t>(rows, [](const EventRow& r) { return r.event.id_i; }), "1");
  g.write_int_dataset("id_j", column<EventRow, std::int64_t>(rows, [](const EventRow& r) { return r.event.id_j; }), "1");
  g.write_dataset("time", column<EventRow, double>(rows, [](const EventRow& r) { return r.event.time_ns; }), "ns");
  g.write_dataset("depth", column<EventRow, double>(rows, [](const EventRow& r) { return r.depth_nm; }), "nm");
  g.write_dataset("normal_force", column<EventRow, double>(rows, [](const EventRow& r) { return r.event.normal_force_nN; }), "nN");
  g.write_dataset("sliding_force", column<EventRow, double>(rows, [](const EventRow& r) { return r.event.sliding_force_nN; }), "nN");
}

void write_snapshot_index(const h5::Group& g, const std::vector<SnapshotRow>& rows) {
  g.write_int_dataset("index", column<SnapshotRow, std::int64_t>(rows, [](const SnapshotRow& r) { return r.index; }), "1");
  g.write_int_dataset("cycle", column<SnapshotRow, std::int64_t>(rows, [](const SnapshotRow& r) { return r.cycle; }), "1");
  g.write_int_dataset("step", column<SnapshotRow, std::int64_t>(rows, [](const SnapshotRow& r) { return r.step; }), "1");
  g.write_int_dataset("reason", column<SnapshotRow, std::int64_t>(rows, [](const SnapshotRow& r) { return std::int64_t(r.reason); }), "1");
  g.write_dataset("trigger_value", column<SnapshotRow, double>(rows, [](const SnapshotRow& r) { return r.trigger_value; }), "1");
  g.write_dataset("time", column<SnapshotRow, double>(rows, [](const SnapshotRow& r) { return r.time_ns; }), "ns");
  g.write_dataset("depth", column<SnapshotRow, double>(rows, [](const SnapshotRow& r) { return r.depth_nm; }), "nm");
  g.write_dataset("load", column<SnapshotRow, double>(rows, [](const SnapshotRow& r) { return r.load_nN; }), "nN");
}

void write_cycles(const h5::Group& g, const std::vector<CycleResult>& rows) {
  g.write_dataset("max_depth", column<CycleResult, double>(rows, [](const CycleResult& r) { return r.max_depth_nm; }), "nm");
  g.write_dataset("max_load", column<CycleResult, double>(rows, [](const CycleResult& r) { return r.max_load_nN; }), "nN");
  g.write_dataset("residual_depth", column<CycleResult, double>(rows, [](const CycleResult& r) { return r.residual_depth_nm; }), "nm");
  g.write_dataset("release_depth", column<CycleResult, double>(rows, [](const CycleResult& r) { return r.release_depth_nm; }), "nm");
  g.write_int_dataset("free_at_end",
                      column<CycleResult, std::int64_t>(rows, [](const CycleResult& r) { return std::int64_t(r.free_at_end); }), "1");
  g.write_int_dataset("adhering_particles",
                      column<CycleResult, std::int64_t>(rows, [](const CycleResult& r) { return r.adhering_particles; }), "1");
  g.write_int_dataset("bonded_at_turn",
                      column<CycleResult, std::int64_t>(rows, [](const CycleResult& r) { return r.bonded_at_turn; }), "1");
  g.write_dataset("indenter_work", column<CycleResult, double>(rows, [](const CycleResult& r) { return r.indenter_work_aJ; }), "aJ");
  g.write_dataset("dissipated", column<CycleResult, double>(rows, [](const CycleResult& r) { return r.dissipated_aJ; }), "aJ");
  std::vector<double> loads;  // cycles × depths, row by row
  for (const auto& r : rows) loads.insert(loads.end(), r.loads_at_depths_nN.begin(), r.loads_at_depths_nN.end());
  g.write_dataset("loads_at_depths", loads, "nN");
}

}  // namespace

const char* phase_name(Phase p) {
  static const char* names[] = {"loading", "holding", "unloading"};
  return names[static_cast<int>(p)];
}

std::string SnapshotRow::file_stem() const {
  char b[64];
  std::snprintf(b, sizeof b, "snapshot_%04lld", static_cast<long long>(index));
  return b;
}

// ------------------------------------------------------------------ provenance
std::string one_line(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (static_cast<unsigned char>(c) >= 0x20 && c != 0x7f) {
      out += c;
    } else {
      char b[8];
      std::snprintf(b, sizeof b, "\\x%02x", static_cast<unsigned>(static_cast<unsigned char>(c)));
      out += b;
    }
  }
  return out;
}

std::string Provenance::csv_header() const {
  return "# madem-dem " + table::madem_version() + " (git " + table::madem_git_commit() + "), config " + one_line(config_file) +
         "\n# table " + one_line(table_file) + " sha256 " + table_sha256 + "\n# packing " + one_line(packing_file) +
         " sha256 " + packing_sha256 + "\n# resolved configuration: attribute input_config of indent.h5\n";
}

void Provenance::write(const h5::Group& root) const {
  root.write_attribute("creator", std::string("madem-dem indent"));
  io_detail::write_program_provenance(root, resolved_config);
  root.write_attribute("config_file", config_file);
  root.write_attribute("table_file", table_file);
  root.write_attribute("table_sha256", table_sha256);
  root.write_attribute("packing_file", packing_file);
  root.write_attribute("packing_sha256", packing_sha256);
  root.write_attribute("table_uncertainty", table_uncertainty);
}

// ------------------------------------------------------------------ state I/O
void write_spot_state(const h5::Group& g, const SpotState& s) {
  g.write_attribute("cycle", s.cycle);
  g.write_attribute("phase", std::int64_t(s.phase));
  g.write_attribute("step_in_cycle", s.step_in_cycle);
  g.write_attribute("start_time_ns", s.start_time_ns);
  g.write_attribute("cycle_start_ns", s.cycle_start_ns);
  g.write_attribute("turn_time_ns", s.turn_time_ns);
  g.write_attribute("hold_until_ns", s.hold_until_ns);
  g.write_attribute("z_contact_nm", s.z_contact_nm);
  g.write_attribute("cycle_max_depth_nm", s.cycle_max_depth_nm);
  g.write_attribute("cycle_max_load_nN", s.cycle_max_load_nN);
  g.write_attribute("zero_load_depth_nm", s.zero_load_depth_nm);
  g.write_attribute("previous_depth_nm", s.previous_depth_nm);
  g.write_attribute("previous_load_nN", s.previous_load_nN);
  g.write_attribute("cycle_start_work_aJ", s.cycle_start_work_aJ);
  g.write_attribute("cycle_start_dissipated_aJ", s.cycle_start_dissipated_aJ);
  g.write_attribute("cycle_bonded_at_turn", s.cycle_bonded_at_turn);
  g.write_dataset("cycle_loads_at_depths", s.cycle_loads_at_depths_nN, "nN");
  g.write_attribute("next_time_snapshot", std::int64_t(s.next_time_snapshot));
  g.write_attribute("next_depth_snapshot", std::int64_t(s.next_depth_snapshot));
  g.write_attribute("next_load_snapshot", std::int64_t(s.next_load_snapshot));
  g.write_attribute("finished", std::int64_t(s.finished));
  write_curve(g.create_group("load_curve"), s.curve);
  write_energy(g.create_group("energy"), s.energy);
  write_events(g.create_group("bond_events"), s.events);
  write_snapshot_index(g.create_group("snapshots"), s.snapshots);
  write_cycles(g.create_group("cycles"), s.cycles);
}

SpotState read_spot_state(const h5::Group& g) {
  SpotState s;
  s.cycle = g.read_int_attribute("cycle");
  const auto phase = g.read_int_attribute("phase");
  if (phase < 0 || phase > 2) g.fail(g.path(), "unknown phase");
  s.phase = static_cast<Phase>(phase);
  s.step_in_cycle = g.read_int_attribute("step_in_cycle");
  s.start_time_ns = g.read_double_attribute("start_time_ns");
  s.cycle_start_ns = g.read_double_attribute("cycle_start_ns");
  s.turn_time_ns = g.read_double_attribute("turn_time_ns");
  s.hold_until_ns = g.read_double_attribute("hold_until_ns");
  s.z_contact_nm = g.read_double_attribute("z_contact_nm");
  s.cycle_max_depth_nm = g.read_double_attribute("cycle_max_depth_nm");
  s.cycle_max_load_nN = g.read_double_attribute("cycle_max_load_nN");
  s.zero_load_depth_nm = g.read_double_attribute("zero_load_depth_nm");
  s.previous_depth_nm = g.read_double_attribute("previous_depth_nm");
  s.previous_load_nN = g.read_double_attribute("previous_load_nN");
  s.cycle_start_work_aJ = g.read_double_attribute("cycle_start_work_aJ");
  s.cycle_start_dissipated_aJ = g.read_double_attribute("cycle_start_dissipated_aJ");
  s.cycle_bonded_at_turn = g.read_int_attribute("cycle_bonded_at_turn");
  s.cycle_loads_at_depths_nN = g.read_dataset("cycle_loads_at_depths", "nN");
  s.next_time_snapshot = static_cast<std::uint64_t>(g.read_int_attribute("next_time_snapshot"));
  s.next_depth_snapshot = static_cast<std::uint64_t>(g.read_int_attribute("next_depth_snapshot"));
  s.next_load_snapshot = static_cast<std::uint64_t>(g.read_int_attribute("next_load_snapshot"));
  s.finished = g.read_int_attribute("finished") != 0;

  const h5::Group c = g.open_group("load_curve");
  const auto cyc = c.read_int_dataset("cycle", "1");
  const std::size_t nc = cyc.size();
  const auto ph = read_ints(c, "phase", nc);
  const auto t = read_reals(c, "time", "ns", nc), z = read_reals(c, "indenter_z", "nm", nc), d = read_reals(c, "depth", "nm", nc),
             f = read_reals(c, "load", "nN", nc);
  for (std::size_t k = 0; k < nc; ++k) s.curve.push_back({cyc[k], static_cast<Phase>(ph[k]), t[k], z[k], d[k], f[k]});

  const h5::Group en = g.open_group("energy");
  const auto te = en.read_dataset("time", "ns");
  s.energy.resize(te.size());
  for (std::size_t k = 0; k < te.size(); ++k) s.energy[k].time_ns = te[k];
  for (const auto& col : energy_terms) {
    const auto v = read_reals(en, col.name, "aJ", te.size());
    for (std::size_t k = 0; k < te.size(); ++k) s.energy[k].budget.*col.field = v[k];
  }

  const h5::Group ev = g.open_group("bond_events");
  const auto ecyc = ev.read_int_dataset("cycle", "1");
  const std::size_t ne = ecyc.size();
  const auto step = read_ints(ev, "step", ne), kind = read_ints(ev, "kind", ne), a = read_ints(ev, "id_i", ne), b = read_ints(ev, "id_j", ne);
  const auto et = read_reals(ev, "time", "ns", ne), ed = read_reals(ev, "depth", "nm", ne), fn = read_reals(ev, "normal_force", "nN", ne),
             fs = read_reals(ev, "sliding_force", "nN", ne);
  for (std::size_t k = 0; k < ne; ++k) {
    if (kind[k] < 0 || kind[k] > 4) ev.fail(ev.path(), "unknown event kind");
    s.events.push_back({ecyc[k], ed[k], {step[k], et[k], static_cast<BondEventRecord::Kind>(kind[k]), a[k], b[k], fn[k], fs[k]}});
  }

  const h5::Group sn = g.open_group("snapshots");
  const auto idx = sn.read_int_dataset("index", "1");
  const std::size_t ns = idx.size();
  const auto scyc = read_ints(sn, "cycle", ns), sstep = read_ints(sn, "step", ns), reason = read_ints(sn, "reason", ns);
  const auto tv = read_reals(sn, "trigger_value", "1", ns), st = read_reals(sn, "time", "ns", ns), sd = read_reals(sn, "depth", "nm", ns),
             sl = read_reals(sn, "load", "nN", ns);
  for (std::size_t k = 0; k < ns; ++k) {
    if (reason[k] < 0 || reason[k] > 4) sn.fail(sn.path(), "unknown snapshot reason");
    s.snapshots.push_back({idx[k], scyc[k], sstep[k], static_cast<SnapshotReason>(reason[k]), tv[k], st[k], sd[k], sl[k]});
  }

  const h5::Group cy = g.open_group("cycles");
  const auto md = cy.read_dataset("max_depth", "nm");
  const auto ml = read_reals(cy, "max_load", "nN", md.size()), rd = read_reals(cy, "residual_depth", "nm", md.size()),
             rel = read_reals(cy, "release_depth", "nm", md.size());
  const auto fr = read_ints(cy, "free_at_end", md.size()), adh = read_ints(cy, "adhering_particles", md.size());
  const auto turn = read_ints(cy, "bonded_at_turn", md.size());
  const auto work = read_reals(cy, "indenter_work", "aJ", md.size()), diss = read_reals(cy, "dissipated", "aJ", md.size());
  const auto loads = cy.read_dataset("loads_at_depths", "nN");
  const std::size_t nd = md.empty() ? 0 : loads.size() / md.size();
  if (nd * md.size() != loads.size()) cy.fail(cy.path(), "loads_at_depths is not cycles × depths");
  for (std::size_t k = 0; k < md.size(); ++k)
    s.cycles.push_back({md[k], ml[k], rd[k], rel[k], fr[k] != 0, adh[k], turn[k], work[k], diss[k],
                        std::vector<double>(loads.begin() + static_cast<std::ptrdiff_t>(k * nd),
                                            loads.begin() + static_cast<std::ptrdiff_t>((k + 1) * nd))});
  return s;
}

// ------------------------------------------------------------------ the run
IndentSpot::IndentSpot(Engine& engine, const Settings& settings, std::filesystem::path out_dir, std::vector<Vec3> ref_x,
                       std::vector<Eigen::Vector3i> ref_image, ParticleId particle_id, SpotState state)
    : e_(engine),
      s_(settings),
      out_dir_(std::move(out_dir)),
      ref_x_(std::move(ref_x)),
      ref_image_(std::move(ref_image)),
      particle_id_(particle_id),
      state_(std::move(state)) {
  if (!e_.indenter()) throw Error("indent: the engine has no indenter");
  if (e_.step_count() == 0) {  // a fresh start (a restored engine carries its velocity)
    state_.start_time_ns = state_.cycle_start_ns = e_.time_ns();
    state_.cycle_loads_at_depths_nN.assign(s_.measure_depths_nm.size(), std::numeric_limits<double>::quiet_NaN());
    e_.set_indenter_velocity(Vec3(0, 0, -s_.velocity_m_per_s));
  }
  if (state_.cycle_loads_at_depths_nN.size() != s_.measure_depths_nm.size())
    throw Error("indent: the checkpoint's depth measures do not match measure_depths_nm");
}

void IndentSpot::snapshot(SnapshotReason reason, double value, double depth, double load) {
  SpotState& st = state_;
  SnapshotRow row{static_cast<std::int64_t>(st.snapshots.size()) + 1, st.cycle, e_.step_count(), reason, value,
                  e_.time_ns(), depth, load};
  double cutoff = s_.strain_cutoff_nm;
  if (cutoff <= 0.0) {
    const auto& r = e_.particles().radius_nm;
    cutoff = 1.5 * 2.0 * (r.empty() ? 1.0 : *std::max_element(r.begin(), r.end()));
  }
  const SnapshotFields f = snapshot_fields(e_, ref_x_, ref_image_, cutoff);
  const std::filesystem::path dir = out_dir_ / "snapshots";
  madem::io::create_output_directory(dir.string());
  std::ostringstream title;
  title << "madem-dem indent snapshot " << row.index << ": cycle " << row.cycle << ", " << reason_name(reason) << ", t = "
        << row.time_ns << " ns, depth = " << depth << " nm, load = " << load << " nN";
  if (s_.write_dump) write_lammps_dump((dir / (row.file_stem() + ".dump")).string(), e_, f);
  if (s_.write_vtk) write_vtk_polydata((dir / (row.file_stem() + ".vtk")).string(), e_, f, title.str());
  st.snapshots.push_back(row);
}

bool IndentSpot::advance() {
  SpotState& st = state_;
  if (st.finished) return true;
  const double v = s_.velocity_m_per_s;
  e_.step();
  const double t = e_.time_ns();
  const double z = e_.indenter()->center_nm.z();
  const double load = e_.indenter()->force_on_indenter_nN.z();
  const bool touching = indenter_in_contact(e_);
  if (std::isnan(st.z_contact_nm) && touching) st.z_contact_nm = z;
  const double depth = depth_nm();
  st.cycle_max_depth_nm = std::max(st.cycle_max_depth_nm, depth);
  st.cycle_max_load_nN = std::max(st.cycle_max_load_nN, load);

  const Phase before = st.phase;
  if (before == Phase::loading && !std::isnan(st.z_contact_nm))  // load at fixed depths, within the step
    for (std::size_t k = 0; k < s_.measure_depths_nm.size(); ++k) {
      const double d = s_.measure_depths_nm[k];
      if (!std::isnan(st.cycle_loads_at_depths_nN[k]) || depth < d) continue;
      const double f = depth > st.previous_depth_nm ? (d - st.previous_depth_nm) / (depth - st.previous_depth_nm) : 1.0;
      st.cycle_loads_at_depths_nN[k] = st.previous_load_nN + std::clamp(f, 0.0, 1.0) * (load - st.previous_load_nN);
    }
  st.previous_depth_nm = depth;
  st.previous_load_nN = load;
  if (st.phase == Phase::loading && (load >= s_.max_load_nN || (s_.max_depth_nm > 0 && depth >= s_.max_depth_nm))) {
    st.cycle_bonded_at_turn = particles_on_indenter(e_);
    st.phase = s_.hold_ns > 0 ? Phase::holding : Phase::unloading;
    st.hold_until_ns = t + s_.hold_ns;
    st.turn_time_ns = t;
    e_.set_indenter_velocity(st.phase == Phase::holding ? Vec3::Zero() : Vec3(0, 0, v));
  } else if (st.phase == Phase::holding && t >= st.hold_until_ns) {
    st.phase = Phase::unloading;
    st.turn_time_ns = t;
    e_.set_indenter_velocity(Vec3(0, 0, v));
  }
  if (st.phase == Phase::unloading && before == Phase::unloading && std::isnan(st.zero_load_depth_nm) && load <= 0.0)
    st.zero_load_depth_nm = depth;
  // A cycle ends when the indenter is free, or max_withdrawal above first contact with particles
  // still adhering to it (picked up: adhesion can hold a particle, or a chain, indefinitely).
  const bool free = !touching && load == 0.0;
  const bool withdrawn_far = s_.max_withdrawal_nm > 0.0 && depth <= -s_.max_withdrawal_nm;
  const bool done = st.phase == Phase::unloading && (free || withdrawn_far);

  for (const auto& ev : e_.take_events()) st.events.push_back({st.cycle, depth, ev});
  if (st.step_in_cycle % s_.output_every_steps == 0 || done || st.phase != before) {  // turning points always recorded
    st.curve.push_back({st.cycle, before, t, z, depth, load});
    st.energy.push_back({t, e_.energy()});
  }
  // snapshots: times since the start; depths and loads while loading, every cycle
  while (st.next_time_snapshot < s_.snapshot_times_ns.size() &&
         t - st.start_time_ns >= s_.snapshot_times_ns[st.next_time_snapshot])
    snapshot(SnapshotReason::time, s_.snapshot_times_ns[st.next_time_snapshot++], depth, load);
  if (before == Phase::loading) {
    while (st.next_depth_snapshot < s_.snapshot_depths_nm.size() && depth >= s_.snapshot_depths_nm[st.next_depth_snapshot])
      snapshot(SnapshotReason::depth, s_.snapshot_depths_nm[st.next_depth_snapshot++], depth, load);
    while (st.next_load_snapshot < s_.snapshot_loads_nN.size() && load >= s_.snapshot_loads_nN[st.next_load_snapshot])
      snapshot(SnapshotReason::load, s_.snapshot_loads_nN[st.next_load_snapshot++], depth, load);
    if (s_.snapshot_turning_points && st.phase != Phase::loading) snapshot(SnapshotReason::maximum, load, depth, load);
  }

  if (done) {
    if (s_.snapshot_turning_points) snapshot(SnapshotReason::withdrawn, depth, depth, load);
    const EnergyBudget& b = e_.energy();
    st.cycles.push_back({st.cycle_max_depth_nm, st.cycle_max_load_nN,
                         std::isnan(st.zero_load_depth_nm) ? depth : st.zero_load_depth_nm, depth, free,
                         particles_on_indenter(e_), st.cycle_bonded_at_turn, b.indenter_work - st.cycle_start_work_aJ,
                         b.dissipated() - st.cycle_start_dissipated_aJ, st.cycle_loads_at_depths_nN});
    st.cycle_start_work_aJ = b.indenter_work;
    st.cycle_start_dissipated_aJ = b.dissipated();
    st.cycle_bonded_at_turn = 0;
    st.cycle_loads_at_depths_nN.assign(s_.measure_depths_nm.size(), std::numeric_limits<double>::quiet_NaN());
    if (st.cycle >= s_.cycles) {
      st.finished = true;
      return true;
    }
    // next cycle at the same spot, from where the indenter came free
    ++st.cycle;
    st.phase = Phase::loading;
    st.step_in_cycle = 0;
    st.cycle_start_ns = t;
    st.cycle_max_depth_nm = st.cycle_max_load_nN = 0.0;
    st.zero_load_depth_nm = std::numeric_limits<double>::quiet_NaN();
    st.next_depth_snapshot = st.next_load_snapshot = 0;
    e_.set_indenter_velocity(Vec3(0, 0, -v));
    return false;
  }
  if (t - st.cycle_start_ns > s_.max_time_ns)
    throw Error("indent: cycle " + std::to_string(st.cycle) + " did not finish within max_time_ns = " +
                std::to_string(s_.max_time_ns) + " (depth " + std::to_string(depth) + " nm, load " + std::to_string(load) + " nN)");
  ++st.step_in_cycle;
  return false;
}

double IndentSpot::depth_nm() const {
  return std::isnan(state_.z_contact_nm) ? 0.0 : state_.z_contact_nm - e_.indenter()->center_nm.z();
}

double IndentSpot::fraction_done() const {
  const SpotState& st = state_;
  if (st.finished) return 1.0;
  double f = 0.0;
  if (st.phase == Phase::loading) {
    // at constant speed time ∝ depth, and depth ∝ load^(2/3) for a Hertz-like response
    const double load = e_.indenter()->force_on_indenter_nN.z();
    double g = std::cbrt(std::pow(std::max(load, 0.0) / s_.max_load_nN, 2.0));
    if (s_.max_depth_nm > 0) g = std::max(g, depth_nm() / s_.max_depth_nm);
    f = 0.5 * std::clamp(g, 0.0, 1.0);
  } else if (st.phase == Phase::holding) {
    f = 0.5;
  } else {  // measured along the withdrawal path (protocols/indent_progress.hpp)
    f = 0.5 + 0.5 * withdrawal_fraction(st.cycle_max_depth_nm, depth_nm(), s_.max_withdrawal_nm);
  }
  return (static_cast<double>(st.cycle - 1) + f) / static_cast<double>(s_.cycles);
}

// ------------------------------------------------------------------ outputs
void IndentSpot::write_outputs(const Provenance& prov, const SpotDescription& where) const {
  const SpotState& st = state_;
  OutputFile curve(out_dir_ / "load_curve.csv"), energy(out_dir_ / "energy.csv"), events(out_dir_ / "bond_events.csv"),
      snaps(out_dir_ / "snapshots.csv"), summary(out_dir_ / "summary.txt");
  const std::string head = prov.csv_header();
  curve.stream() << head << "# depth from first contact in cycle 1; load = z force on the indenter\n"
                 << "cycle,phase,time_ns,indenter_z_nm,depth_nm,load_nN\n";
  for (const auto& r : st.curve)
    curve.stream() << r.cycle << ',' << phase_name(r.phase) << ',' << r.time_ns << ',' << r.indenter_z_nm << ',' << r.depth_nm
                   << ',' << r.load_nN << '\n';
  energy.stream() << head << "# energy budget [aJ]; imbalance = kinetic + stored + dissipated - initial - input\ntime_ns";
  for (const auto& c : energy_terms)
    if (std::string(c.name) != "initial_content") energy.stream() << ',' << c.name;
  energy.stream() << ",imbalance\n";
  for (const auto& r : st.energy) {
    energy.stream() << r.time_ns;
    for (const auto& c : energy_terms)
      if (std::string(c.name) != "initial_content") energy.stream() << ',' << r.budget.*c.field;
    energy.stream() << ',' << r.budget.imbalance() << '\n';
  }
  events.stream() << head << "# id_j < 0: wall (-1 substrate, -2 top wall, -3 indenter); forces of the pair at the event\n"
                  << "cycle,step,time_ns,depth_nm,event,id_i,id_j,normal_force_nN,sliding_force_nN\n";
  for (const auto& r : st.events)
    events.stream() << r.cycle << ',' << r.event.step << ',' << r.event.time_ns << ',' << r.depth_nm << ','
                    << event_name(r.event.kind) << ',' << r.event.id_i << ',' << r.event.id_j << ','
                    << r.event.normal_force_nN << ',' << r.event.sliding_force_nN << '\n';
  snaps.stream() << head << "index,cycle,step,reason,trigger_value,time_ns,depth_nm,load_nN,files\n";
  for (const auto& r : st.snapshots) {
    snaps.stream() << r.index << ',' << r.cycle << ',' << r.step << ',' << reason_name(r.reason) << ',' << r.trigger_value
                   << ',' << r.time_ns << ',' << r.depth_nm << ',' << r.load_nN << ',';
    if (s_.write_dump) snaps.stream() << "snapshots/" << r.file_stem() << ".dump" << (s_.write_vtk ? " " : "");
    if (s_.write_vtk) snaps.stream() << "snapshots/" << r.file_stem() << ".vtk";
    snaps.stream() << '\n';
  }
  auto& sm = summary.stream();
  sm << head << prov.table_uncertainty << "particle: " << particle_id_ << "\ntargeting: " << targeting_name(where.targeting) << " (requested ("
     << where.requested_x_nm << ", " << where.requested_y_nm << ") nm, axis (" << where.axis_x_nm << ", " << where.axis_y_nm
     << ") nm, " << where.moves << " re-centring(s))\nfirst touched: " << where.first_touched_id
     << (where.first_touched_id == particle_id_ ? " (the target)" : " (not the target: the tip meets a flank first)")
     << "\nfootprint at cycle 1 maximum depth: ";
  if (where.footprint_at_max.empty()) sm << "only the target";
  for (std::size_t k = 0; k < where.footprint_at_max.size(); ++k) sm << (k ? " " : "FLAG: also ") << where.footprint_at_max[k];
  sm << "\nindenter_radius_nm: " << s_.radius_nm << "\nvelocity_m_per_s: " << s_.velocity_m_per_s
     << "\nmax_load_nN: " << s_.max_load_nN << "\n";
  for (std::size_t k = 0; k < st.cycles.size(); ++k) {
    sm << "cycle " << k + 1 << ": max depth " << st.cycles[k].max_depth_nm << " nm, max load " << st.cycles[k].max_load_nN
       << " nN, residual depth " << st.cycles[k].residual_depth_nm << " nm (load back to zero), "
       << (st.cycles[k].free_at_end ? "released at depth " : "withdrawal stopped at its limit at depth ")
       << st.cycles[k].release_depth_nm << " nm"
       << (st.cycles[k].free_at_end           ? std::string()
           : st.cycles[k].adhering_particles > 0 ? " with " + std::to_string(st.cycles[k].adhering_particles) +
                                                        " particle(s) still bonded to the indenter (picked up)"
                                                  : std::string(" with particles still in its van der Waals range"))
       << "; " << st.cycles[k].bonded_at_turn << " particle(s) bonded to the indenter at the maximum; indenter work "
       << st.cycles[k].indenter_work_aJ << " aJ, dissipated " << st.cycles[k].dissipated_aJ << " aJ";
    for (std::size_t d = 0; d < s_.measure_depths_nm.size(); ++d)
      sm << (d ? ", " : "; load at depth ") << s_.measure_depths_nm[d] << " nm: " << st.cycles[k].loads_at_depths_nN[d] << " nN";
    sm << "\n";
  }
  const EnergyBudget& b = e_.energy();
  sm << "energy [aJ]: input " << b.input() << ", dissipated " << b.dissipated() << " (sliding " << b.sliding_dissipated
     << ", rolling " << b.rolling_dissipated << ", twisting " << b.twisting_dissipated << ", hysteresis "
     << b.hysteresis_dissipated << ", damping " << b.contact_damping_dissipated + b.global_damping_dissipated
     << "), stored " << b.stored() << ", kinetic " << b.kinetic() << ", initial " << b.initial_content << ", imbalance "
     << b.imbalance() << "\n";

  h5::File file = h5::File::create((out_dir_ / "indent.h5").string());
  const h5::Group& root = file.root();
  root.write_attribute("format", std::string("madem-indent-results"));
  root.write_attribute("format_version", std::string("1.0"));
  prov.write(root);
  root.write_attribute("particle_id", std::int64_t(particle_id_));
  root.write_attribute("targeting", std::string(targeting_name(where.targeting)));
  root.write_attribute("requested_x_nm", where.requested_x_nm);
  root.write_attribute("requested_y_nm", where.requested_y_nm);
  root.write_attribute("first_touched_particle_id", std::int64_t(where.first_touched_id));
  root.write_attribute("recentrings", std::int64_t(where.moves));
  root.write_int_dataset("footprint_particles_at_max_depth", std::vector<std::int64_t>(where.footprint_at_max.begin(), where.footprint_at_max.end()), "1");
  root.write_dataset("measure_depths", s_.measure_depths_nm, "nm");
  root.write_attribute("indenter_radius_nm", s_.radius_nm);
  root.write_attribute("indenter_x_nm", e_.indenter()->center_nm.x());  // the indenter axis
  root.write_attribute("indenter_y_nm", e_.indenter()->center_nm.y());
  root.write_attribute("box_x_nm", e_.box().length_x_nm);
  root.write_attribute("box_y_nm", e_.box().length_y_nm);
  root.write_attribute("velocity_m_per_s", s_.velocity_m_per_s);
  root.write_attribute("max_load_nN", s_.max_load_nN);
  root.write_attribute("depth_definition", std::string("indenter displacement from its position at first contact in cycle 1"));
  root.write_attribute("phase_codes", std::string("0 loading, 1 holding, 2 unloading"));
  root.write_attribute("event_codes", std::string("0 formed, 1 broken, 2 sign_switch, 3 stick_to_slip, 4 slip_to_stick"));
  root.write_attribute("snapshot_reason_codes", std::string("0 time, 1 depth, 2 load, 3 maximum, 4 withdrawn"));
  const h5::Group lc = root.create_group("load_curve");
  for (std::int64_t c = 1; c <= static_cast<std::int64_t>(st.cycles.size()); ++c) {
    std::vector<CurveRow> rows;
    for (const auto& r : st.curve)
      if (r.cycle == c) rows.push_back(r);
    char name[32];
    std::snprintf(name, sizeof name, "cycle_%03lld", static_cast<long long>(c));
    write_curve(lc.create_group(name), rows);
  }
  write_energy(root.create_group("energy"), st.energy);
  write_events(root.create_group("bond_events"), st.events);
  write_snapshot_index(root.create_group("snapshots"), st.snapshots);
  write_cycles(root.create_group("cycles"), st.cycles);

  curve.commit();
  energy.commit();
  events.commit();
  snaps.commit();
  summary.commit();
  file.commit();
}

}  // namespace madem::dem::indent_detail

namespace madem::dem {

double withdrawal_fraction(double depth_at_turn_nm, double depth_nm, double limit_nm) {
  const double back = std::max(depth_at_turn_nm, 1e-9);  // the way back to first-contact height
  if (depth_nm >= 0.0) return 0.9 * std::clamp((back - depth_nm) / back, 0.0, 1.0);
  const double x = -depth_nm;  // stretch above first contact
  const double beyond = limit_nm > 0.0 ? std::min(x / limit_nm, 1.0) : x / (x + back);
  return std::min(0.9 + 0.1 * beyond, 0.999);
}

}  // namespace madem::dem
