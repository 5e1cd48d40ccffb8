// Validation of YAML case files against KeySpec declarations, and typed access.
#include "common/config.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>

#include "common/error.hpp"
#include "common/files.hpp"
#include "common/log.hpp"
#include "common/units.hpp"

namespace jetgroove::common {

std::string SourceLoc::str() const { return cat(file, ":", line, ":", col); }

// ---- declarations -------------------------------------------------------------------------
namespace {
KeySpec make(std::string name, KeyKind kind, std::string unit, std::string doc) {
  KeySpec k;
  k.name = std::move(name);
  k.kind = kind;
  k.unit = std::move(unit);
  k.doc = std::move(doc);
  return k;
}
}  // namespace

KeySpec KeySpec::number(std::string n, std::string u, std::string d) { return make(n, KeyKind::Number, u, d); }
KeySpec KeySpec::integer(std::string n, std::string d) { return make(n, KeyKind::Integer, "", d); }
KeySpec KeySpec::boolean(std::string n, std::string d) { return make(n, KeyKind::Bool, "", d); }
KeySpec KeySpec::string(std::string n, std::string d) { return make(n, KeyKind::String, "", d); }
KeySpec KeySpec::choice(std::string n, std::vector<std::string> c, std::string d) {
  KeySpec k = make(n, KeyKind::Choice, "", d);
  k.choices = std::move(c);
  return k;
}
KeySpec KeySpec::number_list(std::string n, std::string u, std::string d) { return make(n, KeyKind::NumberList, u, d); }
KeySpec KeySpec::string_list(std::string n, std::string d) { return make(n, KeyKind::StringList, "", d); }
KeySpec KeySpec::map(std::string n, std::string d, std::vector<KeySpec> c) {
  KeySpec k = make(n, KeyKind::Map, "", d);
  k.children = std::move(c);
  return k;
}
KeySpec KeySpec::map_list(std::string n, std::string d, std::vector<KeySpec> c) {
  KeySpec k = make(n, KeyKind::MapList, "", d);
  k.children = std::move(c);
  return k;
}
KeySpec& KeySpec::def(std::string yaml_text) {
  presence = Presence::Defaulted;
  default_text = std::move(yaml_text);
  return *this;
}
KeySpec& KeySpec::optional() {
  presence = Presence::Optional;
  return *this;
}
KeySpec& KeySpec::min(double v, bool exclusive) {
  lo = v;
  lo_exclusive = exclusive;
  return *this;
}
KeySpec& KeySpec::max(double v, bool exclusive) {
  hi = v;
  hi_exclusive = exclusive;
  return *this;
}
KeySpec& KeySpec::length(int n) {
  exact_length = n;
  return *this;
}
KeySpec& KeySpec::at_least(int n) {
  min_length = n;
  return *this;
}
KeySpec& KeySpec::add(KeySpec child) {
  children.push_back(std::move(child));
  return *this;
}
const KeySpec* KeySpec::find(std::string_view child) const {
  for (const auto& c : children)
    if (c.name == child) return &c;
  return nullptr;
}

// ---- helpers ------------------------------------------------------------------------------
std::string closest_match(std::string_view word, const std::vector<std::string>& candidates) {
  std::string best;
  size_t best_d = std::string::npos;
  for (const auto& c : candidates) {
    std::vector<size_t> prev(c.size() + 1), cur(c.size() + 1);
    for (size_t j = 0; j <= c.size(); ++j) prev[j] = j;
    for (size_t i = 1; i <= word.size(); ++i) {
      cur[0] = i;
      for (size_t j = 1; j <= c.size(); ++j)
        cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (word[i - 1] != c[j - 1])});
      std::swap(prev, cur);
    }
    if (prev[c.size()] < best_d) {
      best_d = prev[c.size()];
      best = c;
    }
  }
  const size_t limit = std::max<size_t>(2, word.size() / 3);
  return best_d <= limit ? best : "";
}

