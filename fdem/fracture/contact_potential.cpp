// Distributed-potential contact kernel: clipping of each tet's faces by the other tet's four
// centroid-face sub-tets, exact quadrature of the linear potential times the linear shape
// functions on the clipped polygons (see contact_potential.hpp).
#include "fdem/fracture/contact_potential.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace jetgroove::fdem {
namespace {

// Local faces, face k opposite corner k (same table as fdem/topology.hpp, kept local to stay
// independent of the solver library).
constexpr int kFace[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
constexpr int kMaxPoly = 12;  // a triangle clipped by 4 planes has at most 7 vertices

// Affine map from a point to its barycentric coordinates in a tet.
struct Bary {
  double o[3];
  double m[3][3];  // lambda_{1,2,3} = m (p - o)
  bool ok;
};

Bary make_bary(const double x[12]) {
  Bary b{};
  double e[3][3];
  for (int c = 0; c < 3; ++c)
    for (int d = 0; d < 3; ++d) e[d][c] = x[3 * (c + 1) + d] - x[d];  // columns = edges
  for (int d = 0; d < 3; ++d) b.o[d] = x[d];
  const double det = e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
                     e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
                     e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
  b.ok = std::abs(det) > 0.0 && std::isfinite(det);
  if (!b.ok) return b;
  const double inv = 1.0 / det;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      const int r1 = (c + 1) % 3, r2 = (c + 2) % 3, c1 = (r + 1) % 3, c2 = (r + 2) % 3;
      b.m[r][c] = (e[r1][c1] * e[r2][c2] - e[r1][c2] * e[r2][c1]) * inv;  // adjugate / det
    }
  return b;
}

void bary(const Bary& b, const double p[3], double l[4]) {
  const double d[3] = {p[0] - b.o[0], p[1] - b.o[1], p[2] - b.o[2]};
  for (int r = 0; r < 3; ++r) l[r + 1] = b.m[r][0] * d[0] + b.m[r][1] * d[1] + b.m[r][2] * d[2];
  l[0] = 1.0 - l[1] - l[2] - l[3];
}

// A polygon vertex with everything affine in position: the point, its barycentric coordinates
// in the tet whose face is integrated (ls) and in the tet whose potential is used (lp).
struct Vtx {
  double p[3], ls[4], lp[4];
};

Vtx lerp(const Vtx& a, const Vtx& b, double t) {
  Vtx r;
  for (int d = 0; d < 3; ++d) r.p[d] = a.p[d] + t * (b.p[d] - a.p[d]);
  for (int d = 0; d < 4; ++d) {
    r.ls[d] = a.ls[d] + t * (b.ls[d] - a.ls[d]);
    r.lp[d] = a.lp[d] + t * (b.lp[d] - a.lp[d]);
  }
  return r;
}

// Keeps the part of the polygon where lp[pos] - lp[neg] >= 0 (neg < 0: lp[pos] >= 0).
// Returns -1 if every vertex keeps (the polygon is its own clip: nothing is written).
int clip(const Vtx* in, int n, Vtx* out, int pos, int neg) {
  double g[kMaxPoly];
  bool all_in = true;
  for (int i = 0; i < n; ++i) {
    g[i] = in[i].lp[pos] - (neg >= 0 ? in[i].lp[neg] : 0.0);
    all_in = all_in && g[i] >= 0.0;
  }
  if (all_in) return -1;
  int m = 0;
  for (int i = 0; i < n; ++i) {
    const int i1 = i + 1 == n ? 0 : i + 1;
    const Vtx& a = in[i];
    const double ga = g[i], gb = g[i1];
    if (ga >= 0.0) out[m++] = a;
    if ((ga >= 0.0) != (gb >= 0.0) && m < kMaxPoly) out[m++] = lerp(a, in[i1], ga / (ga - gb));
  }
  return m;
}

// Running sums of one direction (faces of S inside the potential of P).
struct Acc {
  double area = 0.0;    // [m2]
  double weight = 0.0;  // sum of |traction sample| [N]
  double* pt_s;         // [4] weighted barycentrics in S
  double* pt_p;         // [4] weighted barycentrics in P
};

void integrate_triangle(const Vtx& a, const Vtx& b, const Vtx& c, int s, double penalty,
                        const double n[3], double* fs, double* fp, Acc& acc) {
  const double e1[3] = {b.p[0] - a.p[0], b.p[1] - a.p[1], b.p[2] - a.p[2]};
  const double e2[3] = {c.p[0] - a.p[0], c.p[1] - a.p[1], c.p[2] - a.p[2]};
  const double cr[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                        e1[0] * e2[1] - e1[1] * e2[0]};
  const double area = 0.5 * std::sqrt(cr[0] * cr[0] + cr[1] * cr[1] + cr[2] * cr[2]);
  if (!(area > 0.0)) return;
  acc.area += area;
  // Edge-midpoint rule: exact for the quadratic product phi_P * shape function.
  const Vtx q[3] = {lerp(a, b, 0.5), lerp(b, c, 0.5), lerp(c, a, 0.5)};
  for (const Vtx& v : q) {
    const double t = penalty * 4.0 * std::max(v.lp[s], 0.0) * area / 3.0;  // [N]
    if (t == 0.0) continue;
    const double F[3] = {-t * n[0], -t * n[1], -t * n[2]};  // pressure pushes S back inward
    for (int k = 0; k < 4; ++k)
      for (int d = 0; d < 3; ++d) {
        fs[3 * k + d] += v.ls[k] * F[d];
        fp[3 * k + d] -= v.lp[k] * F[d];
      }
    acc.weight += t;
    for (int k = 0; k < 4; ++k) {
      acc.pt_s[k] += t * v.ls[k];
      acc.pt_p[k] += t * v.lp[k];
    }
  }
}

// Outward unit normal of face k of tet x.
void face_normal(const double x[12], int k, double n[3]) {
  const int* f = kFace[k];
  const double* a = &x[3 * f[0]];
  const double e1[3] = {x[3 * f[1]] - a[0], x[3 * f[1] + 1] - a[1], x[3 * f[1] + 2] - a[2]};
  const double e2[3] = {x[3 * f[2]] - a[0], x[3 * f[2] + 1] - a[1], x[3 * f[2] + 2] - a[2]};
  double c[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                 e1[0] * e2[1] - e1[1] * e2[0]};
  const double len = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
  const double* o = &x[3 * k];
  const double side = (o[0] - a[0]) * c[0] + (o[1] - a[1]) * c[1] + (o[2] - a[2]) * c[2];
  const double s = (side > 0.0 ? -1.0 : 1.0) / len;
  for (int d = 0; d < 3; ++d) n[d] = c[d] * s;
}

// Faces of S against the potential of P: force = -p * integral of phi_P n_S over S's surface
// inside P, one traction sample acting on S and (opposite) on P at the same point.
// corner_lp: each corner of S in P's barycentrics (corners_in), shared by S's three faces;
// scale: their lambda_scale.
void surface_in_potential(const double xs[12], const double corner_lp[4][4], double scale,
                          double penalty, double* fs, double* fp, Acc& acc) {
  Vtx poly[kMaxPoly], tmp[kMaxPoly];
  for (int k = 0; k < 4; ++k) {
    Vtx tri[3];
    for (int i = 0; i < 3; ++i) {
      const int c = kFace[k][i];
      for (int d = 0; d < 3; ++d) tri[i].p[d] = xs[3 * c + d];
      for (int d = 0; d < 4; ++d) tri[i].ls[d] = d == c ? 1.0 : 0.0;
      std::copy_n(corner_lp[c], 4, tri[i].lp);
    }
    bool outside = false;  // all three corners beyond one face plane of P
    for (int m = 0; m < 4 && !outside; ++m)
      outside = tri[0].lp[m] < 0.0 && tri[1].lp[m] < 0.0 && tri[2].lp[m] < 0.0;
    if (outside) continue;
    double n[3];
    face_normal(xs, k, n);
    // A sub-tet s the triangle misses by a margin is skipped without clipping: if all three
    // corners have lambda_j - lambda_s < -margin for some j, so does every point the clips
    // could make (convex combinations of the corners, each lerp off by a few ulp of the
    // largest |lambda|; 1e-12 of S's scale is at least ~500 times that bound), so the clip by
    // (j, s) would empty the polygon and nothing would be integrated: the result is bitwise
    // the same.
    const double margin = 1e-12 * scale;
    for (int s = 0; s < 4; ++s) {  // sub-tet s of P: lambda_s >= 0 and lambda_s <= lambda_j
      bool missed = tri[0].lp[s] < 0.0 && tri[1].lp[s] < 0.0 && tri[2].lp[s] < 0.0;
      for (int j = 0; j < 4 && !missed; ++j)
        missed = j != s && tri[0].lp[j] - tri[0].lp[s] < -margin && tri[1].lp[j] - tri[1].lp[s] < -margin &&
                 tri[2].lp[j] - tri[2].lp[s] < -margin;
      if (missed) continue;
      // Each clip writes into the buffer the polygon is not in (no copying back); a clip that
      // keeps every vertex writes nothing and the polygon stays where it is.
      Vtx* cur = tri;
      int np = 3;
      for (int j = -1; j < 4 && np >= 3; ++j) {
        if (j == s) continue;
        Vtx* out = cur == poly ? tmp : poly;
        const int m = j < 0 ? clip(cur, np, out, s, -1) : clip(cur, np, out, j, s);
        if (m < 0) continue;
        cur = out;
        np = m;
      }
      for (int i = 1; i + 1 < np; ++i)
        integrate_triangle(cur[0], cur[i], cur[i + 1], s, penalty, n, fs, fp, acc);
    }
  }
}

// Each corner of S in the barycentrics of P [corner][lambda].
void corners_in(const double xs[12], const Bary& bp, double lp[4][4]) {
  for (int c = 0; c < 4; ++c) bary(bp, &xs[3 * c], lp[c]);
}

// max(1, largest |lambda| of the corners lp): the scale of the rejection margins.
double lambda_scale(const double lp[4][4]) {
  double big = 1.0;
  for (int c = 0; c < 4; ++c)
    for (int m = 0; m < 4; ++m) big = std::max(big, std::abs(lp[c][m]));
  return big;
}

// Face m of P if S lies beyond its plane by a margin (else -1): lambda_m < -1e-9 scale at all four
// corners of S (lp, scale = lambda_scale(lp)) for some m. Then neither direction integrates
// anything: S's faces fail the face test of surface_in_potential (all corners at
// lambda_m < 0), and a point the clips make from P's faces is a convex combination of P's
// corners (lambda_m >= 0, to a few ulp), ~1e-9 of P's height away from S, while the clips'
// rounding is a few ulp of |lambda| in S: it cannot pass all four. So skipping the pair gives
// the same forces, bitwise.
int beyond_a_face(const double lp[4][4], double scale) {
  const double margin = 1e-9 * scale;
  for (int m = 0; m < 4; ++m)
    if (lp[0][m] < -margin && lp[1][m] < -margin && lp[2][m] < -margin && lp[3][m] < -margin) return m;
  return -1;
}

// Gap between tet P (xp) and the corners of S (xs) across the plane of P's face m, when S lies
// beyond it: the smallest distance of S's corners from the plane [m], P being on the other side
// (its face on the plane, its corner m inside); 0 if rounding puts a corner on the plane.
double face_clearance(const double xp[12], int m, const double xs[12]) {
  double n[3];
  face_normal(xp, m, n);
  const double* a = &xp[3 * kFace[m][0]];
  double gap = std::numeric_limits<double>::infinity();
  for (int c = 0; c < 4; ++c)
    gap = std::min(gap, n[0] * (xs[3 * c] - a[0]) + n[1] * (xs[3 * c + 1] - a[1]) + n[2] * (xs[3 * c + 2] - a[2]));
  return std::max(gap, 0.0);
}

}  // namespace

