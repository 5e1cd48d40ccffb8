// Constant-strain tetrahedron kernels (see tet_kernel.hpp). Hot loop: no allocation.
#include "fdem/tet_kernel.hpp"

#include <cmath>

#include "common/error.hpp"
#include "common/log.hpp"

namespace jetgroove::fdem {

TetLaw make_tet_law(double rho, double young, double poisson) {
  TetLaw l;
  l.rho = rho;
  l.young = young;
  l.poisson = poisson;
  l.lambda = young * poisson / ((1.0 + poisson) * (1.0 - 2.0 * poisson));
  l.mu = young / (2.0 * (1.0 + poisson));
  return l;
}

namespace {

inline double det3(const double a[9]) {
  return a[0] * (a[4] * a[8] - a[5] * a[7]) - a[1] * (a[3] * a[8] - a[5] * a[6]) +
         a[2] * (a[3] * a[7] - a[4] * a[6]);
}

// inv = a^-1 (row-major); returns det(a).
inline double inv3(const double a[9], double inv[9]) {
  const double d = det3(a);
  const double r = 1.0 / d;
  inv[0] = (a[4] * a[8] - a[5] * a[7]) * r;
  inv[1] = (a[2] * a[7] - a[1] * a[8]) * r;
  inv[2] = (a[1] * a[5] - a[2] * a[4]) * r;
  inv[3] = (a[5] * a[6] - a[3] * a[8]) * r;
  inv[4] = (a[0] * a[8] - a[2] * a[6]) * r;
  inv[5] = (a[2] * a[3] - a[0] * a[5]) * r;
  inv[6] = (a[3] * a[7] - a[4] * a[6]) * r;
  inv[7] = (a[1] * a[6] - a[0] * a[7]) * r;
  inv[8] = (a[0] * a[4] - a[1] * a[3]) * r;
  return d;
}

// Edge matrix [p1-p0 | p2-p0 | p3-p0] of a per-node array, row-major (row = component).
inline void edge_matrix(const double* a, const int32_t* n, double m[9]) {
  const double* p0 = a + 3 * n[0];
  for (int c = 0; c < 3; ++c) {
    const double* pc = a + 3 * n[c + 1];
    for (int k = 0; k < 3; ++k) m[3 * k + c] = pc[k] - p0[k];
  }
}

inline void matmul(const double a[9], const double b[9], double c[9]) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      c[3 * i + j] = a[3 * i] * b[j] + a[3 * i + 1] * b[3 + j] + a[3 * i + 2] * b[6 + j];
}

// Green strain E = (F^T F - I)/2 and St Venant-Kirchhoff S = lambda tr(E) I + 2 mu E.
inline void svk_stress(const double F[9], const TetLaw& law, double E[9], double S[9]) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      E[3 * i + j] = 0.5 * (F[i] * F[j] + F[3 + i] * F[3 + j] + F[6 + i] * F[6 + j] -
                            (i == j ? 1.0 : 0.0));
  const double tr = E[0] + E[4] + E[8];
  for (int i = 0; i < 9; ++i) S[i] = 2.0 * law.mu * E[i];
  S[0] += law.lambda * tr;
  S[4] += law.lambda * tr;
  S[8] += law.lambda * tr;
}

// Corner forces from a first Piola-Kirchhoff stress P: H = -V0 P Dm^-T, f0 = -(f1+f2+f3).
inline void scatter_piola(const double P[9], const double* dmi, double v0, double* f) {
  double s[3] = {0, 0, 0};
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < 3; ++k) {
      const double h = -v0 * (P[3 * k] * dmi[3 * c] + P[3 * k + 1] * dmi[3 * c + 1] +
                              P[3 * k + 2] * dmi[3 * c + 2]);
      f[3 * (c + 1) + k] += h;
      s[k] += h;
    }
  for (int k = 0; k < 3; ++k) f[k] -= s[k];
}

// Same as scatter_piola into zeroed slots, written directly (one pass over the 12 slots).
inline void store_piola(const double P[9], const double* dmi, double v0, double* f) {
  double s[3] = {0, 0, 0};
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < 3; ++k) {
      const double h = -v0 * (P[3 * k] * dmi[3 * c] + P[3 * k + 1] * dmi[3 * c + 1] +
                              P[3 * k + 2] * dmi[3 * c + 2]);
      f[3 * (c + 1) + k] = h;
      s[k] += h;
    }
  for (int k = 0; k < 3; ++k) f[k] = -s[k];
}

