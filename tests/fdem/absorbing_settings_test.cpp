// fdem.loads.absorbing: the named face sets become the model's absorbing faces, each with the
// impedances of its own tet (rho c_p = sqrt(rho (lambda + 2 mu)), rho c_s = sqrt(rho mu), with
// the mass-scaled density), and an unknown face set is refused at its place. The dashpots
// themselves: Simulation.AbsorbingEndsLetPAndSPulsesLeave (simulation_test.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "common/config.hpp"
#include "common/error.hpp"
#include "fdem/model_builder.hpp"
#include "fdem/settings.hpp"
#include "fdem_test_util.hpp"

namespace jetgroove::fdem {
namespace {

// A small block with the given mass scaling; `loads` is the test's loads line (line 6).
FdemSettings parse(const std::string& loads, const std::string& mass = "1") {
  return testing::parse_small_block("  time: {end_time: 2e-7, mass_scaling: " + mass + "}\n" + loads);
}

TEST(AbsorbingSettings, FaceSetsBecomeAbsorbingFacesWithTheirTetsImpedances) {
  const FdemSettings none = parse("  loads: {constraints: [{faces: zmin}], jet: false}\n");
  EXPECT_TRUE(none.loads.absorbing.empty());
  EXPECT_TRUE(build_model(none, make_mesh(none.mesh), {}).absorbing.empty());
  for (const char* mass : {"1", "4"}) {
    const FdemSettings s = parse("  loads: {constraints: [{faces: zmin}], jet: false, absorbing: [xmin, xmax]}\n", mass);
    const Model m = build_model(s, make_mesh(s.mesh), {});
    std::vector<int32_t> want = named_face_set(m.topo, "xmin"), xmax = named_face_set(m.topo, "xmax");
    want.insert(want.end(), xmax.begin(), xmax.end());
    std::sort(want.begin(), want.end());
    ASSERT_FALSE(want.empty());
    EXPECT_EQ(m.absorbing.faces, want);
    const double rho = 2630.0 * std::stod(mass), nu = 0.27, e = 67.3e9;
    const double mu = e / (2 * (1 + nu)), lambda = e * nu / ((1 + nu) * (1 - 2 * nu));
    for (size_t i = 0; i < want.size(); ++i) {  // the same formula by hand: 1e-14 relative
      EXPECT_NEAR(m.absorbing.zp[i], std::sqrt(rho * (lambda + 2 * mu)), 1e-14 * m.absorbing.zp[i]);
      EXPECT_NEAR(m.absorbing.zs[i], std::sqrt(rho * mu), 1e-14 * m.absorbing.zs[i]);
    }
  }
}

TEST(AbsorbingSettings, AnUnknownFaceSetIsRefusedAtItsPlace) {
  try {
    parse("  loads: {constraints: [{faces: zmin}], jet: false, absorbing: [xmin, sides]}\n");
    FAIL() << "an unknown face set was accepted";
  } catch (const common::ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("case.yaml:6:"), std::string::npos) << what;
    EXPECT_NE(what.find("fdem.loads.absorbing: unknown face set \"sides\""), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace jetgroove::fdem
