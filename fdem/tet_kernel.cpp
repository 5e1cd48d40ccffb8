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

constexpr int L = kTetLanes;

// The lane functions below are kept out of line: inlined into their caller, GCC 12 no longer
// vectorises their loops ("no vectype"); a call per block of L tets costs nothing.

// Inputs of one block of L tets, lane-major (x[3 a + c][l]: component c of corner a of the
// lane's tet), so every formula below is one SIMD loop over the lanes.
// Every row on a 64-byte boundary (each row of L doubles is 64 B, so aligning the block aligns
// them all): a row is one 512-bit load, and without the alignment GCC kept the block 16-byte
// aligned on the stack of tet_lane_forces, so each such load could span two cache lines
// (session 7, docs/fdem.md Performance "Session 7": 3 %).
struct alignas(64) TetBlock {
  double x[12][L];    // corner positions [m]
  double v[12][L];    // corner velocities [m/s] (filled with damping only)
  double dmi[9][L];   // Dm^-1, row-major [1/m]
  double vol[L], lam[L], mu[L], eta[L];  // [m3], [Pa], [Pa], [Pa s]
  bool on[L];         // lane holds a tet to evaluate
};

// A padding lane (no tet) holds the unit tet at rest (F = I, no stress, no volume): its
// arithmetic stays finite, and its results are never stored.
void load_padding_lane(TetBlock& b, int l) {
  for (int i = 0; i < 12; ++i) b.x[i][l] = b.v[i][l] = 0.0;
  for (int i = 0; i < 9; ++i) b.dmi[i][l] = i % 4 == 0 ? 1.0 : 0.0;
  b.x[3][l] = b.x[7][l] = b.x[11][l] = 1.0;
  b.vol[l] = b.lam[l] = b.mu[l] = b.eta[l] = 0.0;
}

void load_tet_block(const TetKernelView& k, const int32_t* ids, int n, TetBlock& b) {
  for (int l = 0; l < L; ++l) {
    const int32_t t = l < n ? ids[l] : -1;
    b.on[l] = t >= 0 && !(k.skip && k.skip[t]);
    if (!b.on[l]) {
      load_padding_lane(b, l);
      continue;
    }
    const int32_t* nd = k.tet_nodes + 4 * static_cast<int64_t>(t);
    for (int a = 0; a < 4; ++a)
      for (int c = 0; c < 3; ++c) b.x[3 * a + c][l] = k.x[3 * static_cast<int64_t>(nd[a]) + c];
    if (k.eta)
      for (int a = 0; a < 4; ++a)
        for (int c = 0; c < 3; ++c) b.v[3 * a + c][l] = k.v[3 * static_cast<int64_t>(nd[a]) + c];
    const double* dmi = k.dm_inv + 9 * static_cast<int64_t>(t);
    for (int i = 0; i < 9; ++i) b.dmi[i][l] = dmi[i];
    const TetLaw& law = k.laws[k.material[t]];
    b.vol[l] = k.volume[t];
    b.lam[l] = law.lambda;
    b.mu[l] = law.mu;
    b.eta[l] = k.eta ? k.eta[t] : 0.0;
  }
}

// M = [p1-p0 | p2-p0 | p3-p0] Dm^-1 for lane-major corner values p (positions: F;
// velocities: dF/dt), row-major.
[[gnu::noinline]] void lane_gradient(const double (&p)[12][L], const double (&dmi)[9][L], double (&m)[9][L]) {
#pragma omp simd
  for (int l = 0; l < L; ++l) {
    double ds[9];  // ds[3 k + c] = component k of edge c
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) ds[3 * k + c] = p[3 * (c + 1) + k][l] - p[k][l];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        m[3 * i + j][l] = ds[3 * i] * dmi[j][l] + ds[3 * i + 1] * dmi[3 + j][l] +
                          ds[3 * i + 2] * dmi[6 + j][l];
  }
}

// Green strain E = (F^T F - I)/2 (6 entries xx yy zz xy yz xz), P = F S with St Venant-
// Kirchhoff S = lambda tr(E) I + 2 mu E, and (if psi) the strain energy V (lambda/2 tr^2 + mu E:E).
[[gnu::noinline]] void lane_svk(const TetBlock& b, const double (&F)[9][L], double (&P)[9][L], double* psi) {
  constexpr int kSym[9] = {0, 3, 5, 3, 1, 4, 5, 4, 2};  // (i, j) -> entry of xx yy zz xy yz xz
#pragma omp simd
  for (int l = 0; l < L; ++l) {
    double E[6];
    const int ij[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {1, 2}, {0, 2}};
    for (int e = 0; e < 6; ++e) {
      const int i = ij[e][0], j = ij[e][1];
      E[e] = 0.5 * (F[i][l] * F[j][l] + F[3 + i][l] * F[3 + j][l] + F[6 + i][l] * F[6 + j][l] -
                    (e < 3 ? 1.0 : 0.0));
    }
    const double tr = E[0] + E[1] + E[2], mu2 = 2.0 * b.mu[l], lt = b.lam[l] * tr;
    double S[6];
    for (int e = 0; e < 6; ++e) S[e] = mu2 * E[e] + (e < 3 ? lt : 0.0);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        P[3 * i + j][l] = F[3 * i][l] * S[kSym[j]] + F[3 * i + 1][l] * S[kSym[3 + j]] +
                          F[3 * i + 2][l] * S[kSym[6 + j]];
    if (psi) {
      const double ee = E[0] * E[0] + E[1] * E[1] + E[2] * E[2] +
                        2.0 * (E[3] * E[3] + E[4] * E[4] + E[5] * E[5]);
      psi[l] = b.vol[l] * (0.5 * b.lam[l] * tr * tr + b.mu[l] * ee);
    }
  }
}

