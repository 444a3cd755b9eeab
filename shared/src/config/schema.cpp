#include "madem/config/schema.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

namespace madem::config {

const char* error_code_name(ErrorCode c) {
  switch (c) {
    case ErrorCode::syntax: return "syntax";
    case ErrorCode::unknown_key: return "unknown_key";
    case ErrorCode::missing_key: return "missing_key";
    case ErrorCode::duplicate_key: return "duplicate_key";
    case ErrorCode::wrong_type: return "wrong_type";
    case ErrorCode::out_of_range: return "out_of_range";
    case ErrorCode::invalid_choice: return "invalid_choice";
    case ErrorCode::unsupported_version: return "unsupported_version";
    case ErrorCode::invalid_reference: return "invalid_reference";
    case ErrorCode::io: return "io";
  }
  return "unknown";
}

std::string Diagnostic::format() const {
  if (file.empty()) return message;
  std::ostringstream o;
  o << file;
  if (line > 0) o << ":" << line << ":" << column;
  o << ": error: " << message << " [" << error_code_name(code) << "]";
  return o.str();
}

namespace {
std::string join(const std::vector<Diagnostic>& d) {
  std::string s;
  for (const auto& x : d) s += (s.empty() ? "" : "\n") + x.format();
  return s;
}
}  // namespace

ConfigError::ConfigError(std::vector<Diagnostic> d) : Error(join(d)), diagnostics_(std::move(d)) {}
bool ConfigError::has(ErrorCode c) const {
  for (const auto& d : diagnostics_)
    if (d.code == c) return true;
  return false;
}

// ------------------------------------------------------------------ key helpers
namespace {
// Shortest decimal text that reads back to exactly v.
std::string number_text(double v) {
  for (int digits = 6; digits <= 17; ++digits) {
    std::ostringstream o;
    o.precision(digits);
    o << v;
    if (std::stod(o.str()) == v) return o.str();
  }
  return std::to_string(v);
}
Key make(std::string name, Kind k, bool req, std::string help) {
  Key key;
  key.name = std::move(name);
  key.kind = k;
  key.required = req;
  key.help = std::move(help);
  return key;
}
}  // namespace

Key required_real(std::string n, double lo, double hi, std::string h, bool lo_ex) {
  Key k = make(std::move(n), Kind::real, true, std::move(h));
  k.min = lo; k.max = hi; k.min_exclusive = lo_ex;
  return k;
}
Key optional_real(std::string n, double def, double lo, double hi, std::string h, bool lo_ex) {
  Key k = required_real(std::move(n), lo, hi, std::move(h), lo_ex);
  k.required = false;
  k.default_value = number_text(def);
  return k;
}
Key required_integer(std::string n, long lo, long hi, std::string h) {
  Key k = make(std::move(n), Kind::integer, true, std::move(h));
  k.min = static_cast<double>(lo); k.max = static_cast<double>(hi);
  return k;
}
Key optional_integer(std::string n, long def, long lo, long hi, std::string h) {
  Key k = required_integer(std::move(n), lo, hi, std::move(h));
  k.required = false;
  k.default_value = std::to_string(def);
  return k;
}
Key required_string(std::string n, std::string h) { return make(std::move(n), Kind::string, true, std::move(h)); }
Key optional_string(std::string n, std::string def, std::string h) {
  Key k = make(std::move(n), Kind::string, false, std::move(h));
  k.default_value = def.empty() ? "\"\"" : def;
  return k;
}
Key optional_boolean(std::string n, bool def, std::string h) {
  Key k = make(std::move(n), Kind::boolean, false, std::move(h));
  k.default_value = def ? "true" : "false";
  return k;
}
Key required_choice(std::string n, std::vector<std::string> c, std::string h) {
  Key k = make(std::move(n), Kind::choice, true, std::move(h));
  k.choices = std::move(c);
  return k;
}
Key optional_choice(std::string n, std::string def, std::vector<std::string> c, std::string h) {
  Key k = required_choice(std::move(n), std::move(c), std::move(h));
  k.required = false;
  k.default_value = std::move(def);
  return k;
}
Key required_section(std::string n, const Schema& s, std::string h) {
  Key k = make(std::move(n), Kind::section, true, std::move(h));
  k.section = &s;
  return k;
}
Key optional_section(std::string n, const Schema& s, std::string h) {
  Key k = required_section(std::move(n), s, std::move(h));
  k.required = false;
  k.default_value = "{}";
  return k;
}
Key required_section_list(std::string n, const Schema& s, std::string h) {
  Key k = make(std::move(n), Kind::section_list, true, std::move(h));
  k.section = &s;
  return k;
}
Key optional_real_list(std::string n, double min, double max, std::string h) {
  Key k = make(std::move(n), Kind::real_list, false, std::move(h));
  k.min = min;
  k.max = max;
  k.default_value = "[]";
  return k;
}
Key optional_section_list(std::string n, const Schema& s, std::string h) {
  Key k = required_section_list(std::move(n), s, std::move(h));
  k.required = false;
  k.default_value = "[]";
  return k;
}
Key optional_section_list_or(std::string n, const Schema& s, const Schema& alternative, std::string h) {
  Key k = optional_section_list(std::move(n), s, std::move(h));
  k.alternative = &alternative;
  return k;
}
Key required_section_map(std::string n, const Schema& s, std::string h) {
  Key k = make(std::move(n), Kind::section_map, true, std::move(h));
  k.section = &s;
  return k;
}

// ------------------------------------------------------------------ validation
namespace {

class Validator {
 public:
  explicit Validator(std::string file) : file_(std::move(file)) {}
  std::vector<Diagnostic> diagnostics;

