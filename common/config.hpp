// Case-file layer over yaml-cpp: declared keys (type, unit, range, default, doc), validation
// that reports every error with file:line:col and key path, and typed read access.
#pragma once
#include <filesystem>
#include <limits>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace YAML {
class Node;
}

namespace jetgroove::common {

struct SourceLoc {
  std::string file;
  int line = 0;  // 1-based (yaml-cpp marks are 0-based; we add 1)
  int col = 0;   // 1-based
  std::string str() const;  // "file:line:col"
};

enum class KeyKind { Number, Integer, Bool, String, Choice, NumberList, StringList, Map, MapList };
enum class Presence { Required, Defaulted, Optional };

// Declaration of one key. Built with the static makers and chained modifiers, e.g.
//   KeySpec::number("youngs_modulus", "Pa", "Young's modulus").positive()
// A Number accepts a plain number (SI) or a string "value unit" converted to `unit`.
struct KeySpec {
  std::string name;
  KeyKind kind = KeyKind::Number;
  std::string unit;  // SI unit of the stored value ("" = dimensionless)
  std::string doc;
  Presence presence = Presence::Required;
  std::string default_text;  // YAML text of the default (Presence::Defaulted)
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_exclusive = false;
  bool hi_exclusive = false;
  std::vector<std::string> choices;  // KeyKind::Choice
  int exact_length = -1;             // lists: required length, -1 = any
  int min_length = 0;
  std::vector<KeySpec> children;     // Map / MapList members

  static KeySpec number(std::string name, std::string unit, std::string doc);
  static KeySpec integer(std::string name, std::string doc);
  static KeySpec boolean(std::string name, std::string doc);
  static KeySpec string(std::string name, std::string doc);
  static KeySpec choice(std::string name, std::vector<std::string> choices, std::string doc);
  static KeySpec number_list(std::string name, std::string unit, std::string doc);
  static KeySpec string_list(std::string name, std::string doc);
  static KeySpec map(std::string name, std::string doc, std::vector<KeySpec> children = {});
  static KeySpec map_list(std::string name, std::string doc, std::vector<KeySpec> children);

  KeySpec& def(std::string yaml_text);  // numerical settings only: physics has no defaults
  KeySpec& optional();                  // may be absent, no default
  KeySpec& min(double v, bool exclusive = false);
  KeySpec& max(double v, bool exclusive = false);
  KeySpec& positive() { return min(0.0, true); }
  KeySpec& non_negative() { return min(0.0); }
  KeySpec& fraction() { return min(0.0).max(1.0); }
  KeySpec& length(int n);
  KeySpec& at_least(int n);
  KeySpec& add(KeySpec child);

  const KeySpec* find(std::string_view child) const;
};

// One resolved value, with where it came from.
struct Value {
  KeyKind kind = KeyKind::Map;
  std::string path;  // dotted key path, e.g. "fdem.material.youngs_modulus"
  SourceLoc loc;     // of the value (for defaults: of the enclosing map)
  bool present = false;
  bool defaulted = false;
  double number = 0.0;
  long long integer = 0;
  bool boolean = false;
  std::string text;
  std::vector<double> numbers;
  std::vector<std::string> texts;
  std::map<std::string, Value> members;  // Map
  std::vector<Value> items;              // MapList (each a Map)
};

// Read-only typed view of a Map value. Asking for an undeclared key is an InternalError;
// fail() throws a ConfigError located at the key (for cross-field checks by the stages).
class ConfigView {
public:
  explicit ConfigView(const Value& v) : v_(&v) {}
  bool has(std::string_view key) const;
  double number(std::string_view key) const;
  long long integer(std::string_view key) const;
  bool boolean(std::string_view key) const;
  const std::string& string(std::string_view key) const;  // String and Choice
  const std::vector<double>& numbers(std::string_view key) const;
  const std::vector<std::string>& strings(std::string_view key) const;
  ConfigView map(std::string_view key) const;
  std::vector<ConfigView> maps(std::string_view key) const;
  const Value& value(std::string_view key) const;
  const Value& self() const { return *v_; }
  SourceLoc loc(std::string_view key) const { return value(key).loc; }
  [[noreturn]] void fail(std::string_view key, const std::string& message) const;

private:
  const Value* v_;
};

class Config {
public:
  // Parses and validates; throws ConfigError listing every problem found (one per line).
  static Config load(const std::filesystem::path& file, const KeySpec& root);
  static Config parse(const std::string& text, const std::string& file_name, const KeySpec& root);

  ConfigView root() const { return ConfigView(root_); }
  const std::string& file() const { return file_; }
  // The resolved configuration as YAML, every default filled in (marked "# default").
  std::string resolved_yaml() const;
  // The same for one top-level block ("" if the case has no such block).
  std::string resolved_yaml(const std::string& block) const;
  // Dotted paths of every key that took its default.
  std::vector<std::string> defaults_used() const;

private:
  std::string file_;
  Value root_;
};

// Markdown key reference generated from the declarations (what `jetgroove schema` prints).
std::string schema_markdown(const KeySpec& root, const std::string& title);

// "did you mean" helper: closest candidate by edit distance, or "" if none is close.
std::string closest_match(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace jetgroove::common
