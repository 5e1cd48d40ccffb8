// Joint force kernel (see joint_kernel.hpp).
#include "fdem/joint_kernel.hpp"

namespace jetgroove::fdem {

void joint_forces_all(const JointKernelView& k) {
#pragma omp parallel for schedule(static) if (k.n_joints >= k.parallel_min)
  for (int32_t j = 0; j < k.n_joints; ++j) {
    if (k.skip && k.skip[j]) continue;  // joint of a removed tet: slots zeroed at removal
    const int32_t* n = k.joint_nodes + 6 * j;
    double xl[18];
    for (int a = 0; a < 6; ++a)
      for (int c = 0; c < 3; ++c) xl[3 * a + c] = k.x[3 * n[a] + c];
    JointEval ev{0.0, 0.0};
    joint_forces(xl, k.h[j], k.props[k.prop[j]], k.state + kJointPoints * j, k.f_slot + 18 * j,
                 &ev);
    k.dissipated[j] += ev.dissipated;
    if (k.energy) k.energy[j] = ev.elastic_energy;
  }
}

}  // namespace jetgroove::fdem
