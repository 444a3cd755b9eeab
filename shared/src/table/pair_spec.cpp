#include "madem/table/pair_spec.hpp"

#include <map>

#include <cmath>
#include <limits>

namespace madem::table {

const config::Schema& material_schema() {
  using namespace config;
  static const Schema s{"material",
                        {required_real("youngs_modulus_GPa", 0.0, 1e5, "Young's modulus E", true),
                         required_real("poisson_ratio", -1.0, 0.5, "Poisson's ratio ν", true)}};
  return s;
}

const config::Schema& radius_range_schema() {
  using namespace config;
  static const Schema s{"radius range",
                        {required_real("min", 0.0, 1e6, "smallest effective radius R* [nm]", true),
                         required_real("max", 0.0, 1e6, "largest effective radius R* [nm]", true),
                         required_integer("count", 2, 1000, "number of radii, log-spaced")}};
  return s;
}

std::vector<config::Key> pair_body_keys() {
  using namespace config;
  return {required_string("name", "pair name, e.g. particle-particle"),
          required_string("body1", "material name (key of 'materials')"),
          required_string("body2", "material name (key of 'materials'), or 'rigid'"),
          required_section("radius_nm", radius_range_schema(), "effective radii R* = R1R2/(R1+R2)")};
}

MaterialMap read_materials(config::Document& doc, const YAML::Node& node) {
  MaterialMap materials;
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string name = it->first.as<std::string>();
    if (name == "rigid") doc.add_error(it->first, config::ErrorCode::invalid_reference, "'rigid' is predefined");
    materials[name] = {name, config::real(it->second, "youngs_modulus_GPa"), config::real(it->second, "poisson_ratio")};
  }
  materials["rigid"] = {"rigid", std::numeric_limits<double>::infinity(), 0.0};
  return materials;
}

PairBodies read_pair_bodies(config::Document& doc, const YAML::Node& p, const MaterialMap& materials) {
  PairBodies b;
  b.name = config::string(p, "name");
  if (b.name.empty() || b.name.find('/') != std::string::npos)
    doc.add_error(p["name"], config::ErrorCode::wrong_type, "pair name must be non-empty and contain no '/'");
  for (auto [key, body] : {std::pair{"body1", &b.body1}, std::pair{"body2", &b.body2}}) {
    const auto m = materials.find(config::string(p, key));
    if (m == materials.end()) {
      std::string known;
      for (const auto& [n, mat] : materials) known += (known.empty() ? "" : ", ") + n;
      doc.add_error(p[key], config::ErrorCode::invalid_reference,
                    "unknown material '" + config::string(p, key) + "' (defined: " + known + ")");
    } else {
      *body = m->second;
    }
  }
  if (std::isinf(b.body1.youngs_modulus_GPa) && std::isinf(b.body2.youngs_modulus_GPa))
    doc.add_error(p["body2"], config::ErrorCode::invalid_reference, "both bodies rigid: no elastic contact");
  const YAML::Node& rr = p["radius_nm"];
  const double lo = config::real(rr, "min"), hi = config::real(rr, "max");
  const long n = config::integer(rr, "count");
  if (!(hi > lo)) doc.add_error(rr["max"], config::ErrorCode::out_of_range, "radius_nm.max must exceed radius_nm.min");
  for (long i = 0; i < n; ++i)
    b.radii_nm.push_back(lo * std::pow(hi / lo, static_cast<double>(i) / static_cast<double>(n - 1)));
  return b;
}

void check_unique_pair_names(config::Document& doc, const YAML::Node& pairs) {
  std::map<std::string, int> first_line;
  for (const YAML::Node& p : pairs) {
    const std::string name = config::string(p, "name");
    const auto [it, fresh] = first_line.emplace(name, p["name"].Mark().line + 1);
    if (!fresh)
      doc.add_error(p["name"], config::ErrorCode::duplicate_key,
                    "pair name '" + name + "' is used twice (first at line " + std::to_string(it->second) + ")");
  }
}

}  // namespace madem::table
