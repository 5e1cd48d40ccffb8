// The `coupling:` block: defaults, units, path geometry and located errors.
#include "coupling/coupling_settings.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"
#include "coupling/table/jet_load.hpp"

namespace jetgroove::coupling {
namespace {

using ::testing::HasSubstr;

const char* kNozzle = R"(
nozzle: {diameter: 1 mm, bore_length: 2 mm, chamber_pressure: 240 MPa, back_pressure: 20 MPa}
fluid: {density: 1007 kg/m3, viscosity: 1e-3 Pa.s}
)";

common::KeySpec root() {
  return common::KeySpec::map("case", "test case",
                              {common::nozzle_schema(), common::fluid_schema(), coupling_schema()});
}

CouplingSettings parse(const std::string& coupling_block) {
  const common::Config cfg = common::Config::parse(kNozzle + coupling_block, "case.yaml", root());
  return parse_coupling_settings(cfg.root().map("coupling"), common::parse_nozzle(cfg.root()));
}

std::string error_of(const std::string& coupling_block) {
  try {
    parse(coupling_block);
  } catch (const common::ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(CouplingSettings, MinimalBlockTakesDocumentedDefaults) {
  const CouplingSettings s = parse("coupling:\n  standoff: 3 mm\n  shape: quadratic_force\n"
                                   "  path: {kind: fixed}\n");
  EXPECT_DOUBLE_EQ(s.standoff, 3e-3);
  EXPECT_EQ(s.shape, "quadratic_force");
  EXPECT_DOUBLE_EQ(s.x_c_default, 6.2e-3);  // 6.2 d
  EXPECT_EQ(s.n_default, 2.0);
  EXPECT_DOUBLE_EQ(s.time.t_ramp, 1e-4);
  EXPECT_EQ(s.time.shape, RampShape::Linear);
  EXPECT_TRUE(std::isinf(s.time.t_stop));
  EXPECT_EQ(s.spike_peak, 0.0);
  EXPECT_EQ(s.path.kind, PathKind::Fixed);
  EXPECT_EQ(s.grid.nr, 201);
  EXPECT_DOUBLE_EQ(s.grid.depth_range, 0.03);
  EXPECT_EQ(s.maps.depths.size(), 2u);
}

TEST(CouplingSettings, ArcStartsAtStartMovingAlongHeadingAtRpmTimesRadius) {
  const CouplingSettings s = parse(
      "coupling:\n  standoff: 3 mm\n  shape: gaussian\n"
      "  time: {start: 1 ms, ramp: 0.1 ms, ramp_shape: smoothstep, spike_peak: 1 GPa, "
      "spike_duration: 2 us}\n"
      "  path: {kind: arc, start: [1 mm, -2 mm], heading: 90 deg, radius: 75 mm, rpm: 20}\n");
  BoundaryTable t;
  t.r = {0, 1e-3};
  t.s = {1e-3, 2e-3};
  t.dp = {1, 0, 1, 0};
  t.nozzle_height = 3e-3;
  t.time = s.time;
  t.path = s.path;
  const JetLoad load = JetLoad::from_table(t);
  const auto a0 = load.axis(1e-3);
  EXPECT_NEAR(a0[0], 1e-3, 1e-15);
  EXPECT_NEAR(a0[1], -2e-3, 1e-15);
  // Tangential speed omega R = 2 pi 20 / 60 * 0.075 = 0.157 m/s, initially along +y.
  const double dt = 1e-4;
  const auto a1 = load.axis(1e-3 + dt);
  EXPECT_NEAR((a1[1] - a0[1]) / dt, 2 * M_PI * 20 / 60 * 0.075, 1e-6);
  EXPECT_NEAR((a1[0] - a0[0]) / dt, 0.0, 1e-4);  // curvature: -v^2 dt / (2 R) = -1.6e-5 m/s
  EXPECT_LT(a1[0], a0[0]);                       // rpm > 0 turns left of +y, towards -x
  EXPECT_EQ(s.spike_peak, 1e9);
  EXPECT_DOUBLE_EQ(s.time.spike_duration, 2e-6);
}

TEST(CouplingSettings, LineVelocityFromSpeedAndHeading) {
  const CouplingSettings s = parse("coupling:\n  standoff: 3 mm\n  shape: gaussian\n"
                                   "  path: {kind: line, speed: 157 mm/s, heading: 180 deg}\n");
  EXPECT_NEAR(s.path.vx, -0.157, 1e-15);
  EXPECT_NEAR(s.path.vy, 0.0, 1e-15);
}

TEST(CouplingSettings, LocatedErrors) {
  EXPECT_THAT(error_of("coupling:\n  standoff: 3 mm\n  shape: gaussian\n  path: {kind: line}\n"),
              HasSubstr("case.yaml:7:16: coupling.path.kind: path kind line needs the key 'speed'"));
  EXPECT_THAT(error_of("coupling:\n  standoff: 3 mm\n  shape: gausian\n  path: {kind: fixed}\n"),
              HasSubstr("did you mean \"gaussian\""));
  EXPECT_THAT(error_of("coupling:\n  standoff: 3 mm\n  shape: gaussian\n  path: {kind: fixed}\n"
                       "  time: {spike_peak: 1 GPa}\n"),
              HasSubstr("coupling.time.spike_peak: spike_peak and spike_duration go together"));
  EXPECT_THAT(error_of("coupling:\n  standoff: 3 mm\n  shape: gaussian\n  path: {kind: fixed}\n"
                       "  time: {start: 2 ms, stop: 1 ms}\n"),
              HasSubstr("coupling.time.stop: must be after start"));
  EXPECT_THAT(error_of("coupling:\n  shape: gaussian\n  path: {kind: fixed}\n"),
              HasSubstr("coupling.standoff: missing required key"));
  EXPECT_THAT(error_of("coupling:\n  standoff: 3 mm\n  shape: gaussian\n  path: {kind: fixed}\n"
                       "  tabel: {nr: 10}\n"),
              HasSubstr("did you mean \"table\""));
}

TEST(CouplingSettings, SettingsYamlRecordsResolvedValues) {
  const std::string y = settings_yaml(parse("coupling:\n  standoff: 3 mm\n  shape: gaussian\n"
                                            "  path: {kind: fixed}\n"));
  EXPECT_THAT(y, HasSubstr("standoff: 0.003"));
  EXPECT_THAT(y, HasSubstr("stop: .inf"));
  EXPECT_THAT(y, HasSubstr("x_c_default: 0.0062"));
}

}  // namespace
}  // namespace jetgroove::coupling
