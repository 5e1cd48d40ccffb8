// Patch test and rigid-rotation test of the constant-strain tetrahedron (issue 5, acceptance 1).
#include "fdem/tet_kernel.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "fdem/joint_kernel.hpp"
#include "fdem/model.hpp"
#include "fdem_test_util.hpp"

namespace jetgroove::fdem {
namespace {

struct Fixture {
  Model m;
  std::vector<double> x, v, f, visc;
  explicit Fixture(bool jointed) {
    TetMesh mesh = testing::structured_box(3, 3, 3, 0.3, 0.3, 0.3);
    // perturb interior nodes so the patch is irregular
    for (int32_t i = 0; i < mesh.node_count(); ++i) {
      double* p = &mesh.x[3 * i];
      bool interior = true;
      for (int d = 0; d < 3; ++d) interior = interior && p[d] > 1e-9 && p[d] < 0.3 - 1e-9;
      if (interior)
        for (int d = 0; d < 3; ++d) p[d] += 0.02 * std::sin(7.0 * i + 3.0 * d);
    }
    std::vector<uint8_t> zone(mesh.tet_count(), jointed ? 0 : 1);
    m.topo = build_topology(mesh, zone);
    m.laws = {make_tet_law(2600.0, 50e9, 0.25)};
    m.joint_props = {{10e6, 20e6, 1.0, 10.0, 30.0, 500e9, 500e9}};
    finish_model(m);
    v.assign(3 * m.topo.n_nodes, 0.0);
    f.assign(12 * m.topo.tet_count(), 0.0);
    visc.assign(m.topo.tet_count(), 0.0);
  }
  // x = A X + b for every node
  void map(const double A[9], const double b[3]) {
    x.resize(m.topo.x0.size());
    for (int32_t i = 0; i < m.topo.n_nodes; ++i)
      for (int r = 0; r < 3; ++r)
        x[3 * i + r] = b[r] + A[3 * r] * m.topo.x0[3 * i] + A[3 * r + 1] * m.topo.x0[3 * i + 1] +
                       A[3 * r + 2] * m.topo.x0[3 * i + 2];
  }
  TetKernelView view() {
    TetKernelView k = model_tet_view(m);
    k.x = x.data();
    k.v = v.data();
    k.f_slot = f.data();
    k.visc_work = visc.data();
    return k;
  }
};

// Independent reference: Cauchy stress of St Venant-Kirchhoff for a given F, by Eigen-free
// direct formulas (sigma = F S F^T / J).
std::array<double, 6> svk_cauchy(const double F[9], const TetLaw& l) {
  double E[9], S[9], sig[9];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double c = 0;
      for (int k = 0; k < 3; ++k) c += F[3 * k + i] * F[3 * k + j];
      E[3 * i + j] = 0.5 * (c - (i == j));
    }
  const double tr = E[0] + E[4] + E[8];
  for (int i = 0; i < 9; ++i) S[i] = 2 * l.mu * E[i] + (i % 4 == 0 ? l.lambda * tr : 0.0);
  const double J = F[0] * (F[4] * F[8] - F[5] * F[7]) - F[1] * (F[3] * F[8] - F[5] * F[6]) +
                   F[2] * (F[3] * F[7] - F[4] * F[6]);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double s = 0;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) s += F[3 * i + a] * S[3 * a + b] * F[3 * j + b];
      sig[3 * i + j] = s / J;
    }
  return {sig[0], sig[4], sig[8], sig[1], sig[5], sig[2]};
}

TEST(TetKernel, PatchTestLinearFieldGivesExactUniformStress) {
  Fixture fx(false);
  const double A[9] = {1.002, 0.0005, -0.0003, 0.0004, 0.9985, 0.0007, -0.0002, 0.0006, 1.001};
  const double b[3] = {0.01, -0.02, 0.03};
  fx.map(A, b);
  TetKernelView k = fx.view();
  std::vector<double> s6(6 * k.n_tets);
  tet_cauchy_stress(k, s6.data());
  const auto ref = svk_cauchy(A, fx.m.laws[0]);
  double scale = 0;
  for (double r : ref) scale = std::max(scale, std::abs(r));
  double worst = 0;
  for (int32_t t = 0; t < k.n_tets; ++t)
    for (int c = 0; c < 6; ++c) worst = std::max(worst, std::abs(s6[6 * t + c] - ref[c]) / scale);
  EXPECT_LT(worst, 1e-10) << "stress must equal the constitutive law for F = A in every tet";
  // Interior nodes of the conforming patch are in equilibrium.
  tet_forces(k, 0.0);
  const Topology& tp = fx.m.topo;
  double fmax = 0, imb = 0;
  for (double v : fx.f) fmax = std::max(fmax, std::abs(v));
  for (int32_t i = 0; i < tp.n_nodes; ++i) {
    const double* p = &tp.x0[3 * i];
    bool interior = true;
    for (int d = 0; d < 3; ++d) interior = interior && p[d] > 1e-9 && p[d] < 0.3 - 1e-9;
    if (!interior) continue;
    double s[3] = {0, 0, 0};
    for (int32_t q = tp.tet_inc.offset[i]; q < tp.tet_inc.offset[i + 1]; ++q)
      for (int d = 0; d < 3; ++d) s[d] += fx.f[3 * tp.tet_inc.slot[q] + d];
    for (int d = 0; d < 3; ++d) imb = std::max(imb, std::abs(s[d]));
  }
  EXPECT_LT(imb / fmax, 1e-10);
}

