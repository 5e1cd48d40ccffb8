// Scalar measures of pressure profiles used for validation: stagnation increment, half
// width, and the potential-core length read from a standoff series.
#pragma once
#include <vector>

#include "cfd/profiles/pressure_profiles.hpp"

namespace jetgroove::cfd {

// p(0) - Pb [Pa] (the profile's first point is r = 0).
double stagnation_increment(const Profile& pr, double pb);

// Radius [m] where p - Pb first falls to half of p(0) - Pb (linear interpolation); NaN if never.
double half_width(const Profile& pr, double pb);

// Two-regime standoff law p0(s) = p_core for s <= x_c, p_core (x_c / s)^2 beyond, fitted by
// least squares to (standoff [m], p0 [Pa]) pairs: x_c by a scan (0.1 % steps from the
// smallest to 4x the largest standoff), p_core linear in closed form for each x_c.
struct CoreFit {
  double core_length = 0;  // [m] x_c
  double core_pressure = 0;  // [Pa] p_core
  double rms = 0;          // [Pa] RMS residual of the fit
};
CoreFit fit_core_length(const std::vector<double>& standoff, const std::vector<double>& p0);

}  // namespace jetgroove::cfd