namespace {

std::string fmt_num(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

const char* kind_name(KeyKind k) {
  switch (k) {
    case KeyKind::Number: return "number";
    case KeyKind::Integer: return "integer";
    case KeyKind::Bool: return "bool";
    case KeyKind::String: return "string";
    case KeyKind::Choice: return "choice";
    case KeyKind::NumberList: return "list of numbers";
    case KeyKind::StringList: return "list of strings";
    case KeyKind::Map: return "mapping";
    case KeyKind::MapList: return "list of mappings";
  }
  return "?";
}

// "a positive number [Pa]", "an integer in [1, 10]", ...
std::string expectation(const KeySpec& k) {
  const bool integer = k.kind == KeyKind::Integer;
  const std::string noun = integer ? "integer" : "number";
  std::string what;
  const bool lo = std::isfinite(k.lo), hi = std::isfinite(k.hi);
  if (lo && k.lo == 0 && !hi) what = k.lo_exclusive ? "a positive " + noun : "a non-negative " + noun;
  else if (lo && hi)
    what = cat(integer ? "an " : "a ", noun, " in ", k.lo_exclusive ? "(" : "[", fmt_num(k.lo), ", ",
               fmt_num(k.hi), k.hi_exclusive ? ")" : "]");
  else if (lo) what = cat(integer ? "an " : "a ", noun, k.lo_exclusive ? " > " : " >= ", fmt_num(k.lo));
  else if (hi) what = cat(integer ? "an " : "a ", noun, k.hi_exclusive ? " < " : " <= ", fmt_num(k.hi));
  else what = integer ? "an integer" : "a number";
  if (!k.unit.empty()) what += " [" + k.unit + "]";
  return what;
}

bool in_range(const KeySpec& k, double v) {
  if (!std::isfinite(v)) return false;
  if (k.lo_exclusive ? !(v > k.lo) : !(v >= k.lo)) return false;
  if (k.hi_exclusive ? !(v < k.hi) : !(v <= k.hi)) return false;
  return true;
}

std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : ", ") + s;
  return out;
}

