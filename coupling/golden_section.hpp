// Golden-section minimisation of a unimodal function on a bracket, shared by the profile fits
// and the standoff-decay fit (each first scans on a log grid to find the bracket).
#pragma once
#include <cmath>

namespace jetgroove::coupling {

// Minimum of f in [a, b], to a bracket width of rel_tol * b.
template <class F>
double golden_section(F f, double a, double b, double rel_tol) {
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  double c = b - g * (b - a), d = a + g * (b - a), fc = f(c), fd = f(d);
  while (b - a > rel_tol * b) {
    if (fc < fd) {
      b = d, d = c, fd = fc;
      c = b - g * (b - a), fc = f(c);
    } else {
      a = c, c = d, fc = fd;
      d = a + g * (b - a), fd = f(d);
    }
  }
  return 0.5 * (a + b);
}

}  // namespace jetgroove::coupling
