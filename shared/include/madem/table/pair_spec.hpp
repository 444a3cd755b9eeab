#pragma once
// The parts every table specification shares (madem-table's analytic tables, fe_contact):
// the material map ('rigid' predefined, E = ∞) and, per pair, its name, two bodies and the
// log-spaced radius range. Problems are added to the document (file:line:col), not thrown.
#include <map>
#include <string>
#include <vector>

#include "madem/config/schema.hpp"
#include "madem/contact_theory/elastic_pair.hpp"

namespace madem::table {

using MaterialMap = std::map<std::string, contact_theory::ElasticMaterial>;

/// Schemas of a `materials` entry and of a pair's `radius_nm` range, and the pair keys
/// name/body1/body2/radius_nm that every specification's pair schema starts with.
const config::Schema& material_schema();
const config::Schema& radius_range_schema();
std::vector<config::Key> pair_body_keys();
inline std::vector<config::Key> with_keys(std::vector<config::Key> first, std::initializer_list<config::Key> more) {
  first.insert(first.end(), more);
  return first;
}

/// `materials` section: name → {youngs_modulus_GPa, poisson_ratio}, plus the predefined 'rigid'.
MaterialMap read_materials(config::Document& doc, const YAML::Node& materials);

struct PairBodies {
  std::string name;
  contact_theory::ElasticMaterial body1, body2;
  std::vector<double> radii_nm;  // radius_nm: {min, max, count}, log-spaced
};

/// One entry of `pairs`: name (non-empty, no '/'), body1/body2 (known materials, not both
/// rigid), radius_nm range (max > min).
PairBodies read_pair_bodies(config::Document& doc, const YAML::Node& pair, const MaterialMap& materials);

/// Every pair of the list `pairs` has its own name (a table holds one pair per name): an error
/// at each repeated name, naming the line of its first use.
void check_unique_pair_names(config::Document& doc, const YAML::Node& pairs);

}  // namespace madem::table