PotentialContact potential_contact(const double xa[12], const double xb[12], double penalty,
                                   double f[24]) {
  PotentialContact r;
  std::fill(f, f + 24, 0.0);
  if (const double gap = box_gap(xa, xb); gap > 0.0) {
    r.clearance = gap;
    return r;
  }
  // A collapsed tet has no potential; tets separated by a face plane have no overlap (each
  // test before the next map is made: most candidate pairs stop at the first).
  const Bary ba = make_bary(xa);
  if (!ba.ok) return r;
  double a_in_b[4][4], b_in_a[4][4];
  corners_in(xb, ba, b_in_a);
  const double b_scale = lambda_scale(b_in_a);
  if (const int m = beyond_a_face(b_in_a, b_scale); m >= 0) {
    r.clearance = face_clearance(xa, m, xb);
    return r;
  }
  const Bary bb = make_bary(xb);
  if (!bb.ok) return r;
  corners_in(xa, bb, a_in_b);
  const double a_scale = lambda_scale(a_in_b);
  if (const int m = beyond_a_face(a_in_b, a_scale); m >= 0) {
    r.clearance = face_clearance(xb, m, xa);
    return r;
  }
  double pa[4] = {0, 0, 0, 0}, pb[4] = {0, 0, 0, 0};
  Acc ab{0.0, 0.0, pa, pb}, ba_acc{0.0, 0.0, pb, pa};
  surface_in_potential(xa, a_in_b, a_scale, penalty, f, f + 12, ab);
  surface_in_potential(xb, b_in_a, b_scale, penalty, f + 12, f, ba_acc);
  const double w = ab.weight + ba_acc.weight;
  if (!(w > 0.0)) return r;
  r.touching = true;
  r.area = 0.5 * (ab.area + ba_acc.area);
  for (int k = 0; k < 4; ++k) {
    r.point_a[k] = pa[k] / w;
    r.point_b[k] = pb[k] / w;
    for (int d = 0; d < 3; ++d) r.force[d] += f[3 * k + d];
  }
  return r;
}

