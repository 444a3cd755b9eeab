#pragma once
// YAML configuration of a DEM run (schema in run_config.cpp; every key carries its unit).
// Sections: version, table, particles, substrate, indenter, contacts.{particle_particle,
// particle_substrate, particle_indenter}, integration, and one protocol section
// (prepare | indent | export) read by the protocol itself.
#include <memory>
#include <string>

#include "madem/config/schema.hpp"
#include "madem/dem/contact/contact_model.hpp"
#include "madem/dem/engine.hpp"
#include "madem/table/interpolator.hpp"

namespace madem::dem {

struct RunConfig {
  std::string file;                  // the YAML file
  std::string resolved_yaml;         // with defaults filled in (provenance)
  std::string table_file;
  std::shared_ptr<const table::TableInterpolator> table;
  contact_theory::ElasticMaterial particle_material, substrate_material, indenter_material;
  double particle_density = 0.0;     // fg/nm³
  ContactModelSpec particle_particle, particle_substrate, particle_indenter;
  EngineSettings engine;
  int threads = 0;                   // 0: OpenMP default
  YAML::Node root;                   // validated tree, for protocol sections
};

/// A path from a configuration file: relative paths are relative to that file's directory.
std::string resolve_config_path(const std::string& config_file, const std::string& path);

/// "file:line:column" of a node of the configuration (just "file" for a default, which has no
/// position of its own): the prefix of every message about a key.
std::string config_position(const RunConfig& rc, const YAML::Node& n);

/// Schema of one protocol section (registry in protocols/protocol_schemas.cpp).
const config::Schema& protocol_schema(const std::string& protocol_key);

/// The schema, with `protocol_key` ("prepare", "indent", "export") as the one protocol section.
const config::Schema& run_schema(const std::string& protocol_key);

/// Sets `protocol_key.key` to `value` (a command-line override such as `-o`) and rewrites the
/// resolved configuration, so the provenance of every output records what was run.
void override_protocol_key(RunConfig& rc, const std::string& protocol_key, const std::string& key, const std::string& value);

/// Builds a run from a loaded document (schema, table file, cross-references, contact models),
/// adding every problem to `doc` rather than throwing. A document whose schema check failed
/// gives an incomplete RunConfig (only its file, root and named files checked).
RunConfig build_run_config(config::Document& doc, const std::string& protocol_key);

/// Loads, validates (schema, cross-references, table file) and builds the contact models.
/// Throws config::ConfigError / TableError with file and line. (The programs use
/// validate_run() in protocols.hpp, which adds the protocol's own checks to the same pass.)
RunConfig load_run_config(const std::string& path, const std::string& protocol_key);

}  // namespace madem::dem
