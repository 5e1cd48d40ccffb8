// Set-up pieces of the Brazilian-disc virtual test (`jetgroove fdem brazilian`, fdem/brazilian.hpp)
// that need no solver: disc and platen parameters, the platen schedule and cushion, the indirect
// tensile strength 2P / (pi D t), and the checks of the result (central-third cracking, quasi-static).
#pragma once
#include <vector>

#include "common/config.hpp"

namespace jetgroove::fdem {

// Shape of the two cushioned jaws. Flat: flat platens, the cushion pressure is parabolic over a
// contact that widens with the load. Arc: curved jaws of the disc's own radius over a fixed arc
// 2 alpha (sin alpha = contact_width / D), so the cushion presses almost uniformly over that arc
// (q ~ cos phi): the distributed load of Hondros (1959), which keeps the contact stresses low.
enum class JawShape { Flat, Arc };

// Disc: axis along z, centre at the origin, z from 0 to thickness; platens press along y.
struct BrazilianSpec {
  double diameter = 0.0;      // D [m] (10 mm in the calibration ladder)
  double thickness = 0.0;     // t [m] (5 mm)
  double platen_speed = 0.0;  // closing speed of each platen [m/s]
  double ramp_time = 0.0;     // [s] the speed ramps smoothly from 0 over this time (no impact wave)
  double contact_width = 0.0; // [m] contact width of each cushioned platen at the reference peak force
  double mesh_size = 0.0;     // [m] target tet edge length
  bool microstructure = false;  // true: granite microstructure in the disc; false: homogeneous Macro
  bool half_thickness = true;   // model z in [0, t/2] with a symmetry roller on z = 0 (force x 2)
  double stop_fraction = 0.5;   // stop once the force falls below this fraction of the peak [-]
  double max_displacement = 0.0;  // [m] stop at this platen displacement in any case
  double safety_factor = 1.0;     // time-step safety factor [-]
  double joint_free_cap = 0.0;    // [m] height of the joint-free (continuum) caps under the platens
  JawShape jaws = JawShape::Flat;
  double contact_mesh_size = 0.0;  // [m] tet size within contact_width of the loaded ends (0: mesh_size)
};

// Declaration of the `brazilian:` block's test keys (the case file, fdem/brazilian.hpp, adds the
// material and study keys) and its parser (cross-checks: t < D, contact_width < D / 4, >= 10
// tets across D); `microstructure` is left to the caller.
std::vector<common::KeySpec> brazilian_test_keys();
common::KeySpec brazilian_schema();
BrazilianSpec parse_brazilian(const common::ConfigView& view);

// Stiffness per area of a platen cushion [Pa/m] whose contact with the disc is w wide under the
// force P [N]: a rigid flat pressed by delta into the cushion sees a parabolic penetration
// delta - x^2 / (2 R) over |x| < b = w / 2, so P = (2/3) k t b^3 / R, k = 3 P R / (2 t b^3).
double cushion_stiffness(double force, double diameter, double thickness, double width);

// Displacement of each platen toward the centre at time t [s] -> [m]. The speed rises as a
// half cosine v (1 - cos(pi t / T)) / 2 over the ramp T, then stays v, so
// u = v (t - T/pi sin(pi t / T)) / 2 for t < T and u = v (t - T/2) after.
double platen_displacement(const BrazilianSpec& s, double t);
double platen_velocity(const BrazilianSpec& s, double t);  // [m/s], the time derivative

// Indirect tensile strength sigma_t = 2 P / (pi D t) [Pa] for the peak force P [N].
double indirect_tensile_strength(double peak_force, double diameter, double thickness);

// Half-angle alpha [rad] of the loaded arc at the force P [N]: Arc jaws asin(w / D) whatever
// the force; Flat platens asin(2 b / D) with the cushion's half-width b = (w / 2) (P / P_ref)^(1/3)
// (b^3 grows with P, cushion_stiffness), P_ref = pi D t T / 2 the force the cushion was made for.
double contact_half_angle(const BrazilianSpec& s, double force, double reference_force);

// Horizontal stress at the disc centre over 2 P / (pi D t) [-] for a radial pressure q(phi)
// over |phi| < alpha (phi from the loaded diameter), by superposing diametral point-load pairs
// (each gives 2 dF / (pi D t) (cos^2 phi - 3 sin^2 phi) at the centre):
// k = int q (1 - 4 sin^2 phi) / int q cos phi. Arc: q ~ cos phi (a conforming jaw moved by u
// overlaps the rim by u cos phi), within 1e-3 of Hondros' uniform load, k = (sin 2a - a) / sin a,
// for 2a <= 30 degrees; Flat: q ~ cos phi - cos a (a flat pressed into the cushion). k -> 1 as
// a -> 0; the corrected strength is k 2 P / (pi D t).
double centre_stress_factor(JawShape shape, double alpha);

// True if the point (x, y) [m] (disc centre at 0) lies in the central third of the loaded
// diameter: |y| <= D / 6 and |x| <= D / 6 (where the Brazilian test must start to crack).
bool in_central_third(double x, double y, double diameter);

// Relative change of the peak force when the loading rate is halved: |P_half / P - 1| [-]. The
// run counts as quasi-static below 0.03 (issue 7).
double rate_sensitivity(double peak_force, double peak_force_half_rate);

}  // namespace jetgroove::fdem
