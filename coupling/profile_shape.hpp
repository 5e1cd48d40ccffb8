// Radial shapes of the jet increment p - Pb on the target, their fits to one profile and the
// fit quality. The closed set of shapes lives in one registry (shape_registry()).
#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace jetgroove::coupling {

// One measured (or synthetic) profile, as an increment above the back pressure.
struct IncrementProfile {
  double standoff = 0;      // [m] nozzle exit to target
  std::vector<double> r;    // [m] strictly increasing, >= 0
  std::vector<double> dp;   // [Pa] p - Pb at r
};

enum class ShapeKind { Quadratic, Gaussian, SuperGaussian };

// A fitted shape. width is the edge radius a for the quadratic, r_half for the others.
struct ShapeFit {
  std::string shape;                  // registry name that produced it
  ShapeKind kind = ShapeKind::Quadratic;
  double p0 = 0;                      // [Pa] peak increment
  double width = 0;                   // [m] a (quadratic) or r_half (Gaussian, super-Gaussian)
  double exponent = 2;                // [-] super-Gaussian k (2 for the others)

  double value(double r) const;       // [Pa] increment at r [m]
  double force() const;               // [N] analytic integral of value(r) 2 pi r dr
  double half_radius() const;         // [m] r where value = p0 / 2
  double support_radius(double rel) const;  // [m] r beyond which value < rel p0
};

// Unit shape (peak 1) of a kind at r / width = x.
double unit_shape(ShapeKind kind, double x, double exponent);

struct FitOptions {
  double window = 3.0;  // [-] points with r < window * r_half(data) take part in the fit
};

// Quality of a fit against its profile, all relative to the data:
struct FitQuality {
  double rms = 0;          // [-] RMS(fit - data) / p0(data) over r < 3 r_half(data)
  double force_error = 0;  // [-] F(fit) / F(data) - 1
  double peak_error = 0;   // [-] p0(fit) / p0(data) - 1
};

using FitFunction = ShapeFit (*)(const IncrementProfile&, const FitOptions&);

struct ShapeEntry {
  const char* name;
  const char* doc;
  FitFunction fit;
};

// The closed set of shapes, in one place: quadratic, quadratic_force, gaussian, super_gaussian.
const std::vector<ShapeEntry>& shape_registry();
std::vector<std::string> shape_names();
// Throws ConfigError "unknown profile shape "x" (valid: ...)" for a name not registered.
const ShapeEntry& find_shape(std::string_view name);
ShapeFit fit_profile(std::string_view name, const IncrementProfile& profile,
                     const FitOptions& options = {});
FitQuality assess_fit(const ShapeFit& fit, const IncrementProfile& profile);

// Data measures used by the fits and the quality metrics. Throw NumericsError on a profile
// with no positive peak or fewer than 3 points in the core.
double data_peak(const IncrementProfile& profile);         // [Pa] p0 from an even polynomial near r = 0
double data_half_radius(const IncrementProfile& profile);  // [m] first r where dp falls to p0 / 2

// The fits themselves (also reachable through the registry).
ShapeFit fit_quadratic(const IncrementProfile& profile, const FitOptions& options);
ShapeFit fit_quadratic_force(const IncrementProfile& profile, const FitOptions& options);
ShapeFit fit_gaussian(const IncrementProfile& profile, const FitOptions& options);
ShapeFit fit_super_gaussian(const IncrementProfile& profile, const FitOptions& options);

// Trapezoid integral of dp 2 pi r dr [N] (the same rule as the pressure_profiles contract).
double trapezoid_force(const std::vector<double>& r, const std::vector<double>& dp);

}  // namespace jetgroove::coupling
