// The `coupling:` block of a case file: its declaration (coupling_schema) and the plain
// settings struct the stage runs from (parse_coupling_settings).
#pragma once
#include <string>
#include <vector>

#include "common/config.hpp"
#include "common/nozzle.hpp"
#include "coupling/jet_model.hpp"
#include "coupling/profile_shape.hpp"
#include "coupling/table/boundary_table.hpp"

namespace jetgroove::coupling {

struct MapSettings {
  std::vector<double> times;   // [s] map times
  std::vector<double> depths;  // [m] depths below the original surface (map plane z = -depth)
  double half_width = 4e-3;    // [m] the map covers +-half_width around the starting jet axis
  int resolution = 81;         // [-] points per side
};

struct CouplingSettings {
  double standoff = 0;        // [m] nozzle exit above the original rock surface (fdem z = 0)
  std::string shape;          // profile shape (shape_registry() name)
  FitOptions fit;             // fit window
  double x_c_default = 0;     // [m] core length when the data cannot locate it
  double n_default = 2;       // [-] decay exponent when the data cannot determine it
  TimeHistory time;           // spike_factor is set by the stage from spike_peak
  double spike_peak = 0;      // [Pa] water-hammer increment at first impact (0 = no spike)
  JetPath path;               // jet axis path in the fdem frame
  TableGrid grid;             // boundary-table sampling
  MapSettings maps;           // pressure maps
  bool plots = true;          // write the PNG plots (python3 + matplotlib)
};

common::KeySpec coupling_schema();  // block `coupling`

// Converts the validated `coupling` block; nozzle gives d for the core-length default.
// Cross-field problems (a line without speed, ...) throw a located ConfigError.
CouplingSettings parse_coupling_settings(const common::ConfigView& coupling_block,
                                         const common::NozzleSetting& nozzle);

// The settings as YAML with every default filled in (the stage manifest records it).
std::string settings_yaml(const CouplingSettings& s);

}  // namespace jetgroove::coupling
