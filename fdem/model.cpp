// Model completion helpers (see model.hpp).
#include "fdem/model.hpp"

#include <cmath>

#include "common/error.hpp"
#include "common/log.hpp"

namespace jetgroove::fdem {

void finish_model(Model& m) {
  const int32_t nt = m.topo.tet_count(), nj = m.topo.joint_count();
  const int32_t nn = m.topo.n_nodes;
  if (m.laws.empty()) throw common::InternalError("fdem model: no tet material");
  if (m.tet_material.empty()) m.tet_material.assign(nt, 0);
  if (m.tet_grain.empty()) m.tet_grain.assign(nt, -1);
  if (m.damping_ratio.empty()) m.damping_ratio.assign(m.laws.size(), 0.0);
  if (m.joint_prop.empty()) m.joint_prop.assign(nj, 0);
  if (m.fixed.empty()) m.fixed.assign(nn, 0);
  if (static_cast<int32_t>(m.tet_material.size()) != nt ||
      static_cast<int32_t>(m.joint_prop.size()) != nj ||
      static_cast<int32_t>(m.fixed.size()) != nn || m.damping_ratio.size() != m.laws.size())
    throw common::InternalError("fdem model: array sizes do not match the topology");
  if (nj > 0 && m.joint_props.empty())
    throw common::InternalError("fdem model: joints but no joint material");
  for (int32_t t = 0; t < nt; ++t)
    if (m.tet_material[t] < 0 || m.tet_material[t] >= static_cast<int32_t>(m.laws.size()))
      throw common::InternalError("fdem model: tet material index out of range");
  m.geom = make_tet_geometry(m.topo);
  m.mass.assign(nn, 0.0);
  for (int32_t t = 0; t < nt; ++t) {
    const double mq = 0.25 * m.laws[m.tet_material[t]].rho * m.geom.volume[t];
    for (int c = 0; c < 4; ++c) m.mass[m.topo.tet_nodes[4 * t + c]] += mq;
  }
  m.joint_h.resize(nj);
  for (int32_t j = 0; j < nj; ++j)
    m.joint_h[j] = 0.5 * (m.geom.h[m.topo.joint_tets[2 * j]] + m.geom.h[m.topo.joint_tets[2 * j + 1]]);
  for (auto& l : m.loads) l.prepare();
}

namespace {
template <class T>
double bytes_of(const std::vector<T>& v) {
  return static_cast<double>(v.size() * sizeof(T));
}
double bytes_of(const Incidence& inc) { return bytes_of(inc.offset) + bytes_of(inc.slot); }
}  // namespace

double model_memory_bytes(const Model& m) {
  const Topology& t = m.topo;
  double b = bytes_of(t.x0) + bytes_of(t.node_origin) + bytes_of(t.tet_nodes) +
             bytes_of(t.tet_zone) + bytes_of(t.tet_tag) + bytes_of(t.joint_nodes) +
             bytes_of(t.joint_tets) + bytes_of(t.face_nodes) + bytes_of(t.face_tet) +
             bytes_of(t.tet_inc) + bytes_of(t.joint_inc) + bytes_of(t.face_inc);
  b += bytes_of(m.geom.dm_inv) + bytes_of(m.geom.volume) + bytes_of(m.geom.h);
  b += bytes_of(m.tet_material) + bytes_of(m.tet_grain) + bytes_of(m.joint_prop) +
       bytes_of(m.joint_h) + bytes_of(m.mass) + bytes_of(m.fixed);
  for (const auto& l : m.loads)
    b += bytes_of(l.faces) + bytes_of(l.qp_xyz) + bytes_of(l.qp_p);
  b += bytes_of(m.absorbing.faces) + bytes_of(m.absorbing.zp) + bytes_of(m.absorbing.zs);
  return b;
}

TetKernelView model_tet_view(const Model& m) {
  TetKernelView k;
  k.n_tets = m.topo.tet_count();
  k.tet_nodes = m.topo.tet_nodes.data();
  k.dm_inv = m.geom.dm_inv.data();
  k.volume = m.geom.volume.data();
  k.material = m.tet_material.data();
  k.laws = m.laws.data();
  return k;
}

NodeKernelView model_node_view(const Model& m) {
  NodeKernelView k;
  k.n_nodes = m.topo.n_nodes;
  k.tet_inc = &m.topo.tet_inc;
  k.joint_inc = &m.topo.joint_inc;
  k.face_inc = &m.topo.face_inc;
  k.mass = m.mass.data();
  k.fixed = m.fixed.data();
  for (int d = 0; d < 3; ++d) k.gravity[d] = m.gravity[d];
  return k;
}

std::vector<double> viscous_coefficients(const Model& m) {
  bool any = false;
  for (double xi : m.damping_ratio) any = any || xi > 0.0;
  if (!any) return {};
  std::vector<double> eta(m.topo.tet_count());
  for (int32_t t = 0; t < m.topo.tet_count(); ++t) {
    const int32_t k = m.tet_material[t];
    const TetLaw& l = m.laws[k];
    eta[t] = m.damping_ratio[k] * 2.0 * m.geom.h[t] * std::sqrt(l.young * l.rho);
  }
  return eta;
}

}  // namespace jetgroove::fdem
