// Unit table for case-file quantities: each accepted unit maps to (SI unit, factor).
#include "common/units.hpp"

#include <cmath>
#include <cstdlib>
#include <map>

#include "common/log.hpp"

namespace jetgroove::common {
namespace {

struct UnitDef {
  const char* si;
  double factor;
};

const std::map<std::string, UnitDef>& unit_table() {
  static const std::map<std::string, UnitDef> t = {
      {"Pa", {"Pa", 1.0}}, {"kPa", {"Pa", 1e3}}, {"MPa", {"Pa", 1e6}}, {"GPa", {"Pa", 1e9}},
      {"bar", {"Pa", 1e5}},
      {"m", {"m", 1.0}}, {"cm", {"m", 1e-2}}, {"mm", {"m", 1e-3}}, {"um", {"m", 1e-6}},
      {"km", {"m", 1e3}},
      {"s", {"s", 1.0}}, {"ms", {"s", 1e-3}}, {"us", {"s", 1e-6}}, {"ns", {"s", 1e-9}},
      {"min", {"s", 60.0}},
      {"kg/m3", {"kg/m3", 1.0}}, {"g/cm3", {"kg/m3", 1e3}},
      {"N/m", {"N/m", 1.0}}, {"J/m2", {"N/m", 1.0}},
      {"m/s", {"m/s", 1.0}}, {"mm/s", {"m/s", 1e-3}}, {"km/h", {"m/s", 1.0 / 3.6}},
      {"m/s2", {"m/s2", 1.0}},
      {"Pa.s", {"Pa.s", 1.0}}, {"mPa.s", {"Pa.s", 1e-3}},
      {"m2/s", {"m2/s", 1.0}},
      {"rpm", {"rpm", 1.0}},
      {"rad", {"rad", 1.0}}, {"deg", {"rad", M_PI / 180.0}},
      {"Pa/m", {"Pa/m", 1.0}}, {"MPa/m", {"Pa/m", 1e6}}, {"GPa/m", {"Pa/m", 1e9}},
      {"N", {"N", 1.0}}, {"kN", {"N", 1e3}},
      {"1", {"", 1.0}}, {"%", {"", 0.01}},
  };
  return t;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : ", ") + s;
  return out;
}

}  // namespace

std::vector<std::string> accepted_units(const std::string& si_unit) {
  std::vector<std::string> out;
  for (const auto& [name, def] : unit_table())
    if (si_unit == def.si) out.push_back(name);
  return out;
}

std::optional<double> parse_quantity(const std::string& text, const std::string& si_unit,
                                     std::string& error) {
  const std::string s = trim(text);
  const char* begin = s.c_str();
  char* end = nullptr;
  const double v = std::strtod(begin, &end);
  if (end == begin) {
    error = "expected a number";
    return std::nullopt;
  }
  const std::string unit = trim(std::string(end));
  if (unit.empty()) return v;  // bare number: already SI
  const auto it = unit_table().find(unit);
  if (it == unit_table().end() || it->second.si != si_unit) {
    const auto ok = accepted_units(si_unit);
    error = it == unit_table().end() ? cat("unknown unit \"", unit, "\"")
                                     : cat("unit \"", unit, "\" is not a unit of [", si_unit, "]");
    // A dimension without named units (e.g. Pa s/m): the number in SI, without a unit.
    error += ok.empty() ? cat(" (give a bare number in ", si_unit, ")") : cat(" (expected one of: ", join(ok), ")");
    return std::nullopt;
  }
  return v * it->second.factor;
}

}  // namespace jetgroove::common
