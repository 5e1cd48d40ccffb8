// Assembly of the granite arrays for the solver, and their summary.
#include "fdem/granite/granite_model.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/error.hpp"
#include "common/log.hpp"

namespace jetgroove::fdem {

void tet_centroids_and_volumes(const std::vector<double>& x, const std::vector<int32_t>& tets,
                               std::vector<double>& centroids, std::vector<double>& volumes) {
  const size_t nt = tets.size() / 4;
  centroids.assign(3 * nt, 0.0);
  volumes.assign(nt, 0.0);
  for (size_t t = 0; t < nt; ++t) {
    const double* p[4];
    for (int c = 0; c < 4; ++c) p[c] = &x[3 * static_cast<size_t>(tets[4 * t + c])];
    double e[3][3];
    for (int a = 0; a < 3; ++a)
      for (int k = 0; k < 3; ++k) e[a][k] = p[a + 1][k] - p[0][k];
    const double det = e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
                       e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
                       e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
    volumes[t] = std::abs(det) / 6.0;
    for (int k = 0; k < 3; ++k) centroids[3 * t + k] = 0.25 * (p[0][k] + p[1][k] + p[2][k] + p[3][k]);
  }
}

GraniteModel build_granite_model(const GraniteSettings& s, const std::vector<double>& tet_centroids,
                                 const std::vector<int32_t>& joint_tets, const std::vector<double>& tet_volume) {
  GraniteModel m;
  m.microstructure = generate_microstructure(s.microstructure);
  m.tet_grain = assign_grains(m.microstructure, tet_centroids.data(), tet_centroids.size() / 3);
  m.tets = assign_tet_materials(s.library, m.tet_grain, m.microstructure.grain_mineral);
  m.rows = build_joint_rows(s.library);
  m.joints = assign_joint_roles(s.library, m.rows, m.tet_grain, m.microstructure.grain_mineral, joint_tets);
  m.defects = assign_defects(s.defect_intensity, s.defect_seed, m.rows, m.joints);
  m.jet = place_jet(m.microstructure, s.library, s.jet);
  m.minerals = microstructure_report(m.microstructure, s.microstructure, m.tet_grain, tet_volume);
  common::log_info("granite") << "DI requested " << m.defects.requested << ", realised " << m.defects.realised << " ("
                              << m.defects.flaws << " of " << m.defects.joints << " microstructure joints)";
  return m;
}

JointProps granite_joint_props(const GraniteModel& m, const std::vector<int32_t>& joint_tets, int64_t j,
                               double normal_penalty_factor, double tangential_penalty_factor) {
  const double e = std::max(m.tets.youngs_modulus[joint_tets[2 * j]], m.tets.youngs_modulus[joint_tets[2 * j + 1]]);
  return to_joint_props(m.rows.rows[m.joints.row[j]], e, normal_penalty_factor, tangential_penalty_factor);
}

std::string granite_summary(const GraniteModel& m, const GraniteSettings& s) {
  std::ostringstream os;
  os.precision(6);
  os << "rock: " << s.library.rock << "\nmaterial_file: " << s.material_file.string() << "\nseed: "
     << s.microstructure.seed << "\ngrains: " << m.microstructure.grain_count()
     << "\ntuning_iterations: " << m.microstructure.iterations << "\nminerals:\n";
  for (const auto& x : m.minerals)
    os << "  " << s.library.minerals[x.mineral].name << ": {fraction: " << x.realised_fraction
       << ", requested_fraction: " << x.requested_fraction << ", mean_size_m: " << x.realised_mean_size
       << ", requested_mean_size_m: " << x.requested_mean_size << ", grains: " << x.grains << "}\n";
  os << "defects:\n  requested: " << m.defects.requested << "\n  realised: " << m.defects.realised
     << "\n  joints: " << m.defects.joints << "\n  flaws: " << m.defects.flaws << "\n  by_role:\n";
  for (int r = 0; r < kJointRoleCount; ++r) {
    const auto& st = m.defects.by_role[r];
    if (!is_microstructure_role(static_cast<JointRole>(r))) continue;
    os << "    " << joint_role_name(static_cast<JointRole>(r)) << ": {joints: " << st.joints << ", flaws: " << st.flaws
       << ", fraction: " << st.fraction << "}\n";
  }
  os << "jet: {location: " << jet_target_mode_name(s.jet.mode) << ", x_m: " << m.jet.x << ", y_m: " << m.jet.y
     << ", grain: " << m.jet.grain << ", boundary_distance_m: " << m.jet.boundary_distance << "}\n";
  return os.str();
}

}  // namespace jetgroove::fdem
