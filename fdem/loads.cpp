// Pressure loads (see loads.hpp).
#include "fdem/loads.hpp"

#include <algorithm>
#include <cmath>

#include "fdem/prefetch.hpp"

namespace jetgroove::fdem {

double TimeFunction::operator()(double time) const {
  if (t.empty()) return 1.0;
  if (time <= t.front()) return f.front();
  if (time >= t.back()) return f.back();
  const auto it = std::upper_bound(t.begin(), t.end(), time);
  const size_t i = static_cast<size_t>(it - t.begin());
  const double w = (time - t[i - 1]) / (t[i] - t[i - 1]);
  return f[i - 1] + w * (f[i] - f[i - 1]);
}

void PressureLoad::prepare() {
  if (field) {
    qp_xyz.assign(9 * faces.size(), 0.0);
    qp_p.assign(3 * faces.size(), 0.0);
  }
}

namespace {

// Half cross product of the current face edges: area-weighted outward normal A n [m2].
inline void area_normal(const double* x, const int32_t* fn, double an[3]) {
  const double* p0 = x + 3 * fn[0];
  const double* p1 = x + 3 * fn[1];
  const double* p2 = x + 3 * fn[2];
  const double e1[3] = {p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]};
  const double e2[3] = {p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2]};
  an[0] = 0.5 * (e1[1] * e2[2] - e1[2] * e2[1]);
  an[1] = 0.5 * (e1[2] * e2[0] - e1[0] * e2[2]);
  an[2] = 0.5 * (e1[0] * e2[1] - e1[1] * e2[0]);
}

void field_points(const Topology& topo, const double* x, PressureLoad& l, int64_t pmin) {
  const int64_t nf = static_cast<int64_t>(l.faces.size());
#pragma omp parallel for schedule(static) if (nf >= pmin)
  for (int64_t i = 0; i < nf; ++i) {
    const int32_t* fn = &topo.face_nodes[3 * l.faces[i]];
    for (int q = 0; q < 3; ++q)
      for (int k = 0; k < 3; ++k)
        l.qp_xyz[9 * i + 3 * q + k] = kFaceQuadBary[q][0] * x[3 * fn[0] + k] +
                                      kFaceQuadBary[q][1] * x[3 * fn[1] + k] +
                                      kFaceQuadBary[q][2] * x[3 * fn[2] + k];
  }
}

// Faces ahead whose corner positions are requested. A face set's faces follow their tets,
// so its positions lie in ascending order but one cache line per face apart, a stride the
// hardware prefetcher does not follow: session 7's profile (1e5 block, 1 thread) had 61 % of
// this kernel's samples on the first position load.
constexpr int64_t kFacesAhead = 16;

// Corner weights sum_q p N_a(q) / 3 of a uniform load, the same sum as per face.
inline void uniform_weights(double p, double wu[3]) {
  for (int a = 0; a < 3; ++a) {
    double w = 0.0;
    for (int q = 0; q < 3; ++q) w += p * kFaceQuadBary[q][a] / 3.0;
    wu[a] = w;
  }
}

// Face i of a load's faces: f_face -= s w_a (A n) per corner, prefetching the face kFacesAhead
// on; qp the field's pressures at the quadrature points (null: the uniform weights wu).
inline void load_face(const int32_t* fnodes, const double* x, const int32_t* faces, int64_t i, int64_t nf,
                      double s, const double wu[3], const double* qp, double* f_face) {
  if (i + kFacesAhead < nf) {
    const int32_t* ahead = fnodes + 3 * static_cast<int64_t>(faces[i + kFacesAhead]);
    for (int c = 0; c < 3; ++c) prefetch_line(x + 3 * static_cast<int64_t>(ahead[c]));
  }
  const int32_t f = faces[i];
  double an[3];
  area_normal(x, fnodes + 3 * static_cast<int64_t>(f), an);
  for (int a = 0; a < 3; ++a) {
    double w = wu[a];  // sum_q p_q N_a(q) / 3
    if (qp) {
      w = 0.0;
      for (int q = 0; q < 3; ++q) w += qp[3 * i + q] * kFaceQuadBary[q][a] / 3.0;
    }
    for (int k = 0; k < 3; ++k) f_face[9 * f + 3 * a + k] -= s * w * an[k];
  }
}

}  // namespace

