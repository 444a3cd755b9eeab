#include "madem/table/table_io.hpp"

#include <chrono>
#include <cstdlib>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <sstream>

#include "madem/error.hpp"
#include "madem/hdf5/h5.hpp"
#include "madem/units.hpp"

#ifndef MADEM_VERSION_STRING
#define MADEM_VERSION_STRING "unknown"
#endif
#if __has_include("madem_git_commit.h")
#include "madem_git_commit.h"  // generated at build time (cmake/MademGitCommit.cmake)
#endif
#ifndef MADEM_GIT_COMMIT_STRING
#define MADEM_GIT_COMMIT_STRING "unknown"
#endif

namespace madem::table {
namespace {
namespace u = madem::units;

std::string radius_group_name(std::size_t i) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "radius_%03zu", i);
  return buf;
}

void write_material(const h5::Group& g, const char* prefix, const contact_theory::ElasticMaterial& m) {
  const std::string p = prefix;
  g.write_attribute(p + "_material", m.name);
  g.write_attribute(p + "_youngs_modulus_GPa", m.youngs_modulus_GPa);
  g.write_attribute(p + "_poisson_ratio", m.poisson_ratio);
}
contact_theory::ElasticMaterial read_material(const h5::Group& g, const char* prefix) {
  const std::string p = prefix;
  return {g.read_string_attribute(p + "_material"), g.read_double_attribute(p + "_youngs_modulus_GPa"),
          g.read_double_attribute(p + "_poisson_ratio")};
}

void write_branch(const h5::Group& parent, Branch b, const BranchCurve& c, const std::vector<double>* force_error) {
  const h5::Group g = parent.create_group(branch_name(b));
  g.write_dataset("approach", c.approach_nm, u::length_unit);
  g.write_dataset("force", c.force_nN, u::force_unit);
  g.write_dataset("energy", c.energy_aJ, u::energy_unit);
  if (c.has_contact_radius()) g.write_dataset("contact_radius", c.contact_radius_nm, u::length_unit);
  if (force_error) g.write_dataset("force_error", *force_error, u::force_unit);
}
// The optional mesh error of a branch (format 1.1): empty if absent; its length is checked by validate().
std::vector<double> read_branch_force_error(const h5::Group& parent, Branch b) {
  const h5::Group g = parent.open_group(branch_name(b));
  return g.has_child("force_error") ? g.read_dataset("force_error", u::force_unit) : std::vector<double>{};
}
BranchCurve read_branch(const h5::Group& parent, Branch b) {
  const h5::Group g = parent.open_group(branch_name(b));
  BranchCurve c;
  c.approach_nm = g.read_dataset("approach", u::length_unit);
  c.force_nN = g.read_dataset("force", u::force_unit);
  c.energy_aJ = g.read_dataset("energy", u::energy_unit);
  if (g.has_child("contact_radius")) c.contact_radius_nm = g.read_dataset("contact_radius", u::length_unit);
  const std::size_t n = c.approach_nm.size();
  if (c.force_nN.size() != n || c.energy_aJ.size() != n || (c.has_contact_radius() && c.contact_radius_nm.size() != n))
    g.fail(g.path(), "datasets approach/force/energy/contact_radius differ in length");
  return c;
}

// Per-radius scalars are stored as 1-D datasets over the radius axis.
template <class Get>
std::vector<double> column(const PairTable& p, Get get) {
  std::vector<double> v;
  for (const auto& r : p.radii) v.push_back(get(r));
  return v;
}

void write_jumps(const h5::Group& g, const char* prefix, const PairTable& p, JumpPoint RadiusCurves::*member) {
  const std::string s = prefix;
  g.write_dataset(s + "_present", column(p, [&](const RadiusCurves& r) { return (r.*member).present ? 1.0 : 0.0; }), u::dimensionless_unit);
  g.write_dataset(s + "_approach", column(p, [&](const RadiusCurves& r) { return (r.*member).approach_nm; }), u::length_unit);
  g.write_dataset(s + "_force_before", column(p, [&](const RadiusCurves& r) { return (r.*member).force_before_nN; }), u::force_unit);
  g.write_dataset(s + "_force_after", column(p, [&](const RadiusCurves& r) { return (r.*member).force_after_nN; }), u::force_unit);
  g.write_dataset(s + "_energy_before", column(p, [&](const RadiusCurves& r) { return (r.*member).energy_before_aJ; }), u::energy_unit);
  g.write_dataset(s + "_energy_after", column(p, [&](const RadiusCurves& r) { return (r.*member).energy_after_aJ; }), u::energy_unit);
}

