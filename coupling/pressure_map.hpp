// Pressure maps: the load fdem will apply, sampled over a plane z = -depth at one time, its
// integral measures (force, centre of pressure, peak) and VTK image (.vti) I/O.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "coupling/coupling_settings.hpp"
#include "coupling/table/jet_load.hpp"

namespace jetgroove::coupling {

// A square image of n x n points, row-major [iy][ix], point (ix, iy) at
// (origin_x + ix * spacing, origin_y + iy * spacing, -depth).
struct PressureMap {
  double time = 0;       // [s]
  double depth = 0;      // [m] below the original surface
  double origin_x = 0;   // [m]
  double origin_y = 0;   // [m]
  double spacing = 0;    // [m]
  int n = 0;             // [-] points per side
  double back_pressure = 0;        // [Pa]
  std::vector<double> pressure;    // [Pa] absolute, n * n
};

struct MapStats {
  double force = 0;      // [N] sum of (p - Pb) dA over the map (trapezoid weights)
  double centre_x = 0;   // [m] centre of pressure (increment-weighted)
  double centre_y = 0;   // [m]
  double peak = 0;       // [Pa] largest increment
  double peak_x = 0;     // [m] where it is
  double peak_y = 0;     // [m]
};

// Samples load.pressure on the map plane at `time`, centred on the jet axis at the start
// (a fixed frame for the whole run).
PressureMap sample_map(const JetLoad& load, double time, double depth, const MapSettings& m);
MapStats map_stats(const PressureMap& map);

// Writes point arrays "pressure" and "increment" [Pa] (+ field data time, depth, Pb).
void write_map_vti(const std::filesystem::path& file, const PressureMap& map);
// Reads a map written by write_map_vti; throws IoError naming the file and what is missing.
PressureMap read_map_vti(const std::filesystem::path& file);

// Difference image for `jetgroove regress`: "run", "golden", "difference" (run - golden),
// "tolerance" (atol + rtol |golden|) and "out_of_tolerance" (0/1), on the golden's grid.
void write_difference_vti(const std::filesystem::path& file, const PressureMap& run,
                          const PressureMap& golden, double atol, double rtol);

// File name of the map for (time index, depth index): "map_t00_d01.vti".
std::string map_file_name(std::size_t time_index, std::size_t depth_index);

}  // namespace jetgroove::coupling
