// Extraction from raw surfaces: units (kinematic gauge -> absolute Pa), the wedge radius
// correction, the r = 0 extrapolation, and the exit-plane mass and momentum fluxes.
#include "cfd/extraction.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace jetgroove;

namespace {

// Face centres of a 1-degree wedge patch: (x, r cos(0.5 deg), 0).
cfd::RawSurface wedge_patch(const std::vector<double>& r, double (*pk)(double)) {
  cfd::RawSurface s;
  s.field = "p";
  s.columns = {"x", "y", "z", "p"};
  const double c = std::cos(0.5 * M_PI / 180);
  for (double ri : r) s.rows.push_back({3e-3, ri * c, 0.0, pk(ri)});
  return s;
}

double quadratic(double r) { return 2e5 - 1e11 * r * r; }  // [m2/s2]

}  // namespace

TEST(Extraction, WallProfileUnitsRadiusAndAxisPoint) {
  const std::vector<double> r = {3e-5, 1e-4, 2e-4, 4e-4};
  const auto w = cfd::wall_profile(wedge_patch(r, quadratic), 1000.0, 2e7, 1.0, 5e-4);
  ASSERT_EQ(w.r.size(), 5u);
  EXPECT_EQ(w.r[0], 0.0);
  for (std::size_t i = 0; i < r.size(); ++i) {
    EXPECT_NEAR(w.r[i + 1], r[i], 1e-15);  // wedge factor undone to round-off
    EXPECT_NEAR(w.p[i + 1], 1000.0 * quadratic(r[i]) + 2e7, 1e-6);
  }
  // p = p0 + c r^2 through the two innermost faces is exact for a quadratic profile.
  EXPECT_NEAR(w.p[0], 1000.0 * 2e5 + 2e7, 1e-5);
}

TEST(Extraction, ExitFlowOfAUniformJet) {
  // Uniform 600 m/s and gauge 10 m2/s2 over a bore of radius 0.5 mm split in 4 rings, two
  // samples per ring plus faces of the ambient (r > a) that must be ignored.
  cfd::RawSurface u, p;
  u.columns = {"x", "y", "z", "U_x", "U_y", "U_z"};
  p.columns = {"x", "y", "z", "p"};
  const double a = 5e-4;
  for (double rr : {0.05, 0.2, 0.3, 0.45, 0.55, 0.7, 0.8, 0.95, 1.5, 3.0}) {
    const double ux = rr <= 1 ? 600.0 : 3.0;
    u.rows.push_back({-1e-5, rr * a, 0, ux, 0, 0});
    p.rows.push_back({-1e-5, rr * a, 0, 10.0});
  }
  const auto f = cfd::exit_flow(u, p, 1000.0, a, 4);
  const double area = M_PI * a * a;
  EXPECT_NEAR(f.mass_flow, 1000.0 * 600.0 * area, 1e-9 * f.mass_flow);
  EXPECT_NEAR(f.momentum_flux, (1000.0 * 600.0 * 600.0 + 1000.0 * 10.0) * area, 1e-9 * f.momentum_flux);
  EXPECT_NEAR(f.bulk_velocity, 600.0, 1e-9);
  EXPECT_NEAR(f.momentum_velocity, 600.0, 1e-9);
}
