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

namespace jetgroove::fdem {
namespace {

// A small block; LOADS is replaced by the test's loads line.
const char* kBase = R"(fdem:
  mesh: {source: box, domain: [-2e-3, -2e-3, -2e-3, 2e-3, 2e-3, 0], h_coarse: 1 mm}
  material: {density: 2630, youngs_modulus: 67.3 GPa, poisson_ratio: 0.27}
  joints: {tensile_strength: 8.9 MPa, cohesion: 22.9 MPa, tan_phi: 1.08, g_ic: 0.1, g_iic: 1}
  time: {end_time: 2e-7, mass_scaling: MASS}
LOADS)";

FdemSettings parse(const std::string& loads, const std::string& mass = "1") {
  std::string text = kBase;
  text.replace(text.find("MASS"), 4, mass);
  text.replace(text.find("LOADS"), 5, loads);
  const common::KeySpec root = common::KeySpec::map("case", "test case", {fdem_schema()});
  return parse_fdem_settings(common::Config::parse(text, "case.yaml", root).root().map("fdem"));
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