std::string child_path(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

class Validator {
public:
  explicit Validator(std::string file) : file_(std::move(file)) {}
  std::vector<std::string> errors;

  SourceLoc loc(const YAML::Node& n) const {
    const auto m = n.Mark();
    return {file_, m.line + 1, m.column + 1};
  }
  void error(const SourceLoc& l, const std::string& path, const std::string& msg) {
    errors.push_back(cat(l.str(), ": ", path.empty() ? "(top level)" : path, ": ", msg));
  }

  void map(const YAML::Node& node, const KeySpec& spec, const std::string& path, Value& out) {
    out.kind = KeyKind::Map;
    out.loc = loc(node);
    out.present = true;
    if (!node.IsMap()) {
      error(out.loc, path, cat("expected a mapping (", spec.doc, "), got ", describe(node)));
      return;
    }
    std::map<std::string, int> seen_line;
    for (const auto& kv : node) {
      const std::string key = kv.first.Scalar();
      const SourceLoc kl = loc(kv.first);
      const std::string kp = child_path(path, key);
      if (auto it = seen_line.find(key); it != seen_line.end()) {
        error(kl, kp, cat("duplicate key (first given at line ", it->second, ")"));
        continue;
      }
      seen_line[key] = kl.line;
      const KeySpec* child = spec.find(key);
      if (!child) {
        unknown_key(kl, kp, key, spec);
        continue;
      }
      value(kv.second, *child, kp, out.members[key]);
    }
    for (const auto& child : spec.children) {
      if (seen_line.count(child.name)) continue;
      absent(child, child_path(path, child.name), out);
    }
  }

  void absent(const KeySpec& child, const std::string& cp, Value& parent) {
    Value& v = parent.members[child.name];
    v.path = cp;
    v.kind = child.kind;
    v.loc = parent.loc;
    if (child.presence == Presence::Required) {
      error(parent.loc, cp, cat("missing required key (", child.doc,
                                child.unit.empty() ? "" : "; unit " + child.unit, ")"));
    } else if (child.presence == Presence::Defaulted) {
      const YAML::Node d = YAML::Load(child.default_text);
      value(d, child, cp, v);
      v.loc = parent.loc;
      v.defaulted = true;
    } else if (child.kind == KeyKind::Map) {
      // An optional block that is absent still exposes its children's defaults.
      v.present = false;
    }
  }

  void unknown_key(const SourceLoc& kl, const std::string& kp, const std::string& key,
                   const KeySpec& spec) {
    std::vector<std::string> names;
    for (const auto& c : spec.children) names.push_back(c.name);
    const std::string near = closest_match(key, names);
    error(kl, kp, near.empty() ? cat("unknown key (valid keys: ", join(names), ")")
                               : cat("unknown key; did you mean \"", near, "\"?"));
  }

  static std::string describe(const YAML::Node& n) {
    if (n.IsScalar()) return "\"" + n.Scalar() + "\"";
    if (n.IsSequence()) return "a list";
    if (n.IsMap()) return "a mapping";
    return "nothing";
  }

  void value(const YAML::Node& node, const KeySpec& spec, const std::string& path, Value& out) {
    out.kind = spec.kind;
    out.path = path;
    out.loc = loc(node);
    out.present = true;
    switch (spec.kind) {
      case KeyKind::Map: map(node, spec, path, out); break;
      case KeyKind::MapList: map_list(node, spec, path, out); break;
      case KeyKind::NumberList:
      case KeyKind::StringList: list(node, spec, path, out); break;
      default: scalar(node, spec, path, out);
    }
  }

  bool number(const YAML::Node& node, const KeySpec& spec, const std::string& path, double& v) {
    const SourceLoc l = loc(node);
    if (!node.IsScalar()) {
      error(l, path, cat("expected ", expectation(spec), ", got ", describe(node)));
      return false;
    }
    std::string why;
    const auto q = parse_quantity(node.Scalar(), spec.unit, why);
    if (!q) {
      error(l, path, why == "expected a number"
                         ? cat("expected ", expectation(spec), ", got ", describe(node))
                         : cat(why, ", got ", describe(node)));
      return false;
    }
    if (!in_range(spec, *q)) {
      error(l, path, cat("expected ", expectation(spec), ", got ", describe(node)));
      return false;
    }
    v = *q;
    return true;
  }

  void scalar(const YAML::Node& node, const KeySpec& spec, const std::string& path, Value& out) {
    if (!node.IsScalar()) {
      error(out.loc, path, cat("expected ", spec.kind == KeyKind::Number || spec.kind == KeyKind::Integer
                                               ? expectation(spec) : std::string("a ") + kind_name(spec.kind),
                               ", got ", describe(node)));
      return;
    }
    const std::string& s = node.Scalar();
    switch (spec.kind) {
      case KeyKind::Number: number(node, spec, path, out.number); break;
      case KeyKind::Integer: integer(s, spec, path, out); break;
      case KeyKind::Bool:
        if (s == "true" || s == "false") out.boolean = s == "true";
        else error(out.loc, path, cat("expected true or false, got \"", s, "\""));
        break;
      case KeyKind::String: out.text = s; break;
      case KeyKind::Choice: choice(s, spec, path, out); break;
      default: break;
    }
  }

  void integer(const std::string& s, const KeySpec& spec, const std::string& path, Value& out) {
    long long v = 0;
    auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    if (r.ec != std::errc() || r.ptr != s.data() + s.size() || !in_range(spec, double(v))) {
      error(out.loc, path, cat("expected ", expectation(spec), ", got \"", s, "\""));
      return;
    }
    out.integer = v;
    out.number = double(v);
  }

  void choice(const std::string& s, const KeySpec& spec, const std::string& path, Value& out) {
    if (std::find(spec.choices.begin(), spec.choices.end(), s) != spec.choices.end()) {
      out.text = s;
      return;
    }
    const std::string near = closest_match(s, spec.choices);
    error(out.loc, path, cat("unknown value \"", s, "\" (expected one of: ", join(spec.choices), ")",
                             near.empty() ? "" : cat("; did you mean \"", near, "\"?")));
  }

  bool length_ok(const YAML::Node& node, const KeySpec& spec, const std::string& path, const SourceLoc& l) {
    const std::string item = spec.kind == KeyKind::NumberList ? expectation(spec) : "item";
    if (!node.IsSequence()) {
      error(l, path, cat("expected a list (", kind_name(spec.kind), "), got ", describe(node)));
      return false;
    }
    const int n = int(node.size());
    if (spec.exact_length >= 0 && n != spec.exact_length) {
      error(l, path, cat("expected a list of exactly ", spec.exact_length, " values, got ", n));
      return false;
    }
    if (n < spec.min_length) {
      error(l, path, cat("expected a list of at least ", spec.min_length, " values, got ", n));
      return false;
    }
    return true;
  }

  void list(const YAML::Node& node, const KeySpec& spec, const std::string& path, Value& out) {
    if (!length_ok(node, spec, path, out.loc)) return;
    for (size_t i = 0; i < node.size(); ++i) {
      const std::string ip = cat(path, "[", i, "]");
      if (spec.kind == KeyKind::NumberList) {
        double v = 0;
        if (number(node[i], spec, ip, v)) out.numbers.push_back(v);
      } else if (!node[i].IsScalar()) {
        error(loc(node[i]), ip, cat("expected a string, got ", describe(node[i])));
      } else {
        out.texts.push_back(node[i].Scalar());
      }
    }
  }

  void map_list(const YAML::Node& node, const KeySpec& spec, const std::string& path, Value& out) {
    if (!length_ok(node, spec, path, out.loc)) return;
    out.items.resize(node.size());
    for (size_t i = 0; i < node.size(); ++i) {
      out.items[i].path = cat(path, "[", i, "]");
      map(node[i], spec, out.items[i].path, out.items[i]);
    }
  }

private:
  std::string file_;
};

void throw_if_errors(const std::vector<std::string>& errors) {
  if (errors.empty()) return;
  std::string msg;
  for (const auto& e : errors) msg += (msg.empty() ? "" : "\n") + e;
  throw ConfigError(msg);
}

}  // namespace

