#pragma once
// A registry of named factories (linear solvers, elastic laws): the names in registration
// order, and the factory of a name (nullptr if unknown; the caller words the error).
#include <string>
#include <utility>
#include <vector>

namespace madem::fe {

template <class Factory>
using NamedRegistry = std::vector<std::pair<std::string, Factory>>;

template <class Factory>
std::vector<std::string> registry_names(const NamedRegistry<Factory>& registry) {
  std::vector<std::string> names;
  for (const auto& entry : registry) names.push_back(entry.first);
  return names;
}

template <class Factory>
const Factory* registry_find(const NamedRegistry<Factory>& registry, const std::string& name) {
  for (const auto& entry : registry)
    if (entry.first == name) return &entry.second;
  return nullptr;
}

}  // namespace madem::fe
