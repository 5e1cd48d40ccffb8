// Set-up pieces of the Brazilian-disc virtual test (`jetgroove fdem brazilian`) that need no
// solver: disc and platen parameters, the platen displacement schedule, the indirect tensile
// strength 2P / (pi D t), and the checks of the result (central-third cracking, quasi-static).
#pragma once
#include "common/config.hpp"

namespace jetgroove::fdem {

// Disc: axis along z, centre at the origin, z from 0 to thickness; platens press along y.
struct BrazilianSpec {
  double diameter = 0.0;      // D [m] (10 mm in the calibration ladder)
  double thickness = 0.0;     // t [m] (5 mm)
  double platen_speed = 0.0;  // closing speed of each platen [m/s]
  double ramp_time = 0.0;     // [s] the speed ramps smoothly from 0 over this time (no impact wave)
  double platen_width = 0.0;  // [m] flat contact width of each platen (0: line contact)
  double mesh_size = 0.0;     // [m] target tet edge length
  bool microstructure = false;  // true: granite microstructure in the disc; false: homogeneous Macro
};

// Declaration of the `brazilian:` block and its parser (cross-checks: t < D, platen_width < D / 4).
common::KeySpec brazilian_schema();
BrazilianSpec parse_brazilian(const common::ConfigView& view);

// Displacement of each platen toward the centre at time t [s] -> [m]. The speed rises as a
// half cosine v (1 - cos(pi t / T)) / 2 over the ramp T, then stays v, so
// u = v (t - T/pi sin(pi t / T)) / 2 for t < T and u = v (t - T/2) after.
double platen_displacement(const BrazilianSpec& s, double t);
double platen_velocity(const BrazilianSpec& s, double t);  // [m/s], the time derivative

// Indirect tensile strength sigma_t = 2 P / (pi D t) [Pa] for the peak force P [N].
double indirect_tensile_strength(double peak_force, double diameter, double thickness);

// True if the point (x, y) [m] (disc centre at 0) lies in the central third of the loaded
// diameter: |y| <= D / 6 and |x| <= D / 6 (where the Brazilian test must start to crack).
bool in_central_third(double x, double y, double diameter);

// Relative change of the peak force when the loading rate is halved: |P_half / P - 1| [-]. The
// run counts as quasi-static below 0.03 (issue 7).
double rate_sensitivity(double peak_force, double peak_force_half_rate);

}  // namespace jetgroove::fdem
