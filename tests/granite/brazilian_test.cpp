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

TEST(BrazilianDisc, ArcJawOverlapsTheRimByUCosPhiWithinItsChord) {
  // A conforming jaw (radius R = 5 mm, chord 2.6 mm) moved by u: the rim point at angle phi
  // overlaps it by sqrt(R^2 + 2 R u cos(phi) + u^2) - R ~ u cos(phi); nothing outside the chord
  // or on the other side of the disc.
  const double r = 0.005, u = 1e-5;
  const Jaw top{JawShape::Arc, 1, r, 0.0013, 1e12}, bottom{JawShape::Arc, -1, r, 0.0013, 1e12};
  EXPECT_NEAR(top.penetration(0.0, r, u), u, 1e-18);
  EXPECT_NEAR(bottom.penetration(0.0, -r, u), u, 1e-18);
  const double phi = 0.2;
  EXPECT_NEAR(top.penetration(r * std::sin(phi), r * std::cos(phi), u), u * std::cos(phi), 1e-3 * u);
  EXPECT_EQ(top.penetration(0.0014, std::sqrt(r * r - 0.0014 * 0.0014), u), 0.0);  // beyond the chord
  EXPECT_EQ(top.penetration(0.0, -r, u), 0.0);
  EXPECT_EQ(top.penetration(0.0, r, 0.0), 0.0);  // no contact before the jaw moves
  // Force of a small face at the top of the rim: k u A, up to the extra overlap x^2 / (2 R) of its
  // points at |x| <= 1e-5 m, 1e-3 of u.
  Topology t;
  t.n_nodes = 3;
  t.x0 = {-1e-5, r, 0, -1e-5, r, 2e-5, 1e-5, r, 0};  // area 2e-10 m^2, outward normal +y
  t.face_nodes = {0, 1, 2};
  EXPECT_NEAR(platen_force(t, t.x0.data(), {0}, top, u), 1e12 * u * 2e-10, 1e-3 * 1e12 * u * 2e-10);
}

TEST(BrazilianDisc, ContactRefinementMakesTheLoadedEndsFiner) {
  // Mean edge length of the tets within 1 mm of a loaded end against those within 2 mm of the
  // centre: ~0.5 mm against ~1 mm when the contact size is 0.5 mm.
  BrazilianRun run = tiny_run();
  run.spec.contact_mesh_size = 0.0005;
  run.spec.jaws = JawShape::Arc;
  const DiscModel d = build_disc_model(run);
  const Topology& t = d.model.topo;
  double near_sum = 0, far_sum = 0;
  int near_n = 0, far_n = 0;
  for (int32_t e = 0; e < t.tet_count(); ++e) {
    double c[2] = {0, 0}, len = 0;
    for (int a = 0; a < 4; ++a) {
      const double* p = &t.x0[3 * t.tet_nodes[4 * e + a]];
      c[0] += 0.25 * p[0];
      c[1] += 0.25 * p[1];
      for (int b = a + 1; b < 4; ++b) {
        const double* q = &t.x0[3 * t.tet_nodes[4 * e + b]];
        len += std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2])) / 6;
      }
    }
    if (std::hypot(c[0], std::abs(c[1]) - 0.005) < 0.001) near_sum += len, ++near_n;
    if (std::hypot(c[0], c[1]) < 0.002) far_sum += len, ++far_n;
  }
  ASSERT_GT(near_n, 0);
  ASSERT_GT(far_n, 0);
  EXPECT_LT(near_sum / near_n, 0.7 * far_sum / far_n);
  // The arc jaws start at the outermost rim point inside their chord: the radius, less the sag
  // of a 0.5 mm chord (h^2 / 8R = 6 um).
  EXPECT_EQ(d.top.shape, JawShape::Arc);
  EXPECT_NEAR(d.top.start, 0.005, 1e-5);
  EXPECT_NEAR(d.bottom.start, 0.005, 1e-5);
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
