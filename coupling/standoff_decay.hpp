// Decay of the jet with standoff: the peak law p0(s) = p_core min(1, (x_c / s)^n) and the
// width law w(s), fitted over a series of standoffs (documented defaults for a single one).
#pragma once
#include <string>
#include <vector>

namespace jetgroove::coupling {

struct DecayFit {
  double p_core = 0;      // [Pa] peak increment inside the potential core
  double x_c = 0;         // [m] core length
  double n = 2;           // [-] decay exponent beyond the core
  bool x_c_fitted = false;
  bool n_fitted = false;
  double rms_log = 0;     // [-] RMS of ln(p0 data / p0 law) over the fitted standoffs
  std::string note;       // which parameters were held at their defaults, and why

  double p0(double s) const;  // [Pa] at standoff s [m]
};

// Fits the peak law to (s_i, p0_i), s strictly increasing [m], p0 > 0 [Pa], by least squares
// in ln p0 (x_c by a 1-D search, p_core and n by linear least squares at each x_c).
// What the data cannot determine is held at the defaults and said in `note`:
//   1 standoff: x_c = x_c_default, n = n_default, p_core from the one peak;
//   all standoffs inside the fitted core (or fewer than 3): n or x_c held.
DecayFit fit_decay(const std::vector<double>& s, const std::vector<double>& p0,
                   double x_c_default, double n_default);

// Width law w(s) = w0 + w1 (s - s_ref) (w1 >= 0) inside the fitted range [s_lo, s_hi];
// held at w(s_lo) below it; beyond s_hi the width grows so that the force p0(s) w(s)^2 is
// kept: w(s) = w(s_hi) sqrt(p0(s_hi) / p0(s)) (momentum conservation of the free jet).
struct WidthLaw {
  double w0 = 0;      // [m] width at s_ref
  double w1 = 0;      // [-] dw/ds
  double s_ref = 0;   // [m]
  double s_lo = 0, s_hi = 0;  // [m] fitted standoff range
  bool fitted = false;        // false: a single standoff, width held

  double width(double s, const DecayFit& decay) const;  // [m]
};

// Least squares on (s_i, w_i); a negative slope is clamped to 0 (mean width held) because a
// free jet does not narrow with distance.
WidthLaw fit_width_law(const std::vector<double>& s, const std::vector<double>& w);

}  // namespace jetgroove::coupling
