// The fracture: block: defaults, units, the policy registry in the schema, and the located
// cross-field error for policy free without a crater region.
#include "fdem/fracture/fracture_settings.hpp"

#include <gtest/gtest.h>

#include <string>

#include "common/error.hpp"

namespace jetgroove::fdem {
namespace {

common::KeySpec root() { return common::KeySpec::map("case", "test case", {fracture_schema()}); }

TEST(FractureSettings, ParsesDefaultsAndUnits) {
  const char* text = "fracture:\n  removal_policy: free\n  aperture_threshold: 20 um\n"
                     "  crater_region: [-1 cm, -1 cm, -2 cm, 1 cm, 1 cm, 1 cm]\n";
  const auto cfg = common::Config::parse(text, "case.yaml", root());
  const FractureSettings s = parse_fracture_settings(cfg.root().map("fracture"));
  EXPECT_EQ(s.removal.policy, RemovalPolicy::Free);
  EXPECT_DOUBLE_EQ(s.aperture_threshold, 20e-6);
  EXPECT_DOUBLE_EQ(s.removal.region_min[2], -0.02);
  EXPECT_DOUBLE_EQ(s.normal_penalty_factor, 1.0);
  EXPECT_FALSE(s.friction.has_value());
  EXPECT_EQ(s.removal_interval, 100);
  EXPECT_EQ(s.fill_aperture, 0.0);  // cracks fill at once unless asked
  EXPECT_DOUBLE_EQ(s.fill_viscosity, 1.0e-3);
  const auto fill = common::Config::parse(
      "fracture:\n  removal_policy: mobile\n  fill_aperture: 2 um\n  fill_viscosity: 0.9e-3 Pa.s\n", "case.yaml", root());
  const FractureSettings f = parse_fracture_settings(fill.root().map("fracture"));
  EXPECT_DOUBLE_EQ(f.fill_aperture, 2e-6);
  EXPECT_DOUBLE_EQ(f.fill_viscosity, 0.9e-3);
  EXPECT_THROW(common::Config::parse("fracture:\n  removal_policy: mobile\n  fill_viscosity: 0 Pa.s\n", "case.yaml", root()),
               common::ConfigError);
}

TEST(FractureSettings, RejectsUnknownPolicyAndFreeWithoutRegion) {
  EXPECT_THROW(common::Config::parse("fracture:\n  removal_policy: gone\n", "case.yaml", root()),
               common::ConfigError);
  const auto cfg = common::Config::parse("fracture:\n  removal_policy: free\n", "case.yaml", root());
  try {
    parse_fracture_settings(cfg.root().map("fracture"));
    ADD_FAILURE() << "policy free without crater_region accepted";
  } catch (const common::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("case.yaml:2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace jetgroove::fdem
