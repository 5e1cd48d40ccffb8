// fdem.granite through the solver's model builder: the case block parses with its
// cross-checks, every tet and joint of the built Model carries its mineral / role row (against
// an independent build_granite_model on the same mesh), the output labels decode the Model,
// and the jet field is shifted onto the targeted axis.
#include "fdem/model_builder.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"
#include "fdem/crater.hpp"
#include "fdem/granite/granite_model.hpp"

namespace jetgroove::fdem {
namespace {

using ::testing::HasSubstr;

// A case in cases/demo (material paths are relative to its folder): 6 mm block, microstructure
// 4 x 4 x 2 mm under the surface, joints in it and one layer of Macro around it.
std::string case_text(const std::string& macro_e = "67.3 GPa", const std::string& region_z = "-1 mm") {
  return R"(fdem:
  mesh:
    source: box
    domain: [-3 mm, -3 mm, -3 mm, 3 mm, 3 mm, 0]
    h_coarse: 0.6 mm
    fracturable: [-2.6 mm, -2.6 mm, -2.6 mm, 2.6 mm, 2.6 mm, 0]
  material: {density: 2630 kg/m3, youngs_modulus: )" + macro_e + R"(, poisson_ratio: 0.27}
  joints: {tensile_strength: 8.9 MPa, cohesion: 22.9 MPa, tan_phi: 1.08, g_ic: 0.1 N/m, g_iic: 1 N/m}
  time: {end_time: 1 us}
  loads:
    constraints: [{faces: zmin}]
    jet: true
  granite:
    material_file: ../materials/sidobre.yaml
    region: {center: [0, 0, )" + region_z + R"(], size: [4 mm, 4 mm, 2 mm]}
    seed: 3
    defect_intensity: 0.25
    jet_target: {location: quartz_center}
    minerals:
      - {mineral: feldspar, fraction: 0.6, mean_size: 1.6 mm, min_size: 1 mm, max_size: 2.5 mm}
      - {mineral: quartz, fraction: 0.3, mean_size: 1.2 mm, min_size: 0.8 mm, max_size: 2 mm}
      - {mineral: biotite, fraction: 0.1, mean_size: 1 mm, min_size: 0.7 mm, max_size: 1.5 mm}
)";
}

FdemSettings parse(const std::string& text) {
  const common::KeySpec root = common::KeySpec::map("", "case", {fdem_schema()});
  const auto cfg = common::Config::parse(text, "cases/demo/case.yaml", root);
  return parse_fdem_settings(cfg.root().map("fdem"));
}

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const common::ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(GraniteBlock, ParsesAndChecksTheMacroBlockAndRegion) {
  const FdemSettings s = parse(case_text());
  ASSERT_TRUE(s.granite_enabled);
  EXPECT_EQ(s.granite.library.rock, "Sidobre granite");
  EXPECT_DOUBLE_EQ(s.granite.defect_intensity, 0.25);
  EXPECT_DOUBLE_EQ(s.granite.microstructure.region.hi[2], 0.0);
  EXPECT_THAT(error_of(case_text("60 GPa")), HasSubstr("youngs_modulus"));
  EXPECT_THAT(error_of(case_text("60 GPa")), HasSubstr("Macro row"));
  EXPECT_THAT(error_of(case_text("67.3 GPa", "-1.2 mm")), HasSubstr("jetted surface"));
}

struct Built {
  FdemSettings s;
  TetMesh mesh;
  Model m;
  GraniteBuild gb;
  GraniteModel ref;  // independent assembly on the same topology
};

Built build() {
  Built b;
  b.s = parse(case_text());
  b.s.crater.path_origin = {0.2e-3, -0.1e-3, 0.0};  // the boundary table's axis
  b.mesh = make_mesh(b.s.mesh);
  // Jet field: a narrow bump around the table's axis, so its maximum shows where the axis is.
  const PressureField jet = [](const double* xyz, std::size_t n, double, double* p) {
    for (std::size_t i = 0; i < n; ++i) p[i] = std::hypot(xyz[3 * i] - 0.2e-3, xyz[3 * i + 1] + 0.1e-3);
  };
  b.m = build_model(b.s, b.mesh, jet, &b.gb);
  std::vector<double> c, v;
  tet_centroids_and_volumes(b.m.topo.x0, b.m.topo.tet_nodes, c, v);
  b.ref = build_granite_model(b.s.granite, c, b.m.topo.joint_tets, v);
  return b;
}

TEST(GraniteBlock, TetsTakeTheirMineralAndMacroOutside) {
  const Built b = build();
  const auto& lib = b.s.granite.library;
  ASSERT_EQ(b.m.laws.size(), lib.minerals.size() + 1);
  EXPECT_DOUBLE_EQ(b.m.laws[0].young, 67.3e9);  // row 0: Macro
  const std::vector<int32_t> mineral = tet_mineral_labels(b.m), zone = tet_zone_labels(b.m);
  int32_t micro = 0;
  for (int32_t t = 0; t < b.m.topo.tet_count(); ++t) {
    ASSERT_EQ(b.m.tet_grain[t], b.ref.tet_grain[t]) << t;
    ASSERT_EQ(mineral[t], b.ref.tets.mineral[t]) << t;
    ASSERT_DOUBLE_EQ(b.m.laws[b.m.tet_material[t]].young, b.ref.tets.youngs_modulus[t]) << t;
    ASSERT_DOUBLE_EQ(b.m.laws[b.m.tet_material[t]].rho, b.ref.tets.density[t]) << t;
    ASSERT_EQ(zone[t] == 0, b.ref.tet_grain[t] >= 0) << t;
    micro += zone[t] == 0;
  }
  EXPECT_GT(micro, 0);
  EXPECT_LT(micro, b.m.topo.tet_count());
}

TEST(GraniteBlock, JointsTakeTheRowOfTheirRoleAndFlawsTheirMicrocrackRow) {
  const Built b = build();
  const std::vector<uint8_t> role = joint_role_labels(b.m), flaw = joint_flaw_labels(b.m, role);
  int counts[kJointRoleCount] = {0, 0, 0, 0, 0}, flaws = 0;
  for (int32_t j = 0; j < b.m.topo.joint_count(); ++j) {
    ASSERT_EQ(role[j], b.ref.joints.role[j]) << j;
    ASSERT_EQ(flaw[j], b.ref.joints.flaw[j]) << j;
    const JointProps want = granite_joint_props(b.ref, b.m.topo.joint_tets, j);
    const JointProps& got = b.m.joint_props[b.m.joint_prop[j]];
    ASSERT_DOUBLE_EQ(got.tensile_strength, want.tensile_strength) << j;
    ASSERT_DOUBLE_EQ(got.cohesion, want.cohesion) << j;
    ASSERT_DOUBLE_EQ(got.g_ic, want.g_ic) << j;
    ASSERT_DOUBLE_EQ(got.normal_penalty, want.normal_penalty) << j;
    ++counts[role[j]];
    flaws += flaw[j];
  }
  for (int r = 0; r < kJointRoleCount; ++r) EXPECT_GT(counts[r], 0) << joint_role_name(static_cast<JointRole>(r));
  EXPECT_NEAR(static_cast<double>(flaws) / (counts[0] + counts[1] + counts[2]), 0.25, 0.005);
  EXPECT_THAT(b.gb.summary, HasSubstr("vtu_legend:"));
}

TEST(GraniteBlock, JetFieldIsShiftedOntoTheTargetedAxis) {
  const Built b = build();
  ASSERT_TRUE(b.gb.enabled);
  EXPECT_DOUBLE_EQ(b.gb.jet_axis[0], b.ref.jet.x);
  EXPECT_DOUBLE_EQ(b.gb.jet_offset[0], b.ref.jet.x - 0.2e-3);
  EXPECT_DOUBLE_EQ(b.gb.jet_offset[1], b.ref.jet.y + 0.1e-3);
  // The targeted axis is on a quartz grain (jet_target_test covers the targeting itself).
  const double top[3] = {b.ref.jet.x, b.ref.jet.y, -1e-9};
  EXPECT_EQ(b.ref.microstructure.grain_mineral[b.ref.microstructure.locate(top)],
            b.s.granite.library.mineral_index("quartz"));
  const PressureLoad* jet = nullptr;
  for (const auto& l : b.m.loads)
    if (l.name == "jet") jet = &l;
  ASSERT_NE(jet, nullptr);
  // The shifted field is the distance to the targeted axis: 0 there, |d| at the table's axis.
  const double pts[6] = {b.ref.jet.x, b.ref.jet.y, 0.0, 0.2e-3, -0.1e-3, 0.0};
  double p[2];
  jet->field(pts, 2, 0.0, p);
  EXPECT_NEAR(p[0], 0.0, 1e-15);
  EXPECT_NEAR(p[1], std::hypot(b.gb.jet_offset[0], b.gb.jet_offset[1]), 1e-15);
  FdemSettings s = b.s;
  shift_crater_path(s, b.gb);
  EXPECT_DOUBLE_EQ(s.crater.path_origin[0], b.ref.jet.x);
  EXPECT_DOUBLE_EQ(s.crater.path_origin[1], b.ref.jet.y);
}

TEST(GraniteBlock, HomogeneousModelsHaveMacroLabels) {
  FdemSettings s = parse(case_text());
  s.granite_enabled = false;
  const Model m = build_model(s, make_mesh(s.mesh), [](const double*, std::size_t n, double, double* p) {
    for (std::size_t i = 0; i < n; ++i) p[i] = 0.0;
  });
  for (uint8_t r : joint_role_labels(m)) ASSERT_EQ(r, static_cast<uint8_t>(JointRole::Macro));
  for (int32_t k : tet_mineral_labels(m)) ASSERT_EQ(k, -1);
  for (uint8_t r : crater_joint_roles(m)) ASSERT_EQ(r, 3);  // the crater books' `macro`
}

// The crater books count a broken joint by its granite role, a DI flaw as `flaw` first
// (crater.yaml broken_{intra_grain,grain_boundary,flaw,macro}).
TEST(GraniteBlock, CraterRolesFollowTheGraniteRolesAndFlaws) {
  const Built b = build();
  const std::vector<uint8_t> role = joint_role_labels(b.m), flaw = joint_flaw_labels(b.m, role);
  const std::vector<uint8_t> crater = crater_joint_roles(b.m);
  int n[kJointRoles] = {0, 0, 0, 0};
  for (int32_t j = 0; j < b.m.topo.joint_count(); ++j) {
    const auto r = static_cast<JointRole>(role[j]);
    const uint8_t want = flaw[j] ? 2 : r == JointRole::IntraGrain ? 0 : is_microstructure_role(r) ? 1 : 3;
    ASSERT_EQ(crater[j], want) << j;
    ++n[crater[j]];
  }
  for (int k = 0; k < kJointRoles; ++k) EXPECT_GT(n[k], 0) << kJointRoleNames[k];
}

}  // namespace
}  // namespace jetgroove::fdem