TEST(TetKernel, RigidRotationGivesNoStressContinuumAndJointed) {
  for (bool jointed : {false, true}) {
    Fixture fx(jointed);
    // 90 degrees about the axis (1, 1, 1)/sqrt(3) composed with 90 about z: a general rotation
    const double c = 0.0, s = 1.0;
    const double u[3] = {1 / std::sqrt(3.0), 1 / std::sqrt(3.0), 1 / std::sqrt(3.0)};
    double R[9];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        const double cross = (i == j) ? 0.0 : ((j == (i + 1) % 3) ? -u[3 - i - j] : u[3 - i - j]);
        R[3 * i + j] = c * (i == j) + (1 - c) * u[i] * u[j] + s * cross;
      }
    const double b[3] = {1.0, -2.0, 0.5};
    fx.map(R, b);
    TetKernelView k = fx.view();
    std::vector<double> s6(6 * k.n_tets);
    tet_cauchy_stress(k, s6.data());
    double worst = 0;
    for (double v : s6) worst = std::max(worst, std::abs(v));
    EXPECT_LT(worst, 1e-8 * fx.m.laws[0].young) << "jointed=" << jointed;
    tet_forces(k, 0.0);
    double fmax = 0;
    for (double v : fx.f) fmax = std::max(fmax, std::abs(v));
    // forces from the residual stress only: |f| ~ sigma * h^2
    EXPECT_LT(fmax, 1e-8 * fx.m.laws[0].young * 0.01);
    if (jointed) {
      ASSERT_GT(fx.m.topo.joint_count(), 0);
      std::vector<double> fj(18 * fx.m.topo.joint_count()), diss(fx.m.topo.joint_count(), 0.0);
      std::vector<JointPointState> st(kJointPoints * fx.m.topo.joint_count(), kIntactJointPoint);
      JointKernelView jk{fx.m.topo.joint_count(), fx.m.topo.joint_nodes.data(), fx.m.joint_h.data(),
                         fx.m.joint_prop.data(), fx.m.joint_props.data(), fx.x.data(), st.data(),
                         fj.data(), diss.data(), nullptr};
      joint_forces_all(jk);
      double jmax = 0;
      for (double v : fj) jmax = std::max(jmax, std::abs(v));
      EXPECT_LT(jmax, 1e-8 * fx.m.laws[0].young * 0.01);
    }
  }
}

