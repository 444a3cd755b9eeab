#pragma once
// The one registry of named factories (normal, sliding, rolling and twisting laws in dem/, the
// FE sphere's elastic laws and linear solvers in fe_contact/): a new law is a class and one
// line here-style {"name", factory}. Names keep their registration order (help texts, errors).
#include <string>
#include <utility>
#include <vector>

#include "madem/error.hpp"

namespace madem {

template <class Factory>
class NamedRegistry {
 public:
  /// `kind` names the entries in messages, e.g. "normal law", "linear solver".
  NamedRegistry(std::string kind, std::vector<std::pair<std::string, Factory>> entries)
      : kind_(std::move(kind)), entries_(std::move(entries)) {}

  /// The factory of `name`, or nullptr.
  const Factory* find(const std::string& name) const {
    for (const auto& e : entries_)
      if (e.first == name) return &e.second;
    return nullptr;
  }
  /// The factory of `name`; an unknown name throws Error "unknown <kind> '<name>' (known: a, b)".
  const Factory& at(const std::string& name) const {
    if (const Factory* f = find(name)) return *f;
    throw Error("unknown " + kind_ + " '" + name + "' (known: " + known() + ")");
  }
  std::vector<std::string> names() const {
    std::vector<std::string> n;
    for (const auto& e : entries_) n.push_back(e.first);
    return n;
  }
  std::string known() const {
    std::string k;
    for (const auto& e : entries_) k += (k.empty() ? "" : ", ") + e.first;
    return k;
  }

 private:
  std::string kind_;
  std::vector<std::pair<std::string, Factory>> entries_;
};

}  // namespace madem
