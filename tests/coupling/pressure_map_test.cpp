// Pressure maps: integral measures against analytic values and the .vti round trip.
#include "coupling/pressure_map.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>

#include "common/error.hpp"

namespace jetgroove::coupling {
namespace {

namespace fs = std::filesystem;

// A Gaussian increment table (r_half 0.6 mm, p0 200 MPa) on a fine r grid, s-independent.
JetLoad gaussian_load(double x0, double y0) {
  BoundaryTable t;
  for (int j = 0; j <= 1000; ++j) t.r.push_back(4e-3 * j / 1000);
  t.s = {1e-3, 40e-3};
  for (int i = 0; i < 2; ++i)
    for (double r : t.r) t.dp.push_back(2e8 * std::exp(-std::log(2.0) * r * r / 0.36e-6));
  t.back_pressure = 20e6;
  t.nozzle_height = 3e-3;
  t.time.t_ramp = 1e-4;
  t.path.x0 = x0;
  t.path.y0 = y0;
  return JetLoad::from_table(t);
}

MapSettings settings() {
  MapSettings m;
  m.half_width = 4e-3;
  m.resolution = 161;  // 50 um pixels
  return m;
}

TEST(PressureMap, MeasuresMatchTheAnalyticGaussian) {
  const JetLoad load = gaussian_load(0.3e-3, -0.2e-3);
  const PressureMap map = sample_map(load, 1e-3, 0.0, settings());
  const MapStats st = map_stats(map);
  // Analytic force pi p0 r_half^2 / ln2 = 326.3 N. Error sources: linear interpolation of the
  // table in r (h = 4 um: (h / r_half)^2 / 8 ~ 6e-6) and the 2-D trapezoid of a smooth
  // Gaussian (spectrally accurate); the map edge at 4 mm cuts exp(-ln2 44) ~ 0.
  EXPECT_NEAR(st.force / (M_PI * 2e8 * 0.36e-6 / std::log(2.0)), 1.0, 1e-4);
  // The map is centred on the jet axis, so the centre of pressure and the peak sit on it.
  EXPECT_NEAR(st.centre_x, 0.3e-3, 1e-9);
  EXPECT_NEAR(st.centre_y, -0.2e-3, 1e-9);
  EXPECT_NEAR(st.peak_x, 0.3e-3, 1e-12);
  EXPECT_NEAR(st.peak_y, -0.2e-3, 1e-12);
  EXPECT_DOUBLE_EQ(st.peak, 2e8);
  // Half-way up the ramp every increment is halved.
  EXPECT_NEAR(map_stats(sample_map(load, 0.5e-4, 0.0, settings())).force / st.force, 0.5, 1e-12);
}

TEST(PressureMap, VtiRoundTripAndDifferenceImage) {
  const fs::path dir = fs::temp_directory_path() / ("jetgroove_map_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const PressureMap map = sample_map(gaussian_load(0, 0), 1e-3, 2e-3, settings());
  write_map_vti(dir / "maps/m.vti", map);
  const PressureMap back = read_map_vti(dir / "maps/m.vti");
  EXPECT_EQ(back.n, map.n);
  EXPECT_EQ(back.pressure, map.pressure);  // appended raw binary: exact
  EXPECT_EQ(back.origin_x, map.origin_x);
  EXPECT_EQ(back.depth, 2e-3);
  EXPECT_EQ(back.time, 1e-3);
  EXPECT_EQ(back.back_pressure, 20e6);
  write_difference_vti(dir / "diff.vti", back, map, 1.0, 0.0);
  EXPECT_TRUE(fs::exists(dir / "diff.vti"));
  EXPECT_THROW(read_map_vti(dir / "missing.vti"), common::IoError);
  fs::remove_all(dir);
}

TEST(PressureMap, FileNames) { EXPECT_EQ(map_file_name(1, 12), "map_t01_d12.vti"); }

}  // namespace
}  // namespace jetgroove::coupling
