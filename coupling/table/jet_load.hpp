// JetLoad: the evaluator fdem links to turn a boundary table into the pressure on any wetted
// face at any time, p = Pb + ramp(t) * dp(r, s). Frame: original rock surface z = 0, nozzle
// exit at z = nozzle_height, effective standoff s = nozzle_height - z.
#pragma once
#include <array>
#include <cstddef>
#include <filesystem>
#include <vector>

#include "coupling/table/boundary_table.hpp"

namespace jetgroove::coupling {

class JetLoad {
 public:
  // Reads and validates boundary_table.h5; throws IoError with a precise message.
  static JetLoad open(const std::filesystem::path& boundary_table_h5);
  // Validates an in-memory table (tests, coupling stage); throws IoError("<memory>: ...").
  static JetLoad from_table(BoundaryTable table);

  double back_pressure() const { return table_.back_pressure; }   // Pb [Pa]
  double nozzle_height() const { return table_.nozzle_height; }   // z of the nozzle exit [m]
  std::array<double, 2> axis(double t) const;  // jet axis (x, y) [m] at time t [s]
  // Time factor [-] (TimeHistory): rises 0 -> 1 over t_ramp from t_start, falls back after
  // t_stop; above 1 only during a water-hammer spike. Thread-safe like every const member.
  double ramp(double t) const;
  // The interval [from, until) [s] over which pressure() does not change with time: a fixed
  // axis after the rise and any spike, until the jet is switched off ({inf, inf} for a moving
  // jet).
  std::array<double, 2> steady_interval() const;
  // dp(r, s) [Pa]: bilinear in (r, s) inside the grid; 0 for r > r.back(); r < r[0] uses r[0].
  // s < s[0] holds the s[0] row. s > s.back() extrapolates self-similarly with the tail
  // exponent n: dp(r, s) = q^n dp(r q^(n/2), s_max), q = s_max / s, which keeps the force
  // integral of the last row (p0 ~ s^-n, width ~ s^(n/2)).
  double increment(double r, double s) const;
  double pressure(double x, double y, double z, double t) const;  // Pb + ramp(t) dp(r, s) [Pa]
  // Batched: xyz interleaved per point (x0 y0 z0 x1 y1 z1 ...; 3n values [m]), p_out[n] [Pa].
  // Gives exactly the scalar result for every point.
  void pressure_batch(const double* xyz, std::size_t n, double t, double* p_out) const;

  const BoundaryTable& table() const { return table_; }

 private:
  explicit JetLoad(BoundaryTable table);
  double grid_value(double r, double s) const;  // bilinear inside the grid, no tail
  double pressure_at(double x, double y, double z, const std::array<double, 2>& ax,
                     double f) const;

  // Cell lookup: direct index on uniform grids (what the coupling stage writes), binary
  // search otherwise. Both give the cell with g[i] <= v <= g[i + 1].
  static std::size_t cell(const std::vector<double>& g, double inv_step, double v);

  BoundaryTable table_;
  double r_inv_step_ = 0;  // [1/m] 1 / spacing of a uniform r grid, 0 if not uniform
  double s_inv_step_ = 0;  // [1/m] same for s
};

}  // namespace jetgroove::coupling
