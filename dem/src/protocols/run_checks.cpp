#include "run_checks.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <utility>

#include "madem/contact_theory/elastic_pair.hpp"
#include "madem/error.hpp"

namespace madem::dem {
namespace checks {

bool attempt(config::Document& doc, const std::function<void()>& f) {
  try {
    f();
    return true;
  } catch (const config::ConfigError& e) {
    for (const auto& d : e.diagnostics()) doc.add_problem(d.code, d.format());
  } catch (const Error& e) {
    doc.add_problem(config::ErrorCode::invalid_reference, e.what());
  }
  return false;
}

PackingFile read_packing_at(const RunConfig& rc, const char* section, const char* key, const std::string& path) {
  try {
    return read_packing(path, rc.particle_density > 0.0 ? rc.particle_density : 1.0);
  } catch (const Error& e) {
    throw Error(config_position(rc, rc.root[section][key]) + ": " + section + "." + key + ": " + e.what());
  }
}

namespace {
// The table pair of a tabulated normal law; nullptr for an analytic law (or a table that failed
// to load, reported on its own).
const table::PairInterpolator* table_pair_of(const ContactModelSpec& spec) {
  if (spec.normal.name != "tabulated" || !spec.normal.table) return nullptr;
  return &spec.normal.table->pair(spec.normal.table_pair);
}
}  // namespace

bool law_covers(const ContactModelSpec& spec, double lo_nm, double hi_nm) {
  const table::PairInterpolator* pair = table_pair_of(spec);
  return !pair || (lo_nm >= pair->min_radius_nm() * (1.0 - 1e-9) && hi_nm <= pair->max_radius_nm() * (1.0 + 1e-9));
}

namespace {
// The effective radii a run meets per contact section (pairs: R/2 … R; substrate: R; indenter:
// R·Ri/(R+Ri), only with an indenter radius > 0) for particle radii in [r_min, r_max].
struct Need {
  const ContactModelSpec* spec;
  const char* section;
  double lo, hi;
  bool indenter;
};
std::vector<Need> needs_of(const RunConfig& rc, double r_min, double r_max, double r_indenter) {
  std::vector<Need> needs{{&rc.particle_particle, "particle_particle", 0.5 * r_min, 0.5 * r_max, false},
                          {&rc.particle_substrate, "particle_substrate", r_min, r_max, false}};
  if (r_indenter > 0.0)
    needs.push_back({&rc.particle_indenter, "particle_indenter", contact_theory::effective_radius_nm(r_min, r_indenter),
                     contact_theory::effective_radius_nm(r_max, r_indenter), true});
  return needs;
}
}  // namespace

std::string stated_uncertainty(const ContactModelSpec& spec, double lo_nm, double hi_nm) {
  const table::PairInterpolator* pair = table_pair_of(spec);
  if (!pair) return "";
  const table::StatedUncertainty u = pair->stated_uncertainty(lo_nm, hi_nm);
  if (!u.has_mesh_error && !u.has_node_check) return "not stated (the table has no error estimates)";
  char mesh[160] = "mesh error not stated", node[320] = "; interpolation between radii not stated";
  if (u.has_mesh_error)
    std::snprintf(mesh, sizeof mesh, "mesh <= %.2g of max(piwR*,|F|), jump points <= %.1e nm", u.mesh_force, u.mesh_jump_nm);
  if (u.has_node_check)
    std::snprintf(node, sizeof node,
                  "; between radii <= %.2g of max(piwR*,|F|), jump points <= %.2g nm (%zu of %zu intervals within %g, %g nm%s)",
                  u.interpolation_force, u.interpolation_jump_nm, u.intervals - u.intervals_failed, u.intervals,
                  u.force_tolerance, u.jump_tolerance_nm, u.intervals_failed ? ": FLAG" : "");
  return std::string(mesh) + node;
}

std::string table_uncertainty(const RunConfig& rc, double r_min, double r_max, double r_indenter) {
  std::string out;
  for (const Need& n : needs_of(rc, r_min, r_max, r_indenter)) {
    const std::string text = stated_uncertainty(*n.spec, n.lo, n.hi);
    if (text.empty()) continue;
    char head[256];
    std::snprintf(head, sizeof head, "table uncertainty, contacts.%s (pair '%s', R* %.4g-%.4g nm): ", n.section,
                  n.spec->normal.table_pair.c_str(), n.lo, n.hi);
    out += head + text + "\n";
  }
  return out;
}

void table_covers(const RunConfig& rc, config::Document& doc, double r_min, double r_max, double r_indenter,
                  const std::string& indenter_where) {
  for (const Need& n : needs_of(rc, r_min, r_max, r_indenter)) {
    if (law_covers(*n.spec, n.lo, n.hi)) continue;
    const auto& pair = n.spec->normal.table->pair(n.spec->normal.table_pair);
    char m[512], ind[64];
    std::snprintf(ind, sizeof ind, ", indenter radius %g nm", r_indenter);
    std::snprintf(m, sizeof m,
                  "contacts.%s: this run needs effective radii %.4g–%.4g nm (particle radii %.4g–%.4g nm%s), but table "
                  "pair '%s' covers %.4g–%.4g nm",
                  n.section, n.lo, n.hi, r_min, r_max,
                  n.indenter ? ind : "",
                  n.spec->normal.table_pair.c_str(), pair.min_radius_nm(), pair.max_radius_nm());
    const YAML::Node& node = rc.root["contacts"][n.section]["normal"];
    doc.add_problem(config::ErrorCode::out_of_range,
                    (n.indenter ? indenter_where : config_position(rc, node)) + ": " + m);
  }
}

void output_usable(const RunConfig& rc, config::Document& doc, const char* section, const char* key, const std::string& path,
                   bool directory, io::Reuse reuse) {
  for (const std::string& why : io::output_problems(path, directory, reuse))
    doc.add_problem(config::ErrorCode::io, config_position(rc, rc.root[section][key]) + ": " + section + "." + key + ": " + why);
}

}  // namespace checks

RunConfig validate_run(const Protocol& p, const std::string& config_path, const std::string& output_override,
                       const ProtocolOptions& opt) {
  config::Document doc = config::Document::load_file(config_path, run_schema(p.name), /*collect=*/true);
  RunConfig rc = build_run_config(doc, p.name);
  const YAML::Node section = std::as_const(rc.root)[p.name];
  if (!output_override.empty() && section.IsDefined() && section.IsMap())  // (else the schema has said why)
    override_protocol_key(rc, p.name, p.output_key, std::filesystem::absolute(output_override).string());
  if (opt.restart && opt.overwrite) doc.add_problem(config::ErrorCode::invalid_reference, "--restart and --overwrite exclude each other");
  if (doc.schema_valid()) {
    checks::attempt(doc, [&] { p.check(rc, opt, doc); });
  } else {
    // the schema failed: still report the files the protocol section names
    const YAML::Node sec = std::as_const(rc.root)[p.name];
    if (sec.IsDefined() && sec.IsMap() && sec["packing"].IsDefined() && sec["packing"].IsScalar() &&
        !sec["packing"].Scalar().empty())
      checks::attempt(doc, [&] {
        (void)checks::read_packing_at(rc, p.name, "packing", resolve_config_path(rc.file, sec["packing"].Scalar()));
      });
    const YAML::Node out = sec.IsDefined() && sec.IsMap() ? sec[p.output_key] : YAML::Node();
    if (out.IsDefined() && out.IsScalar() && !out.Scalar().empty())
      checks::output_usable(rc, doc, p.name, p.output_key, resolve_config_path(rc.file, out.Scalar()),
                            std::string(p.output_key) == "output_dir", opt.reuse());
  }
  doc.throw_if_any();
  return rc;
}

}  // namespace madem::dem