// The joint kernel's intact fast path (no law branches, no state writes, face-B half only)
// against the element function joint_forces called per joint (the reference). The same
// formulas, but the compiler fuses multiply-adds differently in the two code paths, so they
// agree to round-off: 1e-13 of the joint's largest force (~500 ulp; a few ulp seen, plus the
// cancellation in the gaps). Exact: the element's face-A forces are the negatives of face B
// (what the node kernel relies on when it reads only face B), and the statuses. Independent
// per-node perturbations open the joints: amplitude 1e-10 m keeps every point elastic
// (sigma ~ k_n 1e-10 m ~ 2 kPa << T); 3e-6 m drives many past their strength.
TEST(JointKernel, IntactPathAndFallbackEqualTheElementFunction) {
  for (double amp : {1e-10, 3e-6}) {
    Fixture fx(true);
    const double A[9] = {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0}, b[3] = {0, 0, 0};
    fx.map(A, b);
    for (size_t i = 0; i < fx.x.size(); ++i) fx.x[i] += amp * std::sin(1.7 * double(i) + 0.3);
    const int32_t nj = fx.m.topo.joint_count();
    std::vector<double> fj(18 * size_t(nj), 0.0), diss(nj, 0.0), en(nj, 0.0);
    std::vector<JointPointState> st(kJointPoints * size_t(nj), kIntactJointPoint);
    JointKernelView jk{nj, fx.m.topo.joint_nodes.data(), fx.m.joint_h.data(),
                       fx.m.joint_prop.data(), fx.m.joint_props.data(), fx.x.data(), st.data(),
                       fj.data(), diss.data(), en.data()};
    joint_forces_all(jk);
    int softening = 0;
    for (int32_t j = 0; j < nj; ++j) {
      double xl[18], f[18];
      for (int a = 0; a < 6; ++a)
        for (int c = 0; c < 3; ++c) xl[3 * a + c] = fx.x[3 * fx.m.topo.joint_nodes[6 * j + a] + c];
      JointPointState rs[kJointPoints] = {kIntactJointPoint, kIntactJointPoint, kIntactJointPoint};
      JointEval ev{0.0, 0.0};
      joint_forces(xl, fx.m.joint_h[j], fx.m.joint_props[0], rs, f, &ev);
      double scale = 0.0;
      for (int i = 0; i < 18; ++i) scale = std::max(scale, std::abs(f[i]));
      for (int i = 0; i < 9; ++i) {
        ASSERT_NEAR(fj[18 * j + 9 + i], f[9 + i], 1e-13 * scale) << "joint " << j;
        ASSERT_EQ(-f[9 + i], f[i]) << "joint " << j << ": face A must be minus face B";
      }
      for (int g = 0; g < kJointPoints; ++g) {
        ASSERT_NEAR(st[3 * j + g].damage, rs[g].damage, 1e-13);
        ASSERT_NEAR(st[3 * j + g].shear_strength, rs[g].shear_strength,
                    1e-13 * fx.m.joint_props[0].cohesion);
        ASSERT_EQ(st[3 * j + g].status, rs[g].status);
        softening += rs[g].damage > 0.0;
      }
      ASSERT_NEAR(diss[j], ev.dissipated, 1e-13 * std::abs(ev.dissipated));
      ASSERT_NEAR(en[j], ev.elastic_energy, 1e-13 * std::abs(ev.elastic_energy));
    }
    if (amp > 1e-9) EXPECT_GT(softening, 0) << "the large perturbation must exercise the fallback";
    else EXPECT_EQ(softening, 0);
  }
}

// The two force layouts of the joint kernel (Topology, JointKernelView::compact) hold the
// same face-B forces bitwise, and the damaged flags the kernel maintains agree with the point
// states (mark_damaged_joints) after the law has raised D on some joints (amplitude as above).
TEST(JointKernel, CompactLayoutAndDamagedFlagsAgreeWithTheStates) {
  Fixture fx(true);
  const double A[9] = {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0}, b[3] = {0, 0, 0};
  fx.map(A, b);
  for (size_t i = 0; i < fx.x.size(); ++i) fx.x[i] += 3e-6 * std::sin(1.7 * double(i) + 0.3);
  const int32_t nj = fx.m.topo.joint_count();
  std::vector<double> f[2], diss[2];
  std::vector<JointPointState> st[2];
  std::vector<uint8_t> damaged[2];
  for (int k = 0; k < 2; ++k) {
    f[k].assign(18 * size_t(nj), 0.0);
    diss[k].assign(nj, 0.0);
    st[k].assign(kJointPoints * size_t(nj), kIntactJointPoint);
    damaged[k].assign(nj, 0);
    JointKernelView jk{nj, fx.m.topo.joint_nodes.data(), fx.m.joint_h.data(),
                       fx.m.joint_prop.data(), fx.m.joint_props.data(), fx.x.data(), st[k].data(),
                       f[k].data(), diss[k].data()};
    jk.damaged = damaged[k].data();
    jk.compact = k == 1;
    joint_forces_all(jk);
  }
  std::vector<uint8_t> expected(nj, 0);
  mark_damaged_joints(st[0].data(), nj, expected.data());
  int n_damaged = 0;
  for (int32_t j = 0; j < nj; ++j) {
    for (int i = 0; i < 9; ++i) ASSERT_EQ(f[0][18 * j + 9 + i], f[1][9 * j + i]) << "joint " << j;
    for (int k = 0; k < 2; ++k) ASSERT_EQ(damaged[k][j], expected[j]) << "joint " << j;
    n_damaged += expected[j];
  }
  EXPECT_GT(n_damaged, 0) << "the perturbation must raise D on some joints";
  EXPECT_LT(n_damaged, nj) << "and leave some intact";
}

}  // namespace
}  // namespace jetgroove::fdem