  void error(const YAML::Node& at, ErrorCode c, const std::string& msg) {
    const YAML::Mark m = at.Mark();
    diagnostics.push_back({c, file_, m.line >= 0 ? m.line + 1 : 0, m.column >= 0 ? m.column + 1 : 0, msg});
  }

  void section(YAML::Node node, const Schema& s, const std::string& path) {
    if (!node.IsMap()) {
      if (node.IsNull()) {
        node = YAML::Node(YAML::NodeType::Map);
      } else {
        error(node, ErrorCode::wrong_type, "'" + path + "' must be a mapping of keys (section " + s.name + ")");
        return;
      }
    }
    std::set<std::string> seen;
    for (auto it = node.begin(); it != node.end(); ++it) {
      if (!it->first.IsScalar()) {
        error(it->first, ErrorCode::wrong_type, "a key in " + where(path) + " must be a plain name");
        continue;
      }
      const std::string k = it->first.as<std::string>();
      if (!seen.insert(k).second) {
        error(it->first, ErrorCode::duplicate_key, "duplicate key '" + k + "' in " + where(path));
        continue;
      }
      const Key* key = find(s, k);
      if (!key) {
        error(it->first, ErrorCode::unknown_key,
              "unknown key '" + k + "' in " + where(path) + " (allowed: " + allowed_keys(s) + ")");
        continue;
      }
      value(it->second, *key, path.empty() ? k : path + "." + k);
    }
    for (const Key& key : s.keys) {
      if (seen.count(key.name)) continue;
      if (key.required) {
        error(node, ErrorCode::missing_key,
              "missing required key '" + key.name + "' in " + where(path) + (key.help.empty() ? "" : " (" + key.help + ")"));
      } else {
        YAML::Node def = YAML::Load(key.default_value);
        node[key.name] = def;
        if (key.kind == Kind::section) section(node[key.name], *key.section, path.empty() ? key.name : path + "." + key.name);
      }
    }
  }

 private:
  std::string file_;