void read_jumps(const h5::Group& g, const char* prefix, PairTable& p, JumpPoint RadiusCurves::*member) {
  const std::string s = prefix;
  const std::size_t n = p.radii.size();
  auto get = [&](const std::string& name, const char* unit) {
    auto v = g.read_dataset(name, unit);
    if (v.size() != n) g.fail(g.child_path(name), "length differs from the radius axis");
    return v;
  };
  const auto present = get(s + "_present", u::dimensionless_unit);
  const auto d = get(s + "_approach", u::length_unit);
  const auto fb = get(s + "_force_before", u::force_unit);
  const auto fa = get(s + "_force_after", u::force_unit);
  const auto eb = get(s + "_energy_before", u::energy_unit);
  const auto ea = get(s + "_energy_after", u::energy_unit);
  for (std::size_t i = 0; i < n; ++i) {
    if (present[i] != 0.0 && present[i] != 1.0)
      g.fail(g.child_path(s + "_present"), "radius " + std::to_string(i) + ": a flag must be 0 or 1, not " + std::to_string(present[i]));
    p.radii[i].*member = JumpPoint{present[i] != 0.0, d[i], fb[i], fa[i], eb[i], ea[i]};
  }
}

// Optional per-radius mesh error scalars (format 1.1), over the radius axis: all or none.
struct MeshErrorColumn {
  const char* name;
  const char* unit;
  double MeshError::*field;
};
const MeshErrorColumn mesh_error_columns[] = {
    {"mesh_error_jump_in_approach", u::length_unit, &MeshError::jump_in_approach_nm},
    {"mesh_error_pull_off_approach", u::length_unit, &MeshError::pull_off_approach_nm},
    {"mesh_error_pull_off_force", u::force_unit, &MeshError::pull_off_force_nN},
    {"mesh_error_force_relative", u::dimensionless_unit, &MeshError::max_relative_force}};

// The node check (format 1.1): group node_check, one row per radius interval.
struct NodeCheckColumn {
  const char* name;
  const char* unit;
  double NodeCheck::*field;
};
const NodeCheckColumn node_check_columns[] = {{"radius_low", u::length_unit, &NodeCheck::radius_low_nm},
                                              {"radius_high", u::length_unit, &NodeCheck::radius_high_nm},
                                              {"radius_midpoint", u::length_unit, &NodeCheck::radius_mid_nm},
                                              {"force_error", u::dimensionless_unit, &NodeCheck::force_error},
                                              {"force_error_approach", u::length_unit, &NodeCheck::force_error_approach_nm},
                                              {"jump_in_error", u::length_unit, &NodeCheck::jump_in_error_nm},
                                              {"pull_off_error", u::length_unit, &NodeCheck::pull_off_error_nm}};

// (write_table validates first: a pair's radii have a mesh error estimate all or none)
void write_error_estimates(const h5::Group& g, const PairTable& p) {
  if (p.radii.front().mesh_error.present) {
    g.write_attribute("mesh_error_method", p.mesh_error_method);
    for (const auto& c : mesh_error_columns)
      g.write_dataset(c.name, column(p, [&](const RadiusCurves& r) { return r.mesh_error.*c.field; }), c.unit);
  }
  if (p.node_checks.empty()) return;
  const h5::Group nc = g.create_group("node_check");
  nc.write_attribute("force_tolerance", p.node_force_tolerance);
  nc.write_attribute("jump_tolerance_nm", p.node_jump_tolerance_nm);
  for (const auto& c : node_check_columns) {
    std::vector<double> v;
    for (const NodeCheck& k : p.node_checks) v.push_back(k.*c.field);
    nc.write_dataset(c.name, v, c.unit);
  }
  std::vector<double> passed;
  for (const NodeCheck& k : p.node_checks) passed.push_back(k.passed ? 1.0 : 0.0);
  nc.write_dataset("passed", passed, u::dimensionless_unit);
}

