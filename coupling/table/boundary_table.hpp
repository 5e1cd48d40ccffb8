// The boundary-table contract `boundary_table.h5` (coupling -> fdem): the in-memory table,
// its validation, the HDF5 writer and the validating reader. Layout: docs/formats.md.
#pragma once
#include <filesystem>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace jetgroove::coupling {

inline constexpr const char* kBoundaryTableSchema = "jetgroove.boundary_table";
inline constexpr int kBoundaryTableVersion = 1;

enum class RampShape { Linear, Smoothstep };
enum class PathKind { Fixed, Line, Arc };

// Time factor f(t) = max(up(t - t_start) - up(t - t_stop), spike(t)); up() rises 0 -> 1 over
// t_ramp with the chosen shape; spike() jumps to spike_factor at t_start and falls linearly
// to 0 over spike_duration (water hammer at first impact; spike_factor 0 = no spike).
struct TimeHistory {
  double t_start = 0.0;         // [s] jet arrival
  double t_stop = std::numeric_limits<double>::infinity();   // [s] jet switched off (+inf = never)
  double t_ramp = 1e-4;         // [s] rise (and fall) time, >= 0
  RampShape shape = RampShape::Linear;
  double spike_factor = 0.0;    // [-] peak of f(t) during the spike (0 = none)
  double spike_duration = 0.0;  // [s]
};

// Jet axis (x, y) in the FDEM frame; the path clock tau = max(0, t - t_start).
//   Fixed: (x0, y0).  Line: (x0, y0) + (vx, vy) tau.
//   Arc: centre + radius (cos(phase0 + omega tau), sin(phase0 + omega tau)).
struct JetPath {
  PathKind kind = PathKind::Fixed;
  double x0 = 0.0, y0 = 0.0;            // [m] axis at tau = 0 (Fixed, Line)
  double vx = 0.0, vy = 0.0;            // [m/s] traverse velocity (Line)
  double centre_x = 0.0, centre_y = 0.0;  // [m] arc centre (Arc)
  double radius = 0.0;                  // [m] arc radius (Arc)
  double omega = 0.0;                   // [rad/s] angular speed, > 0 counter-clockwise (Arc)
  double phase0 = 0.0;                  // [rad] angle of the axis at tau = 0 (Arc)
};

// Fit record (informational for fdem; lets a reader see what the grid was built from).
struct FitRecord {
  std::string shape;              // profile shape name, e.g. "quadratic_force"
  std::vector<double> standoff;   // [m] fitted standoffs
  std::vector<double> p0;         // [Pa] fitted peak increment per standoff
  std::vector<double> width;      // [m] fitted width parameter per standoff (shape-specific)
  std::vector<double> exponent;   // [-] super-Gaussian exponent per standoff (2 otherwise)
  double p_core = 0.0;            // [Pa] decay law p0(s) = p_core min(1, (x_c/s)^n)
  double x_c = 0.0;               // [m]
  double n = 2.0;                 // [-]
  bool decay_defaults = false;    // true when x_c, n were not fitted (single standoff)
};

// The whole table. dp is row-major [s.size()][r.size()]: dp[i * r.size() + j] = dp(r_j, s_i).
struct BoundaryTable {
  std::vector<double> r;          // [m] radius from the jet axis, strictly increasing, r[0] >= 0
  std::vector<double> s;          // [m] effective standoff, strictly increasing, >= 2 points
  std::vector<double> dp;         // [Pa] jet increment above Pb, finite
  double back_pressure = 0.0;     // [Pa] Pb, absolute
  double nozzle_height = 0.0;     // [m] z of the nozzle exit (the original rock surface is z = 0)
  double nozzle_diameter = 0.0;   // [m] provenance
  double tail_exponent = 2.0;     // [-] decay exponent n used beyond s.back() (see JetLoad)
  TimeHistory time;
  JetPath path;
  FitRecord fit;
  std::map<std::string, std::string> provenance;  // e.g. "pressure_profiles.h5" -> sha256
};

// Throws IoError("<where>: <what is wrong>") if the table breaks the contract.
void validate(const BoundaryTable& table, const std::string& where);

// Validates, then writes atomically. Throws IoError.
void write_boundary_table(const std::filesystem::path& file, const BoundaryTable& table);

// Reads and validates (schema, version, ranks, shapes, units, monotonic grids, finite values).
// Throws IoError naming the file, the object and what was expected.
BoundaryTable read_boundary_table(const std::filesystem::path& file);

const char* to_string(RampShape shape);
const char* to_string(PathKind kind);

}  // namespace jetgroove::coupling
