// Declarations and parsing of the `nozzle` and `fluid` case blocks.
#include "common/nozzle.hpp"

#include "common/log.hpp"

namespace jetgroove::common {

KeySpec nozzle_schema() {
  return KeySpec::map("nozzle", "Nozzle setting",
                      {KeySpec::number("diameter", "m", "nozzle exit diameter d").positive(),
                       KeySpec::number("bore_length", "m", "length of the straight bore").positive(),
                       KeySpec::number("chamber_pressure", "Pa", "chamber pressure Pc (absolute)").positive(),
                       KeySpec::number("back_pressure", "Pa", "borehole back pressure Pb (absolute)").non_negative()});
}

KeySpec fluid_schema() {
  return KeySpec::map("fluid", "Jet and borehole fluid (water at the back pressure)",
                      {KeySpec::number("density", "kg/m3", "fluid density rho").positive(),
                       KeySpec::number("viscosity", "Pa.s", "dynamic viscosity mu").positive()});
}

NozzleSetting parse_nozzle(const ConfigView& root) {
  const ConfigView n = root.map("nozzle"), f = root.map("fluid");
  NozzleSetting s;
  s.diameter = n.number("diameter");
  s.bore_length = n.number("bore_length");
  s.chamber_pressure = n.number("chamber_pressure");
  s.back_pressure = n.number("back_pressure");
  s.density = f.number("density");
  s.viscosity = f.number("viscosity");
  if (s.chamber_pressure <= s.back_pressure)
    n.fail("chamber_pressure", cat("must exceed back_pressure (", s.back_pressure, " Pa) to drive a jet, got ",
                                   s.chamber_pressure, " Pa"));
  return s;
}

}  // namespace jetgroove::common
