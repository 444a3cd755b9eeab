#pragma once
// Validated YAML input (yaml-cpp). Each section of a file has a Schema listing its keys —
// required or optional (with default), type, range or allowed values, unit in the key name.
// Validation walks the whole file and reports every problem at once, each as
// `file:line:column: error: …` with the allowed keys or values; unknown keys are errors.
// After validation, missing optional keys are filled with their defaults, so the node is
// the complete resolved configuration (written into every output for provenance).
#include <yaml-cpp/yaml.h>

#include <limits>
#include <string>
#include <vector>

#include "madem/error.hpp"

namespace madem::config {

enum class ErrorCode { syntax, unknown_key, missing_key, duplicate_key, wrong_type, out_of_range, invalid_choice,
                       unsupported_version, invalid_reference, io };
const char* error_code_name(ErrorCode c);

struct Diagnostic {
  ErrorCode code;
  std::string file;
  int line = 0, column = 0;  // 1-based; 0 if unknown
  std::string message;
  std::string format() const;  // "file:line:col: error: message"; with no file, the message as it is
};

/// All problems of one file. what() lists them, one per line.
class ConfigError : public Error {
 public:
  explicit ConfigError(std::vector<Diagnostic> d);
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }
  bool has(ErrorCode c) const;

 private:
  std::vector<Diagnostic> diagnostics_;
};

struct Schema;

enum class Kind { real, integer, boolean, string, choice, real_list, section, section_list, section_map };

struct Key {
  std::string name;
  Kind kind = Kind::real;
  bool required = true;
  std::string default_value;         // YAML text of the default (optional keys)
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;
  std::vector<std::string> choices;  // Kind::choice
  const Schema* section = nullptr;   // Kind::section / section_list / section_map
  const Schema* alternative = nullptr;  // Kind::section_list: a single section of this schema instead of a list
  std::string help;
};

struct Schema {
  std::string name;  // for messages ("adhesion", "pairs[]")
  std::vector<Key> keys;
};

// Helpers to declare keys compactly.
Key required_real(std::string name, double min, double max, std::string help, bool min_exclusive = false);
Key optional_real(std::string name, double def, double min, double max, std::string help, bool min_exclusive = false);
Key required_integer(std::string name, long min, long max, std::string help);
Key optional_integer(std::string name, long def, long min, long max, std::string help);
Key required_string(std::string name, std::string help);
Key optional_string(std::string name, std::string def, std::string help);
Key optional_boolean(std::string name, bool def, std::string help);
Key required_choice(std::string name, std::vector<std::string> choices, std::string help);
Key optional_choice(std::string name, std::string def, std::vector<std::string> choices, std::string help);
Key required_section(std::string name, const Schema& s, std::string help);
Key optional_section(std::string name, const Schema& s, std::string help);
Key required_section_list(std::string name, const Schema& s, std::string help);
/// Optional list of numbers in [min, max] (default: empty).
Key optional_real_list(std::string name, double min, double max, std::string help);
/// Optional list of sections (default: empty; an empty list is allowed).
Key optional_section_list(std::string name, const Schema& s, std::string help);
/// Optional list of `s` sections, or one section of `alternative` in its place (a mapping);
/// default: an empty list. The program tells the two forms apart with IsMap().
Key optional_section_list_or(std::string name, const Schema& s, const Schema& alternative, std::string help);
Key required_section_map(std::string name, const Schema& s, std::string help);

/// A loaded, validated configuration file.
class Document {
 public:
  /// Parses `path`, validates against `root` (which must contain an integer `version` key
  /// limited to the supported versions) and fills defaults. Throws ConfigError.
  /// With `collect`, schema problems are kept (schema_valid() false, throw_if_any() reports them)
  /// so that a program can check the files the configuration names in the same pass; a file
  /// that cannot be read or parsed still throws at once.
  static Document load_file(const std::string& path, const Schema& root, bool collect = false);
  static Document load_string(const std::string& text, const std::string& name, const Schema& root, bool collect = false);
  bool schema_valid() const { return schema_valid_; }

  const YAML::Node& root() const { return root_; }
  const std::string& file() const { return file_; }
  /// Complete resolved configuration as YAML text (defaults filled in).
  std::string resolved_yaml() const;

  /// Error at the position of `node` (for checks that need more than the schema, such as
  /// cross-references); collect them and call throw_if_any().
  void add_error(const YAML::Node& node, ErrorCode code, const std::string& message);
  /// A problem already phrased with its own position ("file:line:col: …" or "file: …").
  void add_problem(ErrorCode code, const std::string& text);
  bool has_errors() const { return !pending_.empty(); }
  void throw_if_any() const;

 private:
  YAML::Node root_;
  std::string file_;
  std::vector<Diagnostic> pending_;
  bool schema_valid_ = true;
};

// Typed access to validated nodes.
double real(const YAML::Node& section, const std::string& key);
long integer(const YAML::Node& section, const std::string& key);
bool boolean(const YAML::Node& section, const std::string& key);
std::string string(const YAML::Node& section, const std::string& key);

/// Human-readable description of a schema (for --help): keys, types, ranges, defaults.
std::string describe(const Schema& s, int indent = 0);

}  // namespace madem::config