double coulomb_friction(const double n[3], double normal_force, const double du[3], double kt,
                        double mu, double ft[3], bool* slipping) {
  const double old2 = ft[0] * ft[0] + ft[1] * ft[1] + ft[2] * ft[2];
  const double fn = ft[0] * n[0] + ft[1] * n[1] + ft[2] * n[2];
  for (int d = 0; d < 3; ++d) ft[d] -= fn * n[d];
  const double new2 = ft[0] * ft[0] + ft[1] * ft[1] + ft[2] * ft[2];
  if (new2 > 0.0) {  // rotate the history with the tangent plane, keeping its magnitude
    const double s = std::sqrt(old2 / new2);
    for (int d = 0; d < 3; ++d) ft[d] *= s;
  }
  const double dn = du[0] * n[0] + du[1] * n[1] + du[2] * n[2];
  for (int d = 0; d < 3; ++d) ft[d] -= kt * (du[d] - dn * n[d]);
  const double mag = std::sqrt(ft[0] * ft[0] + ft[1] * ft[1] + ft[2] * ft[2]);
  const double cap = mu * std::max(normal_force, 0.0);
  *slipping = mag > cap;
  if (!*slipping) return 0.0;
  const double s = mag > 0.0 ? cap / mag : 0.0;
  for (int d = 0; d < 3; ++d) ft[d] *= s;
  // The trial force exceeded the cap by (mag - cap): that part of the increment was slip.
  return kt > 0.0 ? cap * (mag - cap) / kt : 0.0;
}

