// Turns the OpenFOAM outputs of one case into physical quantities: the target-wall profile
// (kinematic gauge -> absolute Pa, face centre -> radius) and the nozzle exit flow.
#pragma once
#include <vector>

#include "cfd/profiles/pressure_profiles.hpp"
#include "cfd/raw_surface.hpp"

namespace jetgroove::cfd {

// A wall profile from a raw surface of kinematic gauge pressure p [m2/s2] on a plane normal
// to the jet axis x: r = sqrt(y^2 + z^2) / cos(wedge_angle / 2) (a wedge face centre sits at
// r cos(half angle)), p_abs = rho p + Pb. The r = 0 point is extrapolated with p = p0 + c r^2
// through the two innermost faces (the profile is even in r). Faces at equal radius (within
// 1e-9 of the nozzle radius) are averaged.
struct WallProfile {
  std::vector<double> r;  // [m]
  std::vector<double> p;  // [Pa] absolute
};
WallProfile wall_profile(const RawSurface& kinematic_p, double rho, double pb, double wedge_angle_deg,
                         double length_scale);

// Nozzle exit flow from U (and p) sampled on the exit plane inside the last bore cell layer.
// Cell values are binned into the n_rings radial cells of the bore (radius a), each ring
// weighted with its full-revolution area pi (r_o^2 - r_i^2).
struct ExitFlow {
  double mass_flow = 0;      // [kg/s] rho sum(u A)
  double momentum_flux = 0;  // [N] sum(rho u^2 A) + sum((p - Pb) A): the jet thrust
  double bulk_velocity = 0;  // [m/s] mass_flow / (rho pi a^2)
  double momentum_velocity = 0;  // [m/s] sum(rho u^2 A) / mass_flow
};
ExitFlow exit_flow(const RawSurface& u, const RawSurface& kinematic_p, double rho, double radius, int n_rings);

}  // namespace jetgroove::cfd
