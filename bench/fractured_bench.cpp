// FDEM benchmark of the fractured state: the step of a granite crater run with active contact
// (broken joints, potential contact pairs, bonded friction, water on the wetted surface),
// split by kernel, at each thread count, from one state (the trajectory does not depend on the
// thread count, so the rounds alternate thread counts on the same run).
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "bench/bench.hpp"
#include "common/config.hpp"
#include "common/log.hpp"
#include "fdem/crater.hpp"
#include "fdem/model_builder.hpp"
#include "fdem/settings.hpp"
#include "fdem/simulation.hpp"

namespace jetgroove::bench {

using common::cat;

namespace {

// The benchmark crater: Sidobre granite (committed cases/materials/sidobre.yaml, seed 1, DI 0.3,
// feldspar centre) in a 6 x 6 x 5 mm fracturable zone at h 0.6 mm (the deep-zone case's
// resolution) inside a 12 x 12 x 8 mm block, base fixed, 20 MPa all round, mobile removal,
// contact on. quick: a 4 x 4 x 3 mm zone.
fdem::FdemSettings crater_settings(bool quick) {
  const std::string zone = quick ? "[-2e-3, -2e-3, -3e-3, 2e-3, 2e-3, 0]" : "[-3e-3, -3e-3, -5e-3, 3e-3, 3e-3, 0]";
  const std::string centre = quick ? "[0, 0, -1.5e-3]" : "[0, 0, -2.5e-3]";
  const std::string size = quick ? "[4e-3, 4e-3, 3e-3]" : "[6e-3, 6e-3, 5e-3]";
  const std::string yaml = cat(R"(fdem:
  mesh: {source: box, domain: [-6e-3, -6e-3, -8e-3, 6e-3, 6e-3, 0], h_coarse: 2.5e-3, refined: )", zone,
                               R"(, h_fine: 0.6e-3, transition: 1.5e-3, fracturable: )", zone, R"(}
  material: {density: 2630, youngs_modulus: 67.3e9, poisson_ratio: 0.27}
  joints: {tensile_strength: 8.9e6, cohesion: 22.9e6, tan_phi: 1.08, g_ic: 0.1, g_iic: 1}
  granite: {material_file: )", JETGROOVE_SOURCE_DIR, R"(/cases/materials/sidobre.yaml, region: {center: )", centre,
                               ", size: ", size, R"(}, seed: 1, defect_intensity: 0.3, jet_target: {location: feldspar_center}}
  time: {end_time: 1e-3, early_stop: {enabled: false}}
  equilibrium: {enabled: true, max_time: 100e-6}
  loads: {constraints: [{faces: zmin}], confinement: [20e6, 20e6, 20e6], jet: true}
  fracture: {removal_policy: mobile}
  contact: {enabled: true}
)");
  const auto root = common::KeySpec::map("", "bench", {fdem::fdem_schema()});
  const auto cfg = common::Config::parse(yaml, "bench/fractured_bench.cpp", root);
  return fdem::parse_fdem_settings(cfg.root().map("fdem"));
}

// The jet on the top: Pb 20 MPa plus the force-matched quadratic increment of the deep-zone
// case at 3 mm standoff (coupling/fits.csv: p0 219.4 MPa, loaded radius 0.998 mm), rising
// linearly over 20 us; the standoff's growth with depth is left out (a fixed load suffices to
// make the state).
constexpr double kPb = 20e6, kP0 = 219.4e6, kRadius = 0.998e-3, kRamp = 20e-6;

void jet_field(const double* xyz, std::size_t n, double t, double* p) {
  const double ramp = std::clamp(t / kRamp, 0.0, 1.0);
  for (std::size_t i = 0; i < n; ++i) {
    const double q = (xyz[3 * i] * xyz[3 * i] + xyz[3 * i + 1] * xyz[3 * i + 1]) / (kRadius * kRadius);
    p[i] = kPb + ramp * kP0 * std::max(0.0, 1.0 - q);
  }
}

struct Split {  // kernel times summed over timed steps [s]
  double step = 0, tets = 0, joints = 0, nodes = 0, tets_nodes = 0, loads = 0, contact = 0, fracture = 0, audit = 0;
  double pairs = 0, touching = 0, bonded = 0, skipped = 0;  // summed over the steps [-]
  int steps = 0;
};

void time_round(fdem::Simulation& sim, int steps, Split& s) {
  const fdem::KernelTimes a = sim.kernel_times();
  const auto t0 = std::chrono::steady_clock::now();
  const fdem::ContactForces& cf = *sim.crater()->contact_forces_state();
  for (int i = 0; i < steps; ++i) {
    sim.step();
    s.pairs += cf.pair_count();
    s.bonded += cf.bonded_count();
    s.touching += sim.crater()->last_contact_totals().touching;
    s.skipped += sim.crater()->last_contact_totals().skipped;
  }
  s.step += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const fdem::KernelTimes& b = sim.kernel_times();
  s.tets += b.tets - a.tets, s.joints += b.joints - a.joints, s.nodes += b.nodes - a.nodes;
  s.tets_nodes += b.tets_nodes - a.tets_nodes, s.loads += b.loads - a.loads;
  s.contact += b.contact - a.contact, s.fracture += b.fracture - a.fracture, s.audit += b.audit - a.audit;
  s.steps += steps;
}

}  // namespace

std::vector<BenchRow> fdem_benchmarks_fractured(const BenchOptions& o) {
  fdem::FdemSettings s = crater_settings(o.quick);
  const int saved = omp_get_max_threads();
  omp_set_num_threads(o.threads.back());
  fdem::GraniteBuild granite;
  fdem::Model model = fdem::build_model(s, fdem::make_mesh(s.mesh), jet_field, &granite);
  fdem::shift_crater_path(s, granite);
  s.fracture.still_pressure = kPb;
  const double T = model.topo.tet_count(), J = model.topo.joint_count(), N = model.topo.n_nodes;
  fdem::Simulation sim(std::move(model), s.solver);
  sim.enable_fracture(s.fracture, s.crater, "jet", true);
  sim.equilibrate(s.equilibrium);
  // Warm-up to the fractured state: the crater starts after ~20 us at DI 0.3 (deep-zone
  // runs); by 30 us the jet has broken joints under the axis and contact is active.
  const double warm = o.quick ? 25e-6 : 30e-6;
  common::log_info("bench") << "fractured state: " << int64_t(T) << " tets (" << sim.fused_tet_count()
                            << " through the fused tet + node kernel), " << int64_t(J) << " joints; running to "
                            << warm * 1e6 << " us";
  sim.run(warm);
  std::vector<Split> split(o.threads.size());
  const int rounds = 3, steps = o.quick ? 50 : 200;
  for (int r = 0; r < rounds; ++r)
    for (size_t k = 0; k < o.threads.size(); ++k) {
      omp_set_num_threads(o.threads[k]);
      time_round(sim, steps, split[k]);
    }
  omp_set_num_threads(saved);
  const fdem::Crater& c = *sim.crater();
  std::vector<BenchRow> rows;
  for (size_t k = 0; k < o.threads.size(); ++k) {
    const Split& q = split[k];
    const double n = q.steps;
    BenchRow r{"fdem_fractured_step",
               {{"threads", std::to_string(o.threads[k])}, {"tets", cat(int64_t(T))}, {"joints", cat(int64_t(J))},
                {"steps", std::to_string(q.steps)}, {"state", cat("granite crater at ", warm * 1e6, " us")},
                {"fused_tets", std::to_string(sim.fused_tet_count())}},
               {}};
    r.figures["time_per_step_s"] = q.step / n;
    r.figures["tet_updates_per_s"] = T * n / q.step;
    r.figures["joint_point_updates_per_s"] = fdem::kJointPoints * J * n / q.step;
    r.figures["node_updates_per_s"] = N * n / q.step;
    // Pairs the contact kernel handles per second of its own time (candidate pairs from the
    // detector, those the apart skip leaves out included, plus bonded broken joints; detection
    // and the audit's power included).
    r.figures["contact_pairs_per_s"] = (q.pairs + q.bonded) / q.contact;
    r.figures["contact_candidate_pairs"] = q.pairs / n;
    r.figures["contact_touching_pairs"] = q.touching / n;
    r.figures["contact_skipped_pairs"] = q.skipped / n;  // left out: provably still apart
    r.figures["contact_bonded_joints"] = q.bonded / n;
    const std::pair<const char*, double> kernels[] = {{"tets", q.tets},       {"joints", q.joints},   {"nodes", q.nodes},
                                                      {"tets_nodes", q.tets_nodes}, {"loads", q.loads}, {"contact", q.contact},
                                                      {"fracture", q.fracture},     {"audit", q.audit}};
    for (const auto& [name, t] : kernels) {
      r.figures[cat(name, "_time_per_step_s")] = t / n;
      r.figures[cat(name, "_share")] = t / q.step;
    }
    r.figures["broken_joints"] = c.broken_joints();
    r.figures["removed_tets"] = c.removed_books().tets;
    if (k > 0 && o.threads[0] == 1) r.figures["speedup_over_1_thread"] = split[0].step / q.step;
    common::log_info("bench") << "fractured " << o.threads[k] << " thread(s): " << q.step / n * 1e3 << " ms/step, contact "
                              << q.contact / q.step * 100 << " %, " << r.figures["contact_pairs_per_s"] << " pairs/s ("
                              << q.pairs / n << " candidates, " << q.touching / n << " touching, " << q.skipped / n << " skipped, " << q.bonded / n
                              << " bonded)";
    rows.push_back(r);
  }
  return rows;
}

}  // namespace jetgroove::bench
