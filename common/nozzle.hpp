// The nozzle setting and the fluid: shared by the cfd and coupling stages (case blocks
// `nozzle` and `fluid`).
#pragma once
#include <cmath>

#include "common/config.hpp"

namespace jetgroove::common {

struct NozzleSetting {
  double diameter = 0;          // [m] nozzle exit diameter d
  double bore_length = 0;       // [m] straight bore length
  double chamber_pressure = 0;  // [Pa] Pc, absolute
  double back_pressure = 0;     // [Pa] Pb, absolute (borehole fluid)
  double density = 0;           // [kg/m3] water at Pb
  double viscosity = 0;         // [Pa s] dynamic viscosity

  double driving_pressure() const { return chamber_pressure - back_pressure; }  // dP [Pa]
  double ideal_velocity() const { return std::sqrt(2.0 * driving_pressure() / density); }  // [m/s]
  double exit_area() const { return M_PI * 0.25 * diameter * diameter; }  // [m2]
};

KeySpec nozzle_schema();  // block `nozzle`
KeySpec fluid_schema();   // block `fluid`
// Reads both blocks of the case root; throws ConfigError if Pc <= Pb.
NozzleSetting parse_nozzle(const ConfigView& case_root);

}  // namespace jetgroove::common