void read_error_estimates(const h5::Group& g, PairTable& p) {
  const std::size_t n = p.radii.size();
  if (g.has_child(mesh_error_columns[0].name)) {
    p.mesh_error_method = g.read_string_attribute("mesh_error_method");
    for (const auto& c : mesh_error_columns) {
      const auto v = g.read_dataset(c.name, c.unit);
      if (v.size() != n) g.fail(g.child_path(c.name), "length differs from the radius axis");
      for (std::size_t i = 0; i < n; ++i) p.radii[i].mesh_error.*c.field = v[i];
    }
    for (std::size_t i = 0; i < n; ++i) {
      const h5::Group rg = g.open_group(radius_group_name(i));
      MeshError& m = p.radii[i].mesh_error;
      m.present = true;
      m.loading_force_nN = read_branch_force_error(rg, Branch::loading);
      m.retraction_force_nN = read_branch_force_error(rg, Branch::retraction);
    }
  }
  if (!g.has_child("node_check")) return;
  const h5::Group nc = g.open_group("node_check");
  p.node_force_tolerance = nc.read_double_attribute("force_tolerance");
  p.node_jump_tolerance_nm = nc.read_double_attribute("jump_tolerance_nm");
  const std::size_t m = n > 0 ? n - 1 : 0;
  p.node_checks.assign(m, NodeCheck{});
  auto get = [&](const char* name, const char* unit) {
    auto v = nc.read_dataset(name, unit);
    if (v.size() != m) nc.fail(nc.child_path(name), "length differs from the number of radius intervals (" + std::to_string(m) + ")");
    return v;
  };
  for (const auto& c : node_check_columns) {
    const auto v = get(c.name, c.unit);
    for (std::size_t i = 0; i < m; ++i) p.node_checks[i].*c.field = v[i];
  }
  const auto passed = get("passed", u::dimensionless_unit);
  for (std::size_t i = 0; i < m; ++i) {
    if (passed[i] != 0.0 && passed[i] != 1.0)
      nc.fail(nc.child_path("passed"), "interval " + std::to_string(i) + ": a flag must be 0 or 1");
    p.node_checks[i].passed = passed[i] != 0.0;
  }
}

}  // namespace

std::string current_utc_iso8601() {
  // SOURCE_DATE_EPOCH (reproducible-builds.org), when set to whole seconds, stands for "now":
  // the same inputs then give the same bits, creation time included
  std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  if (const char* epoch = std::getenv("SOURCE_DATE_EPOCH"); epoch && *epoch) {
    char* end = nullptr;
    const long long v = std::strtoll(epoch, &end, 10);
    if (*end == '\0' && v >= 0) t = static_cast<std::time_t>(v);
  }
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}
std::string madem_version() { return MADEM_VERSION_STRING; }
std::string madem_git_commit() { return MADEM_GIT_COMMIT_STRING; }

void write_table(const ContactTable& t, const std::string& path) {
  validate(t, path);
  h5::File file = h5::File::create(path);
  const h5::Group& root = file.root();
  root.write_attribute("format", std::string("madem-contact-table"));
  root.write_attribute("format_version", std::to_string(t.format_version_major) + "." + std::to_string(t.format_version_minor));
  root.write_attribute("creator", t.provenance.creator);
  root.write_attribute("creator_version", t.provenance.creator_version);
  root.write_attribute("git_commit", t.provenance.git_commit);
  root.write_attribute("created_utc", t.provenance.created_utc);
  root.write_attribute("source", t.provenance.source);
  root.write_attribute("input_config", t.provenance.input_config);
  root.write_attribute("description", t.provenance.description);
  root.write_attribute("unit_system", std::string("nm, ns, fg; force nN, energy aJ, stress GPa, surface energy J m-2"));
  const h5::Group pairs = root.create_group("pairs");
  for (const auto& p : t.pairs) {
    const h5::Group g = pairs.create_group(p.name);
    write_material(g, "body1", p.body1);
    write_material(g, "body2", p.body2);
    g.write_attribute("effective_modulus_GPa", p.effective_modulus_GPa);
    g.write_attribute("work_of_adhesion_J_per_m2", p.work_of_adhesion);
    g.write_attribute("lj_equilibrium_gap_nm", p.equilibrium_gap_nm);
    g.write_attribute("lj_r0_nm", p.lj_r0_nm);
    g.write_attribute("lj_epsilon_beta1_beta2_aJ_per_nm6", p.lj_energy_density);
    g.write_attribute("normal_model", p.normal_model);
    g.write_attribute("mesh_info", p.mesh_info);
    g.write_attribute("n_radii", static_cast<std::int64_t>(p.radii.size()));
    g.write_dataset("radius", column(p, [](const RadiusCurves& r) { return r.radius_nm; }), u::length_unit);
    g.write_dataset("tabor_parameter", column(p, [](const RadiusCurves& r) { return r.tabor_parameter; }), u::dimensionless_unit);
    g.write_dataset("maugis_parameter", column(p, [](const RadiusCurves& r) { return r.maugis_parameter; }), u::dimensionless_unit);
    write_jumps(g, "jump_in", p, &RadiusCurves::jump_in);
    write_jumps(g, "pull_off", p, &RadiusCurves::pull_off);
    for (std::size_t i = 0; i < p.radii.size(); ++i) {
      const auto& r = p.radii[i];
      const h5::Group rg = g.create_group(radius_group_name(i));
      rg.write_attribute("radius_nm", r.radius_nm);
      rg.write_attribute("convergence_info", r.convergence_info);
      const bool m = r.mesh_error.present;  // (all radii or none: validated)
      write_branch(rg, Branch::loading, r.loading, m ? &r.mesh_error.loading_force_nN : nullptr);
      write_branch(rg, Branch::retraction, r.retraction, m ? &r.mesh_error.retraction_force_nN : nullptr);
    }
    write_error_estimates(g, p);
  }
  file.commit();
}