  static std::string where(const std::string& path) { return path.empty() ? "the top level" : "section '" + path + "'"; }
  static const Key* find(const Schema& s, const std::string& name) {
    for (const Key& k : s.keys)
      if (k.name == name) return &k;
    return nullptr;
  }
  static std::string allowed_keys(const Schema& s) {
    std::string a;
    for (const Key& k : s.keys) a += (a.empty() ? "" : ", ") + k.name;
    return a;
  }
  static std::string range_text(const Key& k) {
    std::string lo = std::isinf(k.min) ? "-inf" : number_text(k.min);
    std::string hi = std::isinf(k.max) ? "inf" : number_text(k.max);
    return (k.min_exclusive ? "(" : "[") + lo + ", " + hi + "]";
  }

  void check_range(const YAML::Node& n, const Key& k, const std::string& path, double v) {
    const bool below = k.min_exclusive ? !(v > k.min) : !(v >= k.min);
    if (below || !(v <= k.max))
      error(n, ErrorCode::out_of_range, "value " + n.Scalar() + " for '" + path + "' is out of range " + range_text(k) +
                                            (k.help.empty() ? "" : " (" + k.help + ")"));
  }

  void value(const YAML::Node& n, const Key& k, const std::string& path) {
    switch (k.kind) {
      case Kind::real: {
        double v;
        if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v)) {
          error(n, ErrorCode::wrong_type, "'" + path + "' must be a finite number" + got(n));
          return;
        }
        check_range(n, k, path, v);
        return;
      }
      case Kind::integer: {
        long long v;
        if (!n.IsScalar() || !YAML::convert<long long>::decode(n, v)) {
          error(n, ErrorCode::wrong_type, "'" + path + "' must be an integer" + got(n));
          return;
        }
        if (k.name == "version" && !(static_cast<double>(v) >= k.min && static_cast<double>(v) <= k.max)) {
          error(n, ErrorCode::unsupported_version,
                "unsupported version " + n.Scalar() + " (this program reads version " +
                    (k.min == k.max ? number_text(k.min) : range_text(k)) + ")");
          return;
        }
        check_range(n, k, path, static_cast<double>(v));
        return;
      }
      case Kind::boolean: {
        bool v;
        if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v))
          error(n, ErrorCode::wrong_type, "'" + path + "' must be true or false" + got(n));
        return;
      }
      case Kind::string:
        if (!n.IsScalar()) error(n, ErrorCode::wrong_type, "'" + path + "' must be a string" + got(n));
        return;
      case Kind::choice: {
        if (!n.IsScalar()) {
          error(n, ErrorCode::wrong_type, "'" + path + "' must be one of the names listed below" + got(n));
          return;
        }
        for (const auto& c : k.choices)
          if (c == n.Scalar()) return;
        std::string allowed;
        for (const auto& c : k.choices) allowed += (allowed.empty() ? "" : ", ") + c;
        error(n, ErrorCode::invalid_choice, "invalid value '" + n.Scalar() + "' for '" + path + "' (allowed: " + allowed + ")");
        return;
      }
      case Kind::real_list: {
        if (!n.IsSequence()) {
          error(n, ErrorCode::wrong_type, "'" + path + "' must be a list of numbers" + got(n));
          return;
        }
        for (std::size_t i = 0; i < n.size(); ++i) {
          double v;
          if (!n[i].IsScalar() || !YAML::convert<double>::decode(n[i], v) || !std::isfinite(v))
            error(n[i], ErrorCode::wrong_type, "'" + path + "[" + std::to_string(i) + "]' must be a finite number");
          else
            check_range(n[i], k, path + "[" + std::to_string(i) + "]", v);
        }
        return;
      }
      case Kind::section:
        section(n, *k.section, path);
        return;
      case Kind::section_list:
        if (k.alternative && n.IsMap()) {
          section(n, *k.alternative, path);
          return;
        }
        if (!n.IsSequence() || (k.required && n.size() == 0)) {
          error(n, ErrorCode::wrong_type, "'" + path + "' must be a " + (k.required ? "non-empty " : "") + "list of " +
                                              k.section->name + " sections" +
                                              (k.alternative ? " or one " + k.alternative->name + " section" : ""));
          return;
        }
        for (std::size_t i = 0; i < n.size(); ++i) section(n[i], *k.section, path + "[" + std::to_string(i) + "]");
        return;
      case Kind::section_map: {
        if (!n.IsMap() || n.size() == 0) {
          error(n, ErrorCode::wrong_type, "'" + path + "' must be a non-empty mapping name → " + k.section->name);
          return;
        }
        std::set<std::string> names;
        for (auto it = n.begin(); it != n.end(); ++it) {
          if (!it->first.IsScalar()) {
            error(it->first, ErrorCode::wrong_type, "a name in '" + path + "' must be a plain name");
            continue;
          }
          const std::string name = it->first.as<std::string>();
          if (!names.insert(name).second) {
            error(it->first, ErrorCode::duplicate_key, "duplicate name '" + name + "' in '" + path + "'");
            continue;
          }
          section(it->second, *k.section, path + "." + name);
        }
        return;
      }
    }
  }

  static std::string got(const YAML::Node& n) {
    if (n.IsScalar()) return ", got '" + n.Scalar() + "'";
    if (n.IsSequence()) return ", got a list";
    if (n.IsMap()) return ", got a mapping";
    return ", got nothing";
  }
};

