// Brazilian-disc machinery on a tiny coarse disc: the platen force against a hand value, the
// first-crack locator on hand-set joint states, and one short run whose strength is the
// formula applied to the curve's own maximum (the physics figures are the documented study,
// docs/validation.md "Granite").
#include "fdem/brazilian.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "fdem/model_builder.hpp"

namespace jetgroove::fdem {
namespace {

BrazilianRun tiny_run() {
  BrazilianRun r;
  r.label = "tiny";
  r.material_file = "cases/materials/sidobre.yaml";
  r.library = load_material_library(r.material_file);
  r.spec.diameter = 0.01;
  r.spec.thickness = 0.005;
  r.spec.mesh_size = 0.001;  // D / 10, the coarsest allowed
  r.spec.platen_speed = 2.0;
  r.spec.ramp_time = 2e-6;
  r.spec.contact_width = 0.002;
  r.spec.max_displacement = 2e-4;
  return r;
}

TEST(BrazilianDisc, PlatenForceOfOneFlatFace) {
  // One face in the plane y = 1 mm with outward normal +y, area 2 mm^2, 0.01 mm into a cushion
  // of 1e12 Pa/m: F = k delta A = 1e12 * 1e-5 * 2e-6 = 20 N (uniform penetration: exact).
  Topology t;
  t.n_nodes = 3;
  t.x0 = {0, 1e-3, 0, 0, 1e-3, 2e-3, 2e-3, 1e-3, 0};  // (e1 x e2)_y = +4e-6: outward +y
  t.face_nodes = {0, 1, 2};
  EXPECT_NEAR(platen_force(t, t.x0.data(), {0}, 1e12, 0.99e-3, 1), 20.0, 1e-9);
  EXPECT_EQ(platen_force(t, t.x0.data(), {0}, 1e12, 1.01e-3, 1), 0.0);  // no contact
}

TEST(BrazilianDisc, FirstCrackIsTheMeanOfTheBrokenJoints) {
  const DiscModel d = build_disc_model(tiny_run());
  const Topology& t = d.model.topo;
  std::vector<JointPointState> st(kJointPoints * t.joint_count(), JointPointState{});
  EXPECT_FALSE(locate_first_crack(t, st, 1e-6, 0.01).found);
  // Break the joint nearest the centre and the one nearest (0, 4.8 mm): mean y ~ 2.4 mm > D/6.
  auto nearest = [&](double x, double y) {
    int32_t best = 0;
    double d2 = 1e300;
    for (int32_t j = 0; j < t.joint_count(); ++j) {
      const double* p = &t.x0[3 * t.joint_nodes[6 * j]];
      const double e = (p[0] - x) * (p[0] - x) + (p[1] - y) * (p[1] - y);
      if (e < d2) d2 = e, best = j;
    }
    return best;
  };
  const int32_t a = nearest(0, 0), b = nearest(0, 0.0048);
  st[kJointPoints * a + 1].status = JointStatus::Broken;
  FirstCrack c = locate_first_crack(t, st, 2e-6, 0.01);
  ASSERT_TRUE(c.found);
  EXPECT_EQ(c.joints, 1);
  EXPECT_TRUE(c.central);
  EXPECT_LT(std::hypot(c.x, c.y), 1e-3);  // within a tet size of the centre
  st[kJointPoints * b].status = JointStatus::Broken;
  c = locate_first_crack(t, st, 2e-6, 0.01);
  EXPECT_EQ(c.joints, 2);
  EXPECT_FALSE(c.central);
}

TEST(BrazilianDisc, DiscModelHasTwoCushionedPlatensAndAHalfThickness) {
  const BrazilianRun run = tiny_run();
  const DiscModel d = build_disc_model(run);
  EXPECT_DOUBLE_EQ(d.model_thickness, 0.0025);
  EXPECT_DOUBLE_EQ(d.force_scale, 2.0);
  ASSERT_GE(d.model.loads.size(), 2u);
  EXPECT_EQ(d.model.loads[d.model.loads.size() - 2].name, "platen_top");
  EXPECT_EQ(d.model.loads.back().name, "platen_bottom");
  const double p_ref = 0.5 * M_PI * 0.01 * 0.005 * 8.9e6;
  EXPECT_DOUBLE_EQ(d.cushion, cushion_stiffness(p_ref, 0.01, 0.005, 0.002));
  for (int32_t k : tet_mineral_labels(d.model)) ASSERT_EQ(k, -1);  // homogeneous Macro
}

TEST(BrazilianDisc, ShortRunStrengthIsTheFormulaOfThePeak) {
  const BrazilianRun run = tiny_run();
  const BrazilianResult r = run_brazilian(run, {});
  ASSERT_FALSE(r.force.empty());
  const double pmax = *std::max_element(r.force.begin(), r.force.end());
  EXPECT_DOUBLE_EQ(r.peak_force, pmax);
  EXPECT_DOUBLE_EQ(r.strength, 2.0 * pmax / (M_PI * 0.01 * 0.005));
  EXPECT_GT(r.peak_force, 0.0);
  EXPECT_FALSE(r.stop_reason.empty());
  // The force follows the cushion: zero before contact builds up, positive afterwards.
  EXPECT_LT(r.force.front(), 1e-3 * pmax);
}

}  // namespace
}  // namespace jetgroove::fdem