double box_gap(const double xa[12], const double xb[12]) {
  double gap = 0.0;
  for (int d = 0; d < 3; ++d) {
    double alo = xa[d], ahi = xa[d], blo = xb[d], bhi = xb[d];
    for (int c = 1; c < 4; ++c) {
      alo = std::min(alo, xa[3 * c + d]);
      ahi = std::max(ahi, xa[3 * c + d]);
      blo = std::min(blo, xb[3 * c + d]);
      bhi = std::max(bhi, xb[3 * c + d]);
    }
    gap = std::max({gap, blo - ahi, alo - bhi});
  }
  return gap;
}

double tet_edge_mean(const double xt[12]) {
  double sum = 0.0;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) {
      const double dx = xt[3 * j] - xt[3 * i], dy = xt[3 * j + 1] - xt[3 * i + 1],
                   dz = xt[3 * j + 2] - xt[3 * i + 2];
      sum += std::sqrt(dx * dx + dy * dy + dz * dz);
    }
  return sum / 6.0;
}

PairEval contact_pair(const double xa[12], const double xb[12], const double va[12],
                      const double vb[12], double dt, const ContactLaw& law, double ft[3],
                      double f[24]) {
  PairEval ev;
  const PotentialContact pc = potential_contact(xa, xb, law.normal_penalty, f);
  if (!pc.touching) {
    ft[0] = ft[1] = ft[2] = 0.0;
    ev.clearance = pc.clearance;
    return ev;
  }
  const double nf = std::sqrt(pc.force[0] * pc.force[0] + pc.force[1] * pc.force[1] +
                              pc.force[2] * pc.force[2]);
  ev.touching = true;
  ev.area = pc.area;
  ev.normal_force = nf;
  if (!(nf > 0.0)) return ev;
  const double n[3] = {pc.force[0] / nf, pc.force[1] / nf, pc.force[2] / nf};
  double vr[3] = {0, 0, 0};  // velocity of a relative to b at the contact point [m/s]
  for (int k = 0; k < 4; ++k)
    for (int d = 0; d < 3; ++d) vr[d] += pc.point_a[k] * va[3 * k + d] - pc.point_b[k] * vb[3 * k + d];
  const double du[3] = {vr[0] * dt, vr[1] * dt, vr[2] * dt};
  const double h = 0.5 * (tet_edge_mean(xa) + tet_edge_mean(xb));
  const double kt = law.tangential_penalty * pc.area / h;
  ev.dissipated = coulomb_friction(n, nf, du, kt, law.friction, ft, &ev.slipping);
  double fp[3] = {ft[0], ft[1], ft[2]};  // force on a applied at the contact point [N]
  if (law.normal_damping > 0.0) {
    const double vn = vr[0] * n[0] + vr[1] * n[1] + vr[2] * n[2];
    const double fd = std::max(-law.normal_damping * pc.area * vn, -nf);  // never pulls
    for (int d = 0; d < 3; ++d) fp[d] += fd * n[d];
    ev.damping_dissipated = -fd * vn * dt;
  }
  for (int k = 0; k < 4; ++k)
    for (int d = 0; d < 3; ++d) {
      f[3 * k + d] += pc.point_a[k] * fp[d];
      f[12 + 3 * k + d] -= pc.point_b[k] * fp[d];
    }
  ev.tangential_force = std::sqrt(ft[0] * ft[0] + ft[1] * ft[1] + ft[2] * ft[2]);
  return ev;
}

}  // namespace jetgroove::fdem
