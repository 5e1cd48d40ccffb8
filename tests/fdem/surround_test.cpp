// fdem.mesh.surround: jointed (issue 9 point 5). Tets outside the fracturable box become
// discrete with joints that never break: under a uniform top pressure the block is softer than
// with the continuum surround only by those joints' penalty compliance, and under a sudden
// load that breaks joints, no surround joint softens while the same joints with the Macro
// strength do.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "common/config.hpp"
#include "common/error.hpp"
#include "fdem/model_builder.hpp"
#include "fdem/simulation.hpp"
#include "fdem_test_util.hpp"

namespace jetgroove::fdem {
namespace {

constexpr double kH = 1e-3;   // cell size [m]
constexpr int kN = 4;         // cells per side
constexpr double kE = 50e9;   // [Pa]
constexpr double kP = 20e6;   // top pressure [Pa]

// kN^3 Kuhn cells, base fixed, uniform pressure on zmax, no gravity; the fracturable box is
// `zone` [m] (absent: everything fracturable).
FdemSettings block_settings(bool jointed_surround, bool has_zone, Box3 zone, double strength) {
  FdemSettings s;
  s.mesh.has_fracturable_box = has_zone;
  s.mesh.fracturable = zone;
  s.mesh.jointed_surround = jointed_surround;
  s.material = {2600.0, kE, 0.25, 0.0};
  s.joints = {strength, 2.0 * strength, 0.5, 1e-3 * strength / 1e6, 1e-2 * strength / 1e6, 10.0, 10.0};
  s.loads.gravity = {0, 0, 0};
  s.loads.constraints = {{"zmin", "xyz"}};
  s.loads.pressures = {{"zmax", kP, {}, {}}};
  return s;
}

Model block_model(const FdemSettings& s) {
  return build_model(s, testing::structured_box(kN, kN, kN, kN * kH, kN * kH, kN * kH));
}

bool in_surround(const Topology& t, int32_t tet, const Box3& zone) {
  double c[3] = {0, 0, 0};
  for (int a = 0; a < 4; ++a)
    for (int k = 0; k < 3; ++k) c[k] += 0.25 * t.x0[3 * t.tet_nodes[4 * tet + a] + k];
  return !zone.contains(c);
}

// Area-weighted mean vertical displacement of the top face [m]: p A u_mean is the load's work.
double top_displacement(const Simulation& sim) {
  const Topology& t = sim.model().topo;
  double sum = 0.0, area = 0.0;
  for (int32_t f : faces_on_plane(t, 2, kN * kH, 1e-12)) {
    const int32_t* n = &t.face_nodes[3 * f];
    const double* a = &t.x0[3 * n[0]];
    const double* b = &t.x0[3 * n[1]];
    const double* c = &t.x0[3 * n[2]];
    const double ab[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, ac[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double af = 0.5 * std::abs(ab[0] * ac[1] - ab[1] * ac[0]);  // the face is horizontal
    double u = 0.0;
    for (int k = 0; k < 3; ++k) u += (sim.x()[3 * n[k] + 2] - t.x0[3 * n[k] + 2]) / 3.0;
    sum += af * u;
    area += af;
  }
  return sum / area;
}

// Uniform-stress estimate of the extra top settlement from the joints of rows >= first_row:
// under sigma_zz = -p a joint of area A, normal n and length h stores
// A h p^2 (n_z^4 / p_n + n_z^2 (1 - n_z^2) / p_t) / 2, and the load's extra work p A_top du / 2
// equals the sum (Clapeyron), so du = p sum(A h (...)) / A_top [m].
double joint_settlement_estimate(const Model& m, int32_t first_row) {
  const Topology& t = m.topo;
  double sum = 0.0;
  for (int32_t j = 0; j < t.joint_count(); ++j) {
    if (m.joint_prop[j] < first_row) continue;
    const double* a = &t.x0[3 * t.joint_nodes[6 * j]];
    const double* b = &t.x0[3 * t.joint_nodes[6 * j + 1]];
    const double* c = &t.x0[3 * t.joint_nodes[6 * j + 2]];
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    const double nz2 = n[2] * n[2] / (len * len);
    const JointProps& p = m.joint_props[m.joint_prop[j]];
    sum += 0.5 * len * m.joint_h[j] * (nz2 * nz2 / p.normal_penalty + nz2 * (1.0 - nz2) / p.tangential_penalty);
  }
  return kP * sum / (kN * kH * kN * kH);
}

double static_top_displacement(Model m) {
  Simulation sim(std::move(m), testing::quiet_solver());
  sim.equilibrate({true, 0.0, 1e-10, 1e-2, 0.0});
  return top_displacement(sim);
}

TEST(JointedSurround, TopSettlementExceedsTheContinuumOnlyByTheJointCompliance) {
  // Zone: the central column of the top half; the rest (80 % of the tets) is the surround.
  const Box3 zone{{kH, kH, 2 * kH}, {3 * kH, 3 * kH, kN * kH}};
  const Model mc = block_model(block_settings(false, true, zone, 1e9));
  const Model mj = block_model(block_settings(true, true, zone, 1e9));
  ASSERT_EQ(mc.topo.tet_count(), mj.topo.tet_count());
  int32_t surround_tets = 0, surround_joints = 0;
  for (int32_t t = 0; t < mj.topo.tet_count(); ++t) surround_tets += in_surround(mj.topo, t, zone);
  const int32_t row = static_cast<int32_t>(mj.joint_props.size()) - 1;  // the surround row is last
  for (int32_t j = 0; j < mj.topo.joint_count(); ++j) {
    const bool both = in_surround(mj.topo, mj.topo.joint_tets[2 * j], zone) &&
                      in_surround(mj.topo, mj.topo.joint_tets[2 * j + 1], zone);
    EXPECT_EQ(mj.joint_prop[j] == row, both) << "joint " << j;
    surround_joints += both;
  }
  // Every surround tet owns its 4 nodes; the zone and its interface joints are the same.
  EXPECT_GT(mj.topo.n_nodes, mc.topo.n_nodes);
  EXPECT_EQ(mj.topo.n_nodes, 4 * mj.topo.tet_count());
  EXPECT_EQ(mj.topo.joint_count() - surround_joints, mc.topo.joint_count());
  EXPECT_GE(mj.joint_props[row].tensile_strength, 1e20);
  EXPECT_EQ(mj.joint_props[row].normal_penalty, 10.0 * kE);

  const double est = joint_settlement_estimate(mj, row);
  const double uc = static_top_displacement(mc), uj = static_top_displacement(mj);
  const double du = uc - uj;  // the jointed block settles further (u < 0 downwards)
  std::printf("surround tets %d, surround joints %d: top settlement continuum %.6e m, jointed %.6e m, "
              "difference %.4e m, uniform-stress joint estimate %.4e m (ratio %.3f); tet compliance "
              "scale p L / E = %.4e m\n",
              surround_tets, surround_joints, -uc, -uj, du, est, du / est, kP * kN * kH / kE);
  // The difference is the joints' compliance: the uniform-stress estimate within 10 %. Its
  // error is the non-uniform stress: the fixed base restrains the Poisson expansion over the
  // bottom cell layer (1 of kN = 4), which changes the joint tractions there by ~nu / (1 - nu)
  // = 1/3, i.e. ~8 % of the sum (measured ratio printed above). Per joint layer the joints
  // add h / p_n = h / (10 E) to the tets' h / E; the Kuhn cells have several joint layers per
  // cell height, hence a settlement ~25 % larger than the continuum's.
  EXPECT_GT(du, 0.0);
  EXPECT_NEAR(du / est, 1.0, 0.1);
}

TEST(JointedSurround, SurroundJointsNeverSoftenUnderALoadThatBreaksZoneJoints) {
  // Zone: the top half. Weak joints (T = 1 MPa) under a sudden 20 MPa: the wave breaks joints
  // everywhere when every joint has the Macro row (control), but none in the jointed surround.
  const Box3 zone{{0, 0, 2 * kH}, {kN * kH, kN * kH, kN * kH}};
  const auto run = [&](bool has_zone) {
    SolverSettings ss = testing::quiet_solver();
    ss.audit_tolerance = 1e9;  // brittle joints under a sudden load: the energy is not the point here
    Simulation sim(block_model(block_settings(true, has_zone, zone, 1e6)), ss);
    for (int s = 0; s < 1500; ++s) sim.step();
    return std::make_pair(sim.joint_damage(), sim.model());
  };
  const auto [d_surround, m_surround] = run(true);
  const auto [d_control, m_control] = run(false);
  ASSERT_EQ(m_surround.topo.joint_count(), m_control.topo.joint_count());  // same topology
  int32_t zone_damaged = 0, surround_damaged = 0, control_below_damaged = 0, surround_joints = 0;
  for (int32_t j = 0; j < m_surround.topo.joint_count(); ++j) {
    const bool below = in_surround(m_surround.topo, m_surround.topo.joint_tets[2 * j], zone) &&
                       in_surround(m_surround.topo, m_surround.topo.joint_tets[2 * j + 1], zone);
    surround_joints += below;
    (below ? surround_damaged : zone_damaged) += d_surround[j] > 0.0;
    control_below_damaged += below && d_control[j] > 0.0;
  }
  std::printf("surround joints %d: damaged zone joints %d, damaged surround joints %d; with the Macro "
              "row there: %d damaged\n", surround_joints, zone_damaged, surround_damaged, control_below_damaged);
  EXPECT_GT(zone_damaged, 0);
  EXPECT_GT(control_below_damaged, 0) << "the load must be able to break joints in the surround";
  EXPECT_EQ(surround_damaged, 0);
}

// The two issue-9 switches in the case block: defaults are the skips; other values parse;
// an unknown value is rejected with its place.
TEST(SkipSwitches, ParseFromTheFdemBlock) {
  const std::string base = R"(fdem:
  mesh: {source: box, domain: [-2e-3, -2e-3, -2e-3, 2e-3, 2e-3, 0], h_coarse: 1 mm, fracturable: [-1e-3, -1e-3, -1e-3, 1e-3, 1e-3, 0]SURROUND}
  material: {density: 2630, youngs_modulus: 67.3 GPa, poisson_ratio: 0.27}
  joints: {tensile_strength: 8.9 MPa, cohesion: 22.9 MPa, tan_phi: 1.08, g_ic: 0.1, g_iic: 1}
  time: {end_time: 2e-7}
  loads: {constraints: [{faces: zmin}], jet: true}
  fracture: {removal_policy: isolated}
  contact: {enabled: trueCANDIDATES}
)";
  const auto parse = [&](const std::string& surround, const std::string& candidates) {
    std::string text = base;
    text.replace(text.find("SURROUND"), 8, surround);
    text.replace(text.find("CANDIDATES"), 10, candidates);
    const common::KeySpec root = common::KeySpec::map("case", "test case", {fdem_schema()});
    return parse_fdem_settings(common::Config::parse(text, "case.yaml", root).root().map("fdem"));
  };
  const FdemSettings d = parse("", "");
  EXPECT_FALSE(d.mesh.jointed_surround);
  EXPECT_FALSE(d.fracture.all_contact_candidates);
  const FdemSettings o = parse(", surround: jointed", ", candidates: all");
  EXPECT_TRUE(o.mesh.jointed_surround);
  EXPECT_TRUE(o.fracture.all_contact_candidates);
  EXPECT_FALSE(parse(", surround: continuum", ", candidates: free_faces").mesh.jointed_surround);
  try {
    parse(", surround: jointd", "");
    ADD_FAILURE() << "an unknown surround must be rejected";
  } catch (const common::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("case.yaml:2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse("", ", candidates: some"), common::ConfigError);
}

}  // namespace
}  // namespace jetgroove::fdem