// The field loads' pressures first, outside the parallel region (the callback may throw), then
// one parallel region for the zeroing and every load (session 8: it forked once per load after
// a serial zeroing pass). Each load is one worksharing loop whose implicit barrier keeps the
// loads in order (face sets may overlap), so a face's value does not depend on the threads.
void pressure_forces(const Topology& topo, const double* x, double t,
                     std::vector<PressureLoad>& loads, double* f_face, int64_t pmin) {
  int64_t total = 0;
  for (auto& l : loads) {
    total += static_cast<int64_t>(l.faces.size());
    if (!l.field) continue;
    field_points(topo, x, l, pmin);
    l.field(l.qp_xyz.data(), 3 * l.faces.size(), t, l.qp_p.data());
  }
  const int32_t* fnodes = topo.face_nodes.data();
#pragma omp parallel if (total >= pmin)
  {
    for (const auto& l : loads) {
      const int64_t nf = static_cast<int64_t>(l.faces.size());
#pragma omp for schedule(static)
      for (int64_t i = 0; i < nf; ++i)
        for (int c = 0; c < 9; ++c) f_face[9 * static_cast<int64_t>(l.faces[i]) + c] = 0.0;
    }
    for (const auto& l : loads) {
      const int64_t nf = static_cast<int64_t>(l.faces.size());
      const double s = l.scale(t);
      const double* qp = l.field ? l.qp_p.data() : nullptr;
      double wu[3];
      uniform_weights(l.pressure, wu);
#pragma omp for schedule(static)
      for (int64_t i = 0; i < nf; ++i) load_face(fnodes, x, l.faces.data(), i, nf, s, wu, qp, f_face);
    }
  }
}

AbsorbingFaces make_absorbing_faces(const Topology& topo, const std::vector<TetLaw>& laws,
                                    const std::vector<int32_t>& tet_material, std::vector<int32_t> faces) {
  std::sort(faces.begin(), faces.end());
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
  AbsorbingFaces a;
  a.faces = std::move(faces);
  for (int32_t f : a.faces) {
    const TetLaw& law = laws[static_cast<size_t>(tet_material[static_cast<size_t>(topo.face_tet[static_cast<size_t>(f)])])];
    a.zp.push_back(std::sqrt(law.rho * (law.lambda + 2.0 * law.mu)));  // rho c_p
    a.zs.push_back(std::sqrt(law.rho * law.mu));                       // rho c_s
  }
  return a;
}

void zero_faces(const std::vector<int32_t>& faces, double* f_face) {
  for (int32_t f : faces)
    for (int c = 0; c < 9; ++c) f_face[9 * static_cast<int64_t>(f) + c] = 0.0;
}

// Each face writes only its own nine slots: the result does not depend on the threads.
void absorbing_forces(const Topology& topo, const double* x, const double* v, const AbsorbingFaces& a,
                      double* f_face, int64_t pmin) {
  const int64_t nf = static_cast<int64_t>(a.faces.size());
  const int32_t* fnodes = topo.face_nodes.data();
#pragma omp parallel for schedule(static) if (nf >= pmin)
  for (int64_t i = 0; i < nf; ++i) {
    const int64_t f = a.faces[i];
    double an[3];
    area_normal(x, fnodes + 3 * f, an);
    const double area = std::sqrt(an[0] * an[0] + an[1] * an[1] + an[2] * an[2]);
    if (!(area > 0.0)) continue;
    const double n[3] = {an[0] / area, an[1] / area, an[2] / area};
    for (int c = 0; c < 3; ++c) {
      const double* vc = v + 3 * static_cast<int64_t>(fnodes[3 * f + c]);
      const double vn = vc[0] * n[0] + vc[1] * n[1] + vc[2] * n[2];
      for (int k = 0; k < 3; ++k)
        f_face[9 * f + 3 * c + k] -= area / 3.0 * (a.zp[i] * vn * n[k] + a.zs[i] * (vc[k] - vn * n[k]));
    }
  }
}

}  // namespace jetgroove::fdem