// Munjiza viscous stress sigma_d = eta D, D = sym(dF/dt F^-1); adds its forces to f and
// returns the dissipated power J V0 eta D:D [W].
inline double viscous_forces(const TetKernelView& k, int32_t t, const double F[9], double* f) {
  const int32_t* n = k.tet_nodes + 4 * t;
  const double* dmi = k.dm_inv + 9 * t;
  double vs[9], Fdot[9], Finv[9], L[9];
  edge_matrix(k.v, n, vs);
  matmul(vs, dmi, Fdot);
  const double J = inv3(F, Finv);
  matmul(Fdot, Finv, L);
  double D[9], dd = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      D[3 * i + j] = 0.5 * (L[3 * i + j] + L[3 * j + i]);
      dd += D[3 * i + j] * D[3 * i + j];
    }
  const double eta = k.eta[t];
  double Pd[9];  // J sigma_d F^-T
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      Pd[3 * i + j] = J * eta *
                      (D[3 * i] * Finv[3 * j] + D[3 * i + 1] * Finv[3 * j + 1] +
                       D[3 * i + 2] * Finv[3 * j + 2]);
  scatter_piola(Pd, dmi, k.volume[t], f);
  return J * k.volume[t] * eta * dd;
}

}  // namespace

void tet_deformation_gradient(const double* x, const int32_t* nodes, const double* dm_inv,
                              double F[9]) {
  double ds[9];
  edge_matrix(x, nodes, ds);
  matmul(ds, dm_inv, F);
}

TetGeometry make_tet_geometry(const Topology& topo) {
  const int32_t nt = topo.tet_count();
  TetGeometry g;
  g.dm_inv.resize(9 * static_cast<size_t>(nt));
  g.volume.resize(nt);
  g.h.resize(nt);
  for (int32_t t = 0; t < nt; ++t) {
    double dm[9];
    edge_matrix(topo.x0.data(), &topo.tet_nodes[4 * t], dm);
    const double det = inv3(dm, &g.dm_inv[9 * t]);
    if (!(det > 0.0))
      throw common::NumericsError(common::cat("fdem: tet ", t, " has non-positive reference "
                                              "volume ", det / 6.0, " m3 (inverted element)"));
    g.volume[t] = det / 6.0;
    g.h[t] = tet_mean_edge(topo, t);
  }
  return g;
}

void tet_corner_forces(const TetKernelView& k, int32_t t, double dt, double f[12]) {
  const int32_t* n = k.tet_nodes + 4 * t;
  const double* dmi = k.dm_inv + 9 * t;
  const TetLaw& law = k.laws[k.material[t]];
  double F[9], E[9], S[9], P[9];
  tet_deformation_gradient(k.x, n, dmi, F);
  svk_stress(F, law, E, S);
  matmul(F, S, P);
  store_piola(P, dmi, k.volume[t], f);
  if (k.eta) k.visc_work[t] += viscous_forces(k, t, F, f) * dt;
  if (k.energy) {
    const double tr = E[0] + E[4] + E[8];
    double ee = 0.0;
    for (int i = 0; i < 9; ++i) ee += E[i] * E[i];
    k.energy[t] = k.volume[t] * (0.5 * law.lambda * tr * tr + law.mu * ee);
  }
}

void tet_forces(const TetKernelView& k, double dt) {
#pragma omp parallel for schedule(static) if (k.n_tets >= k.parallel_min)
  for (int32_t i = 0; i < k.n_tets; ++i) {
    const int32_t t = k.list ? k.list[i] : i;
    if (k.skip && k.skip[t]) continue;  // removed tet: slots were zeroed at removal
    tet_corner_forces(k, t, dt, k.f_slot + 12 * static_cast<int64_t>(t));
  }
}

void tet_cauchy_stress(const TetKernelView& k, double* s6) {
#pragma omp parallel for schedule(static) if (k.n_tets >= k.parallel_min)
  for (int32_t t = 0; t < k.n_tets; ++t) {
    double F[9], E[9], S[9], FS[9], sig[9], Ft[9];
    tet_deformation_gradient(k.x, k.tet_nodes + 4 * t, k.dm_inv + 9 * t, F);
    svk_stress(F, k.laws[k.material[t]], E, S);
    matmul(F, S, FS);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) Ft[3 * i + j] = F[3 * j + i];
    matmul(FS, Ft, sig);
    const double inv_j = 1.0 / det3(F);
    const int idx[6] = {0, 4, 8, 1, 5, 2};
    for (int c = 0; c < 6; ++c) s6[6 * t + c] = sig[idx[c]] * inv_j;
  }
}

}  // namespace jetgroove::fdem
