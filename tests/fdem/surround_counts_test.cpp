// The surround's counts (count_surround) on a Kuhn block against hand counts, and the fdem
// stage recording them in its manifest.yaml, read back from the run directory.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "common/config.hpp"
#include "common/manifest.hpp"
#include "coupling/table/boundary_table.hpp"
#include "fdem/model_builder.hpp"
#include "fdem/stage.hpp"
#include "fdem_test_util.hpp"

namespace jetgroove::fdem {
namespace {

constexpr double kH = 1e-3;  // cell size [m]

// 4 x 4 x 4 cells of 6 Kuhn tets (384 tets); the fracturable box is the 2 x 2 x 2 cells
// x, y in [1, 3] mm, z in [2, 4] mm (48 tets) at the top face.
FdemSettings block_settings(bool jointed_surround) {
  FdemSettings s;
  s.mesh.has_fracturable_box = true;
  s.mesh.fracturable = {{1 * kH, 1 * kH, 2 * kH}, {3 * kH, 3 * kH, 4 * kH}};
  s.mesh.jointed_surround = jointed_surround;
  s.material = {2600.0, 50e9, 0.25, 0.0};
  s.joints = {10e6, 20e6, 0.5, 0.01, 0.1, 10.0, 10.0};
  s.loads.gravity = {0, 0, 0};
  return s;
}

SurroundCounts counts(const FdemSettings& s) {
  return count_surround(s, build_model(s, testing::structured_box(4, 4, 4, 4 * kH, 4 * kH, 4 * kH)));
}

// Hand counts. A Kuhn cube has 6 internal triangles; a square between two cubes is 2 joints.
// Cube adjacencies: 3 * 4 * 4 * 3 = 144 in all, 12 inside the zone, 20 zone-surround (the
// zone's 24 squares less the 4 on the top face), so 112 surround-surround. 56 surround cubes.
constexpr int kSurroundTets = 6 * 56;                  // 336
constexpr int kSurroundJoints = 6 * 56 + 2 * 112;      // 560
constexpr int kInterfaceJoints = 2 * 20;               // 40
constexpr int kZoneJoints = 6 * 8 + 2 * 12;            // 72
constexpr int kAllJoints = 6 * 64 + 2 * 144;           // 672 = 560 + 40 + 72

TEST(SurroundCounts, JointedSurroundMatchesTheHandCount) {
  const SurroundCounts c = counts(block_settings(true));
  EXPECT_EQ(c.kind, "jointed");
  EXPECT_EQ(c.tets, kSurroundTets);
  EXPECT_EQ(c.nodes, 4 * kSurroundTets);  // discrete: every tet has its own 4 nodes
  EXPECT_EQ(c.joints, kSurroundJoints);
  EXPECT_EQ(c.interface_joints, kInterfaceJoints);
  EXPECT_EQ(c.model_tets, 384);
  EXPECT_EQ(c.model_nodes, 4 * 384);
  EXPECT_EQ(c.model_joints, kAllJoints);
  static_assert(kSurroundJoints + kInterfaceJoints + kZoneJoints == kAllJoints);
}

TEST(SurroundCounts, ContinuumSurroundSharesNodesAndHasOnlyInterfaceJoints) {
  const SurroundCounts c = counts(block_settings(false));
  EXPECT_EQ(c.kind, "continuum");
  EXPECT_EQ(c.tets, kSurroundTets);
  // The 5^3 grid nodes less the two that only zone cubes touch: (2, 2, 3) and (2, 2, 4) mm.
  EXPECT_EQ(c.nodes, 125 - 2);
  EXPECT_EQ(c.joints, 0);
  EXPECT_EQ(c.interface_joints, kInterfaceJoints);
  EXPECT_EQ(c.model_nodes, 123 + 4 * 48);
  EXPECT_EQ(c.model_joints, kInterfaceJoints + kZoneJoints);
}

TEST(SurroundCounts, NoFracturableBoxMeansNoSurround) {
  FdemSettings s = block_settings(true);
  s.mesh.has_fracturable_box = false;
  const SurroundCounts c = counts(s);
  EXPECT_EQ(c.kind, "none");
  EXPECT_EQ(c.tets, 0);
  EXPECT_EQ(c.model_joints, kAllJoints);
}

// The stage: a small gmsh box with a jointed surround; the manifest carries the counts of the
// model the stage built (the same settings built here again) and the kind.
const char* kCase = R"(fdem:
  mesh:
    source: box
    domain: [-2e-3, -2e-3, -2e-3, 2e-3, 2e-3, 0]
    h_coarse: 1 mm
    fracturable: [-1e-3, -1e-3, -1e-3, 1e-3, 1e-3, 0]
    surround: jointed
  material:
    density: 2630
    youngs_modulus: 67.3 GPa
    poisson_ratio: 0.27
  joints:
    tensile_strength: 8.9 MPa
    cohesion: 22.9 MPa
    tan_phi: 1.08
    g_ic: 0.1
    g_iic: 1
  time:
    end_time: 1e-7
  equilibrium:
    enabled: false
  loads:
    constraints:
      - faces: zmin
    jet: false
)";

common::KeySpec root() { return common::KeySpec::map("case", "test case", {fdem_schema()}); }

TEST(SurroundCounts, TheFdemStageRecordsThemInItsManifest) {
  const auto dir = std::filesystem::temp_directory_path() / "jetgroove_fdem_surround_manifest_test";
  std::filesystem::remove_all(dir);
  const auto cfg = common::Config::parse(kCase, "case.yaml", root());
  common::StageContext ctx;
  ctx.case_name = "test";
  ctx.run_dir = dir;
  ctx.config = &cfg;
  run_stage(ctx);
  const auto man = common::Manifest::read(dir / "fdem");
  ASSERT_TRUE(man.has_value());
  const FdemSettings s = parse_fdem_settings(cfg.root().map("fdem"));
  const SurroundCounts c = count_surround(s, build_model(s, make_mesh(s.mesh)));
  ASSERT_GT(c.tets, 0);
  ASSERT_GT(c.joints, 0);
  EXPECT_EQ(man->notes.at("surround"), "jointed");
  EXPECT_EQ(man->notes.at("surround_tets"), std::to_string(c.tets));
  EXPECT_EQ(man->notes.at("surround_nodes"), std::to_string(4 * c.tets));
  EXPECT_EQ(man->notes.at("surround_joints"), std::to_string(c.joints));
  EXPECT_EQ(man->notes.at("surround_interface_joints"), std::to_string(c.interface_joints));
  EXPECT_EQ(man->notes.at("model_tets"), std::to_string(c.model_tets));
  EXPECT_EQ(man->notes.at("model_nodes"), std::to_string(c.model_nodes));
  EXPECT_EQ(man->notes.at("model_joints"), std::to_string(c.model_joints));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace jetgroove::fdem