// Where the first two documents of a YAML stream start (their root node's mark), from the
// parser's events. yaml-cpp 0.7's LoadAll never returns on a ',' outside a flow collection: each
// call yields a null document without consuming the token, and the list grows until memory runs
// out (jbeder/yaml-cpp#1040; fixed upstream in #1319, after Debian 12's 0.7.0). So the stream is
// read here at most two documents far, and a document that starts where the one before it did
// is that stuck token.
struct DocumentStarts : YAML::EventHandler {
  struct Start {
    YAML::Mark document, root;
  };
  std::vector<Start> starts;
  bool at_root = false;
  void OnDocumentStart(const YAML::Mark& m) override {
    starts.push_back({m, m});
    at_root = true;
  }
  void OnDocumentEnd() override {}
  void root(const YAML::Mark& m) {
    if (at_root) starts.back().root = m;
    at_root = false;
  }
  void OnNull(const YAML::Mark& m, YAML::anchor_t) override { root(m); }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override { root(m); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t, const std::string&) override { root(m); }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    root(m);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    root(m);
  }
  void OnMapEnd() override {}
};

}  // namespace

Document Document::load_string(const std::string& text, const std::string& name, const Schema& root, bool collect) {
  Document d;
  d.file_ = name;
  auto at = [&](const YAML::Mark& m, const std::string& why) {  // a syntax error at a mark (0-based; −1: unknown)
    return ConfigError({{ErrorCode::syntax, name, m.line >= 0 ? m.line + 1 : 0, m.column >= 0 ? m.column + 1 : 0, why}});
  };
  try {
    std::istringstream in(text);
    YAML::Parser parser(in);
    DocumentStarts docs;
    for (int k = 0; k < 2 && parser.HandleNextDocument(docs); ++k) {
    }
    if (docs.starts.size() > 1) {
      const YAML::Mark m = docs.starts[1].root;
      if (docs.starts[1].document.pos == docs.starts[0].document.pos) {  // (the parser made no progress)
        const std::string token = m.pos >= 0 && static_cast<std::size_t>(m.pos) < text.size()
                                      ? "'" + std::string(1, text[static_cast<std::size_t>(m.pos)]) + "'"
                                      : "this";
        throw at(m, "YAML syntax: unexpected " + token + " (a ',' separates the entries of a [list] or {mapping} only)");
      }
      throw at(m, "a second YAML document ('---'): a configuration is one document");  // (it would be ignored)
    }
    d.root_ = YAML::Load(text);  // (the first document only: one pass of the parser)
  } catch (const YAML::ParserException& e) {
    throw at(e.mark, "YAML syntax: " + e.msg);
  }
  if (!d.root_.IsMap())
    throw ConfigError({{ErrorCode::wrong_type, name, 1, 1, "the file must be a YAML mapping of sections"}});
  Validator v(name);
  v.section(d.root_, root, "");
  if (!v.diagnostics.empty()) {
    if (!collect) throw ConfigError(std::move(v.diagnostics));
    d.pending_ = std::move(v.diagnostics);
    d.schema_valid_ = false;
  }
  return d;
}