// ---- loading ------------------------------------------------------------------------------
Config Config::parse(const std::string& text, const std::string& file_name, const KeySpec& root) {
  YAML::Node doc;
  try {
    doc = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(cat(file_name, ":", e.mark.line + 1, ":", e.mark.column + 1,
                          ": (yaml syntax): malformed YAML: ", e.msg));
  }
  if (doc.IsNull() || (doc.IsScalar() && doc.Scalar().empty()))
    throw ConfigError(cat(file_name, ":1:1: (top level): the file is empty; expected a mapping of blocks (",
                          root.doc, ")"));
  Config c;
  c.file_ = file_name;
  Validator v(file_name);
  v.map(doc, root, "", c.root_);
  throw_if_errors(v.errors);
  return c;
}

Config Config::load(const std::filesystem::path& file, const KeySpec& root) {
  std::string text;
  try {
    text = read_file(file);
  } catch (const IoError& e) {
    throw ConfigError(e.what());
  }
  return parse(text, file.string(), root);
}

// ---- access -------------------------------------------------------------------------------
const Value& ConfigView::value(std::string_view key) const {
  auto it = v_->members.find(std::string(key));
  if (it == v_->members.end())
    throw InternalError(cat("config: key \"", key, "\" is not declared under \"", v_->path, "\""));
  return it->second;
}

namespace {
const Value& present(const Value& v, KeyKind kind) {
  if (!v.present) throw InternalError(cat("config: optional key ", v.path, " is absent (check has())"));
  const bool ok = v.kind == kind || (kind == KeyKind::String && v.kind == KeyKind::Choice) ||
                  (kind == KeyKind::Number && v.kind == KeyKind::Integer);
  if (!ok) throw InternalError(cat("config: key ", v.path, " is a ", kind_name(v.kind), ", read as ", kind_name(kind)));
  return v;
}
}  // namespace

bool ConfigView::has(std::string_view key) const { return value(key).present; }
double ConfigView::number(std::string_view key) const { return present(value(key), KeyKind::Number).number; }
long long ConfigView::integer(std::string_view key) const { return present(value(key), KeyKind::Integer).integer; }
bool ConfigView::boolean(std::string_view key) const { return present(value(key), KeyKind::Bool).boolean; }
const std::string& ConfigView::string(std::string_view key) const { return present(value(key), KeyKind::String).text; }
const std::vector<double>& ConfigView::numbers(std::string_view key) const {
  return present(value(key), KeyKind::NumberList).numbers;
}
const std::vector<std::string>& ConfigView::strings(std::string_view key) const {
  return present(value(key), KeyKind::StringList).texts;
}
ConfigView ConfigView::map(std::string_view key) const { return ConfigView(present(value(key), KeyKind::Map)); }
std::vector<ConfigView> ConfigView::maps(std::string_view key) const {
  std::vector<ConfigView> out;
  for (const auto& item : present(value(key), KeyKind::MapList).items) out.emplace_back(item);
  return out;
}
void ConfigView::fail(std::string_view key, const std::string& message) const {
  const Value& v = value(key);
  throw ConfigError(cat(v.loc.str(), ": ", v.path, ": ", message));
}