ContactTable read_table(const std::string& path) {
  h5::File file = h5::File::open_read_only(path);
  const h5::Group& root = file.root();
  ContactTable t;
  if (!root.has_attribute("format") || root.read_string_attribute("format") != "madem-contact-table")
    root.fail("/", "not a MADEM contact table (attribute 'format' missing or different)");
  const std::string version = root.read_string_attribute("format_version");
  int major = -1, minor = -1;
  if (std::sscanf(version.c_str(), "%d.%d", &major, &minor) != 2)
    root.fail("/", "malformed format_version '" + version + "'");
  if (major != format_major)
    root.fail("/", "unsupported format_version " + version + " (this reader supports " +
                       std::to_string(format_major) + ".x)");
  t.format_version_major = major;
  t.format_version_minor = minor;
  auto& pv = t.provenance;
  pv.creator = root.read_string_attribute("creator");
  pv.creator_version = root.read_string_attribute("creator_version");
  pv.git_commit = root.read_string_attribute("git_commit");
  pv.created_utc = root.read_string_attribute("created_utc");
  pv.source = root.read_string_attribute("source");
  pv.input_config = root.read_string_attribute("input_config");
  pv.description = root.read_string_attribute("description");
  const h5::Group pairs = root.open_group("pairs");
  for (const auto& name : pairs.child_names()) {
    const h5::Group g = pairs.open_group(name);
    PairTable p;
    p.name = name;
    p.body1 = read_material(g, "body1");
    p.body2 = read_material(g, "body2");
    p.effective_modulus_GPa = g.read_double_attribute("effective_modulus_GPa");
    p.work_of_adhesion = g.read_double_attribute("work_of_adhesion_J_per_m2");
    p.equilibrium_gap_nm = g.read_double_attribute("lj_equilibrium_gap_nm");
    p.lj_r0_nm = g.read_double_attribute("lj_r0_nm");
    p.lj_energy_density = g.read_double_attribute("lj_epsilon_beta1_beta2_aJ_per_nm6");
    p.normal_model = g.read_string_attribute("normal_model");
    p.mesh_info = g.read_string_attribute("mesh_info");
    const auto radius = g.read_dataset("radius", u::length_unit);
    const auto n_radii = g.read_int_attribute("n_radii");
    if (n_radii < 0 || static_cast<std::size_t>(n_radii) != radius.size())
      g.fail(g.child_path("radius"), "length differs from attribute n_radii");
    const auto tabor = g.read_dataset("tabor_parameter", u::dimensionless_unit);
    const auto maugis = g.read_dataset("maugis_parameter", u::dimensionless_unit);
    if (tabor.size() != radius.size() || maugis.size() != radius.size())
      g.fail(g.path(), "tabor_parameter/maugis_parameter length differs from the radius axis");
    p.radii.resize(radius.size());
    for (std::size_t i = 0; i < radius.size(); ++i) {
      auto& r = p.radii[i];
      r.radius_nm = radius[i];
      r.tabor_parameter = tabor[i];
      r.maugis_parameter = maugis[i];
      const h5::Group rg = g.open_group(radius_group_name(i));
      if (rg.read_double_attribute("radius_nm") != r.radius_nm)
        rg.fail(rg.path(), "attribute radius_nm does not match the radius axis");
      r.convergence_info = rg.read_string_attribute("convergence_info");
      r.loading = read_branch(rg, Branch::loading);
      r.retraction = read_branch(rg, Branch::retraction);
    }
    read_jumps(g, "jump_in", p, &RadiusCurves::jump_in);
    read_jumps(g, "pull_off", p, &RadiusCurves::pull_off);
    read_error_estimates(g, p);
    t.pairs.push_back(std::move(p));
  }
  validate(t, path);
  return t;
}

}  // namespace madem::table
