// Test rig for one 6-node joint: a right triangle in a rotated frame, quasi-static drivers
// that move face B against a fixed face A and integrate the work done on the joint.
#pragma once
#include <array>
#include <cmath>

#include "fdem/joints/joint_element.hpp"

namespace jetgroove::fdem::test {

using Vec3 = std::array<double, 3>;
using Mat3 = std::array<Vec3, 3>;

inline Vec3 mat_vec(const Mat3& q, const Vec3& v) {
  return {q[0][0] * v[0] + q[0][1] * v[1] + q[0][2] * v[2],
          q[1][0] * v[0] + q[1][1] * v[1] + q[1][2] * v[2],
          q[2][0] * v[0] + q[2][1] * v[1] + q[2][2] * v[2]};
}

// Rotation by angle [rad] about the axis a (normalised here), Rodrigues' formula.
inline Mat3 rotation(Vec3 a, double angle) {
  const double l = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  for (double& c : a) c /= l;
  const double c = std::cos(angle), s = std::sin(angle), t = 1.0 - c;
  return Mat3{Vec3{t * a[0] * a[0] + c, t * a[0] * a[1] - s * a[2], t * a[0] * a[2] + s * a[1]},
              Vec3{t * a[0] * a[1] + s * a[2], t * a[1] * a[1] + c, t * a[1] * a[2] - s * a[0]},
              Vec3{t * a[0] * a[2] - s * a[1], t * a[1] * a[2] + s * a[0], t * a[2] * a[2] + c}};
}

// Sidobre rows of PHYSICS.md section 4 with the default penalties 10 E.
inline JointProps macro_props() {
  return {8.9e6, 22.9e6, 1.08, 0.1, 1.0, 10 * 67.3e9, 10 * 67.3e9};
}
inline JointProps feldspar_props() {
  return {16.88e6, 94.45e6, 1.1066, 5.80, 17.50, 10 * 45.55e9, 10 * 45.55e9};
}

// Face A: local (0,0,0), (L,0,0), (0,L,0) (counter-clockwise about the local +z normal), then
// rotated by q and shifted; face B = face A + q * (local gap), the same gap at all 3 nodes
// unless node_gap is used.
struct JointRig {
  double side = 1e-3;  // triangle leg L [m]
  Mat3 q = rotation({0.3, -0.5, 0.8}, 0.7);
  Vec3 shift = {0.2, -0.1, 0.05};  // [m]

  double area() const { return 0.5 * side * side; }
  Vec3 normal() const { return mat_vec(q, {0, 0, 1}); }
  Vec3 local_to_global(const Vec3& v) const { return mat_vec(q, v); }
  // Positions with a local gap g_i [m] at node pair i.
  std::array<double, 18> positions(const std::array<Vec3, 3>& gap_local) const {
    const Vec3 base[3] = {{0, 0, 0}, {side, 0, 0}, {0, side, 0}};
    std::array<double, 18> x{};
    for (int i = 0; i < 3; ++i) {
      const Vec3 a = mat_vec(q, base[i]);
      const Vec3 g = mat_vec(q, gap_local[i]);
      for (int k = 0; k < 3; ++k) {
        x[3 * i + k] = a[k] + shift[k];
        x[9 + 3 * i + k] = a[k] + shift[k] + g[k];
      }
    }
    return x;
  }
  std::array<double, 18> positions(const Vec3& gap_local) const {
    return positions({gap_local, gap_local, gap_local});
  }
};

// Quasi-static driver: evaluates the joint at a sequence of configurations and integrates the
// work done ON the joint (minus the nodal forces it exerts) with the trapezoidal rule.
struct JointDriver {
  JointProps props;
  double h;  // [m]
  JointRig rig;
  JointPointState st[kJointPoints] = {kIntactJointPoint, kIntactJointPoint, kIntactJointPoint};
  std::array<double, 18> x{}, f{};
  double work = 0.0;             // [J]
  double kernel_dissipated = 0.0;  // sum of JointEval::dissipated [J]
  JointEval ev{0.0, 0.0};

  JointDriver(const JointProps& p, double h_) : props(p), h(h_) {
    x = rig.positions(Vec3{0, 0, 0});
    joint_forces(x.data(), h, props, st, f.data(), &ev);
  }
  void go_to(const std::array<double, 18>& xn) {
    std::array<double, 18> fn{};
    joint_forces(xn.data(), h, props, st, fn.data(), &ev);
    for (int i = 0; i < 18; ++i) work -= 0.5 * (f[i] + fn[i]) * (xn[i] - x[i]);
    kernel_dissipated += ev.dissipated;
    x = xn;
    f = fn;
  }
  void go_to_gap(const Vec3& gap_local) { go_to(rig.positions(gap_local)); }
  // Traction that face A exerts on face B, in local components (normal: tension positive).
  Vec3 traction_local() const {
    Vec3 fb{0, 0, 0};
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) fb[k] += f[9 + 3 * i + k];
    // local = q^T global; traction opposes the gap, so tension = -(f_B . n) / A.
    Vec3 loc{0, 0, 0};
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) loc[r] -= rig.q[k][r] * fb[k] / rig.area();
    return loc;
  }
  double normal_traction() const { return traction_local()[2]; }
  double shear_traction() const {
    const Vec3 t = traction_local();
    return std::hypot(t[0], t[1]);
  }
  // Energy dissipated so far, per area [J/m2]: work in minus energy still stored.
  double dissipated_per_area() const { return (work - ev.elastic_energy) / rig.area(); }
  bool broken() const {
    for (const auto& s : st)
      if (s.status != JointStatus::Broken) return false;
    return true;
  }
};

}  // namespace jetgroove::fdem::test
