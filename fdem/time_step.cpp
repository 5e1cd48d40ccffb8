// Stable time step estimate (see time_step.hpp).
#include "fdem/time_step.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/log.hpp"

namespace jetgroove::fdem {

std::string TimeStepEstimate::describe() const {
  return common::cat("dt = ", dt, " s = ", safety, " x min(element wave ", wave,
                     " s, element mass ", mass, " s, joint penalty ", joint,
                     " s); limited by ", limiting);
}

TimeStepEstimate estimate_time_step(const Model& m, double safety) {
  TimeStepEstimate e;
  const double inf = std::numeric_limits<double>::infinity();
  e.wave = e.mass = e.joint = inf;
  for (int32_t t = 0; t < m.topo.tet_count(); ++t) {
    const TetLaw& l = m.laws[m.tet_material[t]];
    const double h = m.geom.h[t];
    e.wave = std::min(e.wave, 0.1 * h * std::sqrt(l.rho / l.young));
    e.mass = std::min(e.mass, 0.1 * std::sqrt(l.rho * m.geom.volume[t] / (l.young * h)));
  }
  for (int32_t j = 0; j < m.topo.joint_count(); ++j) {
    const JointProps& p = m.joint_props[m.joint_prop[j]];
    const double pen = std::max(p.normal_penalty, p.tangential_penalty);
    for (int s = 0; s < 2; ++s) {
      const TetLaw& l = m.laws[m.tet_material[m.topo.joint_tets[2 * j + s]]];
      e.joint = std::min(e.joint, 0.1 * m.joint_h[j] * std::sqrt(l.rho / pen));
    }
  }
  e.safety = safety;
  const double lim = std::min({e.wave, e.mass, e.joint});
  e.limiting = lim == e.joint ? "joint penalty" : (lim == e.mass ? "element mass" : "element wave");
  e.dt = safety * lim;
  return e;
}

}  // namespace jetgroove::fdem
