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

// Width law with the same core as the peak law: w(s) = w_core for s <= x_c and
// w_core (s / x_c)^m beyond. With m = n / 2 the force p0 w^2 stays constant beyond the core
// (momentum conservation of the free jet), which is the default when no standoff lies
// beyond the core.
struct WidthLaw {
  double w_core = 0;     // [m] width inside the core
  double x_c = 0;        // [m] core length (from the peak law)
  double m = 1;          // [-] growth exponent beyond the core
  bool w_fitted = false; // false: a single standoff, width held
  bool m_fitted = false; // false: m = n / 2
  double rms_log = 0;    // [-] RMS of ln(w data / w law)

  double width(double s) const;  // [m] at standoff s [m]
};

// Least squares in ln w at the peak law's x_c: (ln w_core, m) where standoffs lie on both
// sides of the core, ln w_core alone (m = decay.n / 2) otherwise.
WidthLaw fit_width_law(const std::vector<double>& s, const std::vector<double>& w,
                       const DecayFit& decay);

}  // namespace jetgroove::coupling