Document Document::load_file(const std::string& path, const Schema& root, bool collect) {
  // a regular file of bounded size (a device such as /dev/zero would be read forever)
  constexpr std::uintmax_t max_bytes = 16u << 20;
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status))
    throw ConfigError({{ErrorCode::io, path, 0, 0, "cannot read configuration file (not found)"}});
  if (!std::filesystem::is_regular_file(status))
    throw ConfigError({{ErrorCode::io, path, 0, 0, "a configuration must be a regular file"}});
  if (std::filesystem::file_size(path, ec) > max_bytes || ec)
    throw ConfigError({{ErrorCode::io, path, 0, 0, "configuration file larger than 16 MiB"}});
  std::ifstream in(path);
  if (!in) throw ConfigError({{ErrorCode::io, path, 0, 0, "cannot read configuration file"}});
  std::stringstream ss;
  ss << in.rdbuf();
  return load_string(ss.str(), path, root, collect);
}

std::string Document::resolved_yaml() const {
  YAML::Emitter e;
  e << root_;
  return std::string(e.c_str()) + "\n";
}

void Document::add_error(const YAML::Node& node, ErrorCode code, const std::string& message) {
  const YAML::Mark m = node.Mark();
  pending_.push_back({code, file_, m.line >= 0 ? m.line + 1 : 0, m.column >= 0 ? m.column + 1 : 0, message});
}
void Document::add_problem(ErrorCode code, const std::string& text) { pending_.push_back({code, "", 0, 0, text}); }
void Document::throw_if_any() const {
  if (!pending_.empty()) throw ConfigError(pending_);
}

double real(const YAML::Node& s, const std::string& key) { return s[key].as<double>(); }
long integer(const YAML::Node& s, const std::string& key) { return s[key].as<long>(); }
bool boolean(const YAML::Node& s, const std::string& key) { return s[key].as<bool>(); }
std::string string(const YAML::Node& s, const std::string& key) { return s[key].as<std::string>(); }

std::string describe(const Schema& s, int indent) {
  std::ostringstream o;
  const std::string pad(static_cast<std::size_t>(indent), ' ');
  for (const Key& k : s.keys) {
    o << pad << k.name << ":";
    switch (k.kind) {
      case Kind::real: o << " number"; break;
      case Kind::integer: o << " integer"; break;
      case Kind::boolean: o << " true|false"; break;
      case Kind::string: o << " string"; break;
      case Kind::choice: {
        o << " one of";
        for (const auto& c : k.choices) o << " " << c;
        break;
      }
      case Kind::real_list: o << " list of numbers"; break;
      case Kind::section: o << " section"; break;
      case Kind::section_list: o << " list of sections"; break;
      case Kind::section_map: o << " mapping name → section"; break;
    }
    if ((k.kind == Kind::real || k.kind == Kind::integer || k.kind == Kind::real_list) &&
        (!std::isinf(k.min) || !std::isinf(k.max)))
      o << " in " << (k.min_exclusive ? "(" : "[") << k.min << ", " << k.max << "]";
    o << (k.required ? " (required)" : " (default " + k.default_value + ")");
    if (!k.help.empty()) o << " — " << k.help;
    o << "\n";
    if (k.section) o << describe(*k.section, indent + 2);
    if (k.alternative) o << pad << "  or, in place of the list, one section:\n" << describe(*k.alternative, indent + 2);
  }
  return o.str();
}

}  // namespace madem::config