// Corner forces from a first Piola-Kirchhoff stress P: H = -V0 P Dm^-T on corners 1-3,
// f0 = -(f1 + f2 + f3); added to f if add, else stored.
[[gnu::noinline]] void lane_piola_forces(const TetBlock& b, const double (&P)[9][L], bool add,
                              double (&f)[12][L]) {
#pragma omp simd
  for (int l = 0; l < L; ++l) {
    double s[3] = {0, 0, 0};
    const double v0 = b.vol[l];
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) {
        const double h = -v0 * (P[3 * k][l] * b.dmi[3 * c][l] + P[3 * k + 1][l] * b.dmi[3 * c + 1][l] +
                                P[3 * k + 2][l] * b.dmi[3 * c + 2][l]);
        f[3 * (c + 1) + k][l] = add ? f[3 * (c + 1) + k][l] + h : h;
        s[k] += h;
      }
    for (int k = 0; k < 3; ++k) f[k][l] = add ? f[k][l] - s[k] : -s[k];
  }
}

// Munjiza viscous stress sigma_d = eta D, D = sym(dF/dt F^-1): its first Piola-Kirchhoff
// stress J sigma_d F^-T into Pd and the dissipated power J V0 eta D:D [W] into power.
[[gnu::noinline]] void lane_viscous(const TetBlock& b, const double (&F)[9][L], double (&Pd)[9][L],
                         double (&power)[L]) {
  alignas(64) double Fdot[9][L];  // rows on 64-byte boundaries, as TetBlock
  lane_gradient(b.v, b.dmi, Fdot);
#pragma omp simd
  for (int l = 0; l < L; ++l) {
    // inv3 written out on the lane's F: a call on a lane-private array stops the vectoriser.
    const double a0 = F[0][l], a1 = F[1][l], a2 = F[2][l], a3 = F[3][l], a4 = F[4][l],
                 a5 = F[5][l], a6 = F[6][l], a7 = F[7][l], a8 = F[8][l];
    const double J = a0 * (a4 * a8 - a5 * a7) - a1 * (a3 * a8 - a5 * a6) + a2 * (a3 * a7 - a4 * a6);
    const double r = 1.0 / J;
    const double Fi[9] = {(a4 * a8 - a5 * a7) * r, (a2 * a7 - a1 * a8) * r, (a1 * a5 - a2 * a4) * r,
                          (a5 * a6 - a3 * a8) * r, (a0 * a8 - a2 * a6) * r, (a2 * a3 - a0 * a5) * r,
                          (a3 * a7 - a4 * a6) * r, (a1 * a6 - a0 * a7) * r, (a0 * a4 - a1 * a3) * r};
    double Lg[9], D[9];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        Lg[3 * i + j] = Fdot[3 * i][l] * Fi[j] + Fdot[3 * i + 1][l] * Fi[3 + j] +
                        Fdot[3 * i + 2][l] * Fi[6 + j];
    double dd = 0.0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        D[3 * i + j] = 0.5 * (Lg[3 * i + j] + Lg[3 * j + i]);
        dd += D[3 * i + j] * D[3 * i + j];
      }
    const double je = J * b.eta[l];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        Pd[3 * i + j][l] =
            je * (D[3 * i] * Fi[3 * j] + D[3 * i + 1] * Fi[3 * j + 1] + D[3 * i + 2] * Fi[3 * j + 2]);
    power[l] = J * b.vol[l] * b.eta[l] * dd;
  }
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

void tet_lane_forces(const TetKernelView& k, const int32_t* ids, int n, double dt,
                     TetLaneForces& out) {
  TetBlock b;
  load_tet_block(k, ids, n, b);
  alignas(64) double F[9][L];  // rows on 64-byte boundaries, as TetBlock
  alignas(64) double P[9][L];
  alignas(64) double psi[L];
  lane_gradient(b.x, b.dmi, F);
  lane_svk(b, F, P, k.energy ? psi : nullptr);
  lane_piola_forces(b, P, false, out.f);
  if (k.eta) {
    alignas(64) double power[L];
    lane_viscous(b, F, P, power);
    lane_piola_forces(b, P, true, out.f);
    for (int l = 0; l < n; ++l)
      if (b.on[l]) k.visc_work[ids[l]] += power[l] * dt;
  }
  for (int l = 0; l < n; ++l) {
    if (!b.on[l]) {
      for (int i = 0; i < 12; ++i) out.f[i][l] = 0.0;  // a removed tet: zero, as its slots
      continue;
    }
    if (k.energy) k.energy[ids[l]] = psi[l];
  }
}

void tet_forces(const TetKernelView& k, double dt) {
  const int32_t nb = (k.n_tets + L - 1) / L;
#pragma omp parallel for schedule(static) if (k.n_tets >= k.parallel_min)
  for (int32_t blk = 0; blk < nb; ++blk) {
    const int32_t q0 = blk * L;
    const int n = k.n_tets - q0 < L ? k.n_tets - q0 : L;
    int32_t range[L];
    for (int l = 0; l < L; ++l) range[l] = q0 + l;
    const int32_t* ids = k.list ? k.list + q0 : range;
    TetLaneForces o;
    tet_lane_forces(k, ids, n, dt, o);
    for (int l = 0; l < n; ++l) {
      if (k.skip && k.skip[ids[l]]) continue;  // removed tet: slots were zeroed at removal
      double* f = k.f_slot + 12 * static_cast<int64_t>(ids[l]);
      for (int i = 0; i < 12; ++i) f[i] = o.f[i][l];
    }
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
