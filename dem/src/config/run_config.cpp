#include "madem/dem/config/run_config.hpp"

#include <filesystem>

#include "madem/error.hpp"
#include "madem/table/table_io.hpp"
#include "madem/units.hpp"

namespace madem::dem {
namespace {
using namespace madem::config;

const Schema& material_schema() {
  static const Schema s{"material",
                        {required_string("name", "material name"),
                         required_real("youngs_modulus_GPa", 0.0, 1e5, "Young's modulus E", true),
                         required_real("poisson_ratio", -1.0, 0.5, "Poisson's ratio", true)}};
  return s;
}

const Schema& contact_schema() {
  static const Schema s{
      "contact model",
      {required_choice("normal", normal_law_names(), "normal law (tabulated: from the table)"),
       optional_string("table_pair", "", "pair group in the table (default: the section name with '-')"),
       optional_real("work_of_adhesion_mJ_per_m2", 0.0, 0.0, 1e4, "w for analytic laws (dmt, jkr)"),
       optional_choice("sliding", "mindlin", sliding_law_names(), "sliding law"),
       optional_real("sliding_friction", 0.3, 0.0, 10.0, "μs"),
       optional_choice("rolling", "sds", rolling_law_names(),
                       "rolling law: sds (spring–dashpot–slider, LAMMPS `rolling sds`, Luding 2008 Granul. Matter "
                       "10:235; the default and its μr, k_roll are assumptions of this toolchain, not the paper's), "
                       "marshall (adhesive, Dominik & Tielens 1995 / Marshall 2009), none"),
       optional_real("rolling_friction", 0.05, 0.0, 10.0, "μr (sds: moment limit μr F_n0 R*; 0.05 assumed)"),
       optional_real("rolling_stiffness_nN_per_nm", 20.0, 0.0, 1e6, "k_roll (sds; 20 nN/nm assumed)"),
       optional_real("critical_rolling_displacement_nm", 0.3, 0.0, 100.0, "ξ_crit (marshall rolling)"),
       optional_choice("twisting", "marshall", twisting_law_names(),
                       "twisting law: marshall (Marshall 2009 J. Comput. Phys. 228:1541, as LAMMPS `twisting "
                       "marshall`; an assumption of this toolchain), none"),
       optional_real("twisting_friction", -1.0, -1.0, 10.0, "μt in nm (-1: (2/3) a μs)"),
       optional_real("normal_damping_per_ns_nm", 0.0, 0.0, 1e6, "η0 of F = −η0 m* a v_n (0: undamped)"),
       optional_real("tangential_damping_ratio", 0.0, 0.0, 10.0, "η_t/η_n"),
       optional_choice("slip_lever_arms", "contact_point", {"contact_point", "full_radius"},
                       "particle pairs: lever arms of the slip velocity v_t − (ℓi ωi + ℓj ωj) × n — contact_point "
                       "ℓ = R − δ/2, as the torques (work-consistent: the friction energy budget closes), or "
                       "full_radius ℓ = R, as LAMMPS pair granular (torques keep R − δ/2: not work-consistent, the "
                       "budget is off by ~δ/2R of the sliding work); walls (substrate, indenter) use R for both "
                       "in either case")}};
  return s;
}

const Schema& integration_schema() {
  static const Schema s{"integration",
                        {optional_real("time_step_ps", 1.0, 0.0, 1e3,
                                       "velocity Verlet step (a run whose time limit — indent.max_time_ns, prepare "
                                       "compaction + relaxation — needs more than 1e12 steps is refused)",
                                       true),
                         optional_real("skin_nm", 0.5, 0.0, 100.0, "Verlet skin", true),
                         optional_integer("threads", 0, 0, 1024, "OpenMP threads (0: OMP_NUM_THREADS)")}};
  return s;
}

const Schema& particles_schema() {
  static const Schema s{"particles",
                        {optional_real("density_kg_per_m3", 2200.0, 0.0, 1e5, "mass density", true),
                         optional_real("youngs_modulus_GPa", 72.0, 0.0, 1e5, "particle Young's modulus", true),
                         optional_real("poisson_ratio", 0.17, -1.0, 0.5, "particle Poisson's ratio", true)}};
  return s;
}

ContactModelSpec contact_spec(Document& doc, const YAML::Node& n, const std::string& section, const RunConfig& rc,
                              const contact_theory::ElasticMaterial& other) {
  ContactModelSpec s;
  s.normal.name = config::string(n, "normal");
  s.normal.effective_modulus_GPa = contact_theory::effective_modulus_GPa(rc.particle_material, other);
  s.normal.work_of_adhesion = config::real(n, "work_of_adhesion_mJ_per_m2") * units::mJ_per_m2;
  std::string pair = config::string(n, "table_pair");
  if (pair.empty()) {
    pair = section;
    for (auto& c : pair)
      if (c == '_') c = '-';
  }
  s.normal.table_pair = pair;
  if (s.normal.name == "tabulated") {
    if (!rc.table) {
      if (rc.table_file.empty())  // (a table that failed to load is reported once, at 'table')
        doc.add_error(n["normal"], ErrorCode::invalid_reference, "normal law 'tabulated' needs the top-level key 'table'");
    } else {
      try {
        (void)rc.table->pair(pair);
        s.normal.table = rc.table;
        const double w_table = rc.table->pair(pair).work_of_adhesion();
        s.normal.work_of_adhesion = w_table;
        const double e_table = rc.table->pair(pair).effective_modulus_GPa();
        if (std::fabs(e_table - s.normal.effective_modulus_GPa) > 1e-3 * e_table)
          doc.add_error(n["normal"], ErrorCode::invalid_reference,
                        "table pair '" + pair + "' has E* = " + std::to_string(e_table) +
                            " GPa but the materials here give " + std::to_string(s.normal.effective_modulus_GPa) + " GPa");
      } catch (const TableError& e) {
        doc.add_error(n["table_pair"].IsDefined() ? n["table_pair"] : n["normal"], ErrorCode::invalid_reference, e.what());
      }
    }
  } else if ((s.normal.name == "jkr" || s.normal.name == "dmt") && !(s.normal.work_of_adhesion > 0.0)) {
    doc.add_error(n["normal"], ErrorCode::missing_key, "normal law '" + s.normal.name + "' needs work_of_adhesion_mJ_per_m2 > 0");
  }
  s.sliding = config::string(n, "sliding");
  s.rolling = config::string(n, "rolling");
  if (s.rolling == "marshall" && !provides_adhesive_contact(s.normal))
    doc.add_error(n["rolling"], ErrorCode::invalid_reference,
                  "rolling law 'marshall' scales with the normal law's pull-off force and zero-load contact radius, "
                  "which normal law '" + s.normal.name + "' does not provide (k_R would be 0): use an adhesive normal "
                  "law (jkr, dmt, or an adhesive table with contact radii) or rolling: sds");
  s.twisting = config::string(n, "twisting");
  s.friction.sliding_friction = config::real(n, "sliding_friction");
  s.friction.rolling_friction = config::real(n, "rolling_friction");
  s.friction.rolling_stiffness_nN_per_nm = config::real(n, "rolling_stiffness_nN_per_nm");
  s.friction.critical_rolling_displacement_nm = config::real(n, "critical_rolling_displacement_nm");
  s.friction.twisting_friction = config::real(n, "twisting_friction");
  s.friction.tangential_damping_ratio = config::real(n, "tangential_damping_ratio");
  s.friction.shear_modulus_GPa = contact_theory::effective_shear_modulus_GPa(rc.particle_material, other);
  s.normal_damping_coefficient = config::real(n, "normal_damping_per_ns_nm");
  s.full_radius_slip = config::string(n, "slip_lever_arms") == "full_radius";
  return s;
}

}  // namespace

std::string resolve_config_path(const std::string& config_file, const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path p(path);
  return (p.is_relative() ? fs::path(config_file).parent_path() / p : p).lexically_normal().string();
}

std::string config_position(const RunConfig& rc, const YAML::Node& n) {
  const int line = n.IsDefined() ? n.Mark().line : -1;
  return line >= 0 ? rc.file + ":" + std::to_string(line + 1) + ":" + std::to_string(n.Mark().column + 1) : rc.file;
}

const config::Schema& run_schema(const std::string& protocol_key) {
  static std::map<std::string, Schema> cache;
  auto it = cache.find(protocol_key);
  if (it != cache.end()) return it->second;
  static const Schema contacts{"contacts",
                               {required_section("particle_particle", contact_schema(), "particle–particle contacts"),
                                required_section("particle_substrate", contact_schema(), "particle–substrate contacts"),
                                required_section("particle_indenter", contact_schema(), "particle–indenter contacts")}};
  Schema s{"DEM run",
           {required_integer("version", 1, 1, "input format version"),
            optional_string("table", "", "contact table (HDF5, tables/FORMAT.md), relative to this file"),
            optional_section("particles", particles_schema(), "particle material"),
            required_section("substrate", material_schema(), "substrate material (flat, rigid geometry)"),
            required_section("indenter", material_schema(), "indenter material"),
            required_section("contacts", contacts, "contact models per pair"),
            optional_section("integration", integration_schema(), "time integration")}};
  s.keys.push_back(required_section(protocol_key, protocol_schema(protocol_key), protocol_key + " protocol"));
  return cache.emplace(protocol_key, std::move(s)).first->second;
}

void override_protocol_key(RunConfig& rc, const std::string& protocol_key, const std::string& key, const std::string& value) {
  rc.root[protocol_key][key] = value;
  YAML::Emitter e;
  e << rc.root;
  rc.resolved_yaml = std::string(e.c_str()) + "\n";
}

RunConfig build_run_config(Document& doc, const std::string& protocol_key) {
  const YAML::Node& r = doc.root();
  RunConfig rc;
  rc.file = doc.file();
  rc.root = r;
  rc.resolved_yaml = doc.resolved_yaml();
  const YAML::Node& t = r["table"];
  if (!doc.schema_valid()) {
    // the tree may hold wrong types: check only the files it names (table here, the protocol's
    // in check_named_files), so that their problems are reported with the schema's
    if (t.IsDefined() && t.IsScalar() && !t.Scalar().empty()) {
      try {
        (void)table::read_table(resolve_config_path(doc.file(), t.Scalar()));
      } catch (const TableError& e) {
        doc.add_error(t, ErrorCode::invalid_reference, e.what());
      }
    }
    return rc;
  }
  const YAML::Node& p = r["particles"];
  rc.particle_material = {"particle", config::real(p, "youngs_modulus_GPa"), config::real(p, "poisson_ratio")};
  rc.particle_density = config::real(p, "density_kg_per_m3") * units::kg_per_m3;
  auto material = [&](const YAML::Node& n) {
    return contact_theory::ElasticMaterial{config::string(n, "name"), config::real(n, "youngs_modulus_GPa"),
                                           config::real(n, "poisson_ratio")};
  };
  rc.substrate_material = material(r["substrate"]);
  rc.indenter_material = material(r["indenter"]);
  const std::string table = config::string(r, "table");
  if (!table.empty()) {
    rc.table_file = resolve_config_path(doc.file(), table);
    try {
      rc.table = std::make_shared<const table::TableInterpolator>(table::read_table(rc.table_file), rc.table_file);
    } catch (const TableError& e) {
      doc.add_error(t, ErrorCode::invalid_reference, e.what());
    }
  }
  const YAML::Node& c = r["contacts"];
  rc.particle_particle = contact_spec(doc, c["particle_particle"], "particle_particle", rc, rc.particle_material);
  rc.particle_substrate = contact_spec(doc, c["particle_substrate"], "particle_substrate", rc, rc.substrate_material);
  rc.particle_indenter = contact_spec(doc, c["particle_indenter"], "particle_indenter", rc, rc.indenter_material);
  const YAML::Node& in = r["integration"];
  rc.engine.time_step_ns = config::real(in, "time_step_ps") * units::ps;
  rc.engine.skin_nm = config::real(in, "skin_nm");
  rc.threads = static_cast<int>(config::integer(in, "threads"));
  (void)protocol_key;
  return rc;
}

RunConfig load_run_config(const std::string& path, const std::string& protocol_key) {
  Document doc = Document::load_file(path, run_schema(protocol_key));
  RunConfig rc = build_run_config(doc, protocol_key);
  doc.throw_if_any();
  return rc;
}

}  // namespace madem::dem
