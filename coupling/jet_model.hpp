// The fitted jet model p0(s) * shape(r / w(s)) built from per-standoff fits, and its sampling
// into the boundary table that fdem evaluates.
#pragma once
#include <vector>

#include "coupling/profile_shape.hpp"
#include "coupling/standoff_decay.hpp"
#include "coupling/table/boundary_table.hpp"

namespace jetgroove::coupling {

struct JetModel {
  std::string shape;                 // registry name of the per-standoff fits
  ShapeKind kind = ShapeKind::Quadratic;
  DecayFit decay;                    // peak law p0(s)
  WidthLaw width;                    // width law w(s) (a or r_half, as the shape defines it)
  std::vector<double> s_fit;         // [m] fitted standoffs
  std::vector<double> p0_fit;        // [Pa] fitted peak at s_fit
  std::vector<double> width_fit;     // [m] fitted width at s_fit
  std::vector<double> exponent_fit;  // [-] shape exponent at s_fit (super-Gaussian; 2 otherwise)

  double exponent(double s) const;   // piecewise linear in s_fit, held outside
  ShapeFit at(double s) const;       // the shape the model gives at standoff s [m]
  double increment(double r, double s) const;  // [Pa] at radius r, standoff s [m]
};

// Peak law and width law over the fits (sorted by standoff); defaults for what one standoff
// cannot determine (see fit_decay).
JetModel build_jet_model(const std::vector<double>& standoffs, const std::vector<ShapeFit>& fits,
                         double x_c_default, double n_default);

struct TableGrid {
  int nr = 201;              // [-] radial points
  int ns = 121;              // [-] standoff points
  double depth_range = 0.03; // [m] s from the surface standoff to standoff + depth_range
  double r_max = 0;          // [m] table radius (0: where the widest row falls below 1e-6 p0)
};

// Samples the model on a uniform (r, s) grid. s runs from min(nozzle_height, first fitted
// standoff) to nozzle_height + depth_range; the tail exponent is the decay exponent n.
BoundaryTable build_table(const JetModel& model, const TableGrid& grid, double nozzle_height,
                          double back_pressure);

}  // namespace jetgroove::coupling
