// Unit strings in case files: "240 MPa", "3 mm", "1e-4 s" are converted to SI.
#pragma once
#include <optional>
#include <string>
#include <vector>

namespace jetgroove::common {

// Parses "<number> <unit>" (or a bare number, taken as SI) into the SI unit `si_unit`.
// On failure returns nullopt and sets `error` to a message saying what was expected.
std::optional<double> parse_quantity(const std::string& text, const std::string& si_unit,
                                     std::string& error);

// Units accepted for an SI unit, e.g. "Pa" -> {"Pa", "kPa", "MPa", "GPa", "bar"}.
std::vector<std::string> accepted_units(const std::string& si_unit);

}  // namespace jetgroove::common