// ---- output -------------------------------------------------------------------------------
namespace {
void emit(YAML::Emitter& out, const Value& v) {
  switch (v.kind) {
    case KeyKind::Map:
      out << YAML::BeginMap;
      for (const auto& [k, m] : v.members) {
        if (!m.present) continue;
        out << YAML::Key << k << YAML::Value;
        emit(out, m);
        // A defaulted map's members carry their own mark (one at the map would land on the
        // line of its last member).
        if (m.defaulted && m.kind != KeyKind::Map && m.kind != KeyKind::MapList)
          out << YAML::Comment("default");
      }
      out << YAML::EndMap;
      break;
    case KeyKind::MapList:
      out << YAML::BeginSeq;
      for (const auto& i : v.items) emit(out, i);
      out << YAML::EndSeq;
      break;
    case KeyKind::NumberList:
      out << YAML::Flow << YAML::BeginSeq;
      for (double d : v.numbers) out << fmt_num(d);
      out << YAML::EndSeq;
      break;
    case KeyKind::StringList: out << YAML::Flow << v.texts; break;
    case KeyKind::Number: out << fmt_num(v.number); break;
    case KeyKind::Integer: out << v.integer; break;
    case KeyKind::Bool: out << v.boolean; break;
    default: out << v.text;
  }
}
void collect_defaults(const Value& v, std::vector<std::string>& out) {
  if (v.defaulted) out.push_back(v.path);
  for (const auto& [k, m] : v.members) collect_defaults(m, out);
  for (const auto& i : v.items) collect_defaults(i, out);
}
}  // namespace

std::string Config::resolved_yaml() const {
  YAML::Emitter out;
  emit(out, root_);
  return std::string(out.c_str()) + "\n";
}

std::string Config::resolved_yaml(const std::string& block) const {
  const auto it = root_.members.find(block);
  if (it == root_.members.end() || !it->second.present) return "";
  YAML::Emitter out;
  emit(out, it->second);
  return std::string(out.c_str()) + "\n";
}

std::vector<std::string> Config::defaults_used() const {
  std::vector<std::string> out;
  collect_defaults(root_, out);
  return out;
}

namespace {
std::string type_cell(const KeySpec& k) {
  if (k.kind == KeyKind::Choice) return "one of: " + join(k.choices);
  std::string t = kind_name(k.kind);
  if (k.exact_length >= 0) t += cat(" (", k.exact_length, ")");
  else if (k.min_length > 0) t += cat(" (>= ", k.min_length, ")");
  const bool lo = std::isfinite(k.lo), hi = std::isfinite(k.hi);
  if (lo && hi)
    t += cat(" in ", k.lo_exclusive ? "(" : "[", fmt_num(k.lo), ", ", fmt_num(k.hi), k.hi_exclusive ? ")" : "]");
  else if (lo) t += cat(k.lo_exclusive ? " > " : " >= ", fmt_num(k.lo));
  else if (hi) t += cat(k.hi_exclusive ? " < " : " <= ", fmt_num(k.hi));
  return t;
}
void schema_section(const KeySpec& spec, const std::string& path, std::string& out) {
  out += cat("\n### `", path.empty() ? "(case file)" : path, "`\n\n", spec.doc, "\n\n");
  out += "| key | type | unit | required / default | description |\n|---|---|---|---|---|\n";
  for (const auto& c : spec.children) {
    const std::string req = c.presence == Presence::Required ? "required"
                            : c.presence == Presence::Defaulted ? "default `" + c.default_text + "`"
                                                               : "optional";
    out += cat("| `", c.name, "` | ", type_cell(c), " | ", c.unit.empty() ? "-" : c.unit, " | ", req,
               " | ", c.doc, " |\n");
  }
  for (const auto& c : spec.children)
    if (c.kind == KeyKind::Map || c.kind == KeyKind::MapList)
      schema_section(c, child_path(path, c.name) + (c.kind == KeyKind::MapList ? "[]" : ""), out);
}
}  // namespace

std::string schema_markdown(const KeySpec& root, const std::string& title) {
  std::string out = "# " + title + "\n\n" +
                    "Generated by `jetgroove schema` from the declarations the parser uses. Numbers "
                    "are SI; a quantity may also be written as a string with a unit, e.g. "
                    "`\"240 MPa\"`, `\"3 mm\"`.\n";
  schema_section(root, "", out);
  return out;
}

}  // namespace jetgroove::common
