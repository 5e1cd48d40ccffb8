// FDEM benchmarks: intact-phase step throughput of jointed granite blocks (1e4, 1e5, 1e6 tets)
// at 1 and 2 threads, with the per-kernel split; contact detection cost growth.
#include <omp.h>

#include <chrono>
#include <cmath>
#include <string>

#include "bench/bench.hpp"
#include "common/config.hpp"
#include "common/log.hpp"
#include "fdem/fracture/detection_benchmark.hpp"
#include "fdem/mesh.hpp"
#include "fdem/model_builder.hpp"
#include "fdem/settings.hpp"
#include "fdem/simulation.hpp"

namespace jetgroove::bench {

using common::cat;

namespace {

// Macro granite, every tet jointed, confined: the benchmark's intact phase. Box edge 10 mm;
// h chosen so gmsh gives about `tets` tetrahedra (~7.4 per h^3, measured).
fdem::FdemSettings block_settings(double h) {
  const std::string yaml = cat(R"(fdem:
  mesh: {source: box, domain: [-5e-3, -5e-3, -10e-3, 5e-3, 5e-3, 0], h_coarse: )", h, R"(}
  material: {density: 2630, youngs_modulus: 67.3e9, poisson_ratio: 0.27}
  joints: {tensile_strength: 8.9e6, cohesion: 22.9e6, tan_phi: 1.08, g_ic: 0.1, g_iic: 1}
  time: {end_time: 1e-6, audit_interval: 1000000}
  equilibrium: {enabled: false}
  loads:
    constraints: [{faces: zmin}]
    confinement: [20e6, 20e6, 20e6]
    jet: false
)");
  const auto root = common::KeySpec::map("", "bench", {fdem::fdem_schema()});
  const auto cfg = common::Config::parse(yaml, "bench/fdem_bench.cpp", root);
  return fdem::parse_fdem_settings(cfg.root().map("fdem"));
}

BenchRow time_steps(const fdem::Model& model, const fdem::FdemSettings& s, int threads, int steps) {
  omp_set_num_threads(threads);
  fdem::Simulation sim(model, s.solver);
  for (int i = 0; i < 5; ++i) sim.step();  // warm-up: first touch, caches
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < steps; ++i) sim.step();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double T = model.topo.tet_count(), J = model.topo.joint_count(), N = model.topo.n_nodes;
  BenchRow r{"fdem_intact_step", {{"threads", std::to_string(threads)}, {"tets", cat(int64_t(T))},
                                  {"joints", cat(int64_t(J))}, {"steps", std::to_string(steps)}}, {}};
  r.figures["time_per_step_s"] = wall / steps;
  r.figures["tet_updates_per_s"] = T * steps / wall;
  r.figures["joint_point_updates_per_s"] = 3 * J * steps / wall;
  r.figures["node_updates_per_s"] = N * steps / wall;
  const auto& k = sim.kernel_times();
  const double all = k.tets + k.joints + k.loads + k.nodes + k.audit + k.output;
  for (auto [name, t] : {std::pair{"tets", k.tets}, {"joints", k.joints}, {"loads", k.loads}, {"nodes", k.nodes}})
    r.figures[cat("share_", name)] = all > 0 ? t / all : 0.0;
  common::log_info("bench") << "fdem " << int64_t(T) << " tets, " << threads << " thread(s): "
                            << r.figures["tet_updates_per_s"] << " tet updates/s, " << wall / steps * 1e3
                            << " ms/step";
  return r;
}

std::vector<BenchRow> fdem_step_bench(const BenchOptions& o) {
  std::vector<BenchRow> rows;
  const int saved = omp_get_max_threads();
  for (double tets : o.quick ? std::vector<double>{1e4, 1e5} : std::vector<double>{1e4, 1e5, 1e6}) {
    const fdem::FdemSettings s = block_settings(std::cbrt(7.4 * 1e-6 / tets));
    fdem::TetMesh mesh = fdem::make_mesh(s.mesh);
    const fdem::Model model = fdem::build_model(s, mesh);
    const int steps = int(std::clamp(2e7 / tets, 10.0, 400.0));
    for (int t : o.threads) rows.push_back(time_steps(model, s, t, steps));
  }
  omp_set_num_threads(saved);
  return rows;
}

std::vector<BenchRow> detection_bench(const BenchOptions& o) {
  const std::vector<int64_t> sizes = o.quick ? std::vector<int64_t>{10000, 100000}
                                             : std::vector<int64_t>{10000, 100000, 1000000};
  const auto timings = fdem::time_detection(sizes, 3, 1);
  std::vector<BenchRow> rows;
  for (const auto& t : timings)
    rows.push_back({"contact_detection", {{"tets", cat(t.tets)}},
                    {{"cpu_seconds_per_detection_s", t.seconds}, {"wall_seconds_per_detection_s", t.wall_seconds},
                     {"candidate_pairs", double(t.pairs)}, {"tets_per_s", double(t.tets) / t.seconds}}});
  rows.push_back({"contact_detection", {{"fit", "log-log"}},
                  {{"cost_exponent", fdem::detection_cost_exponent(timings)}}});
  common::log_info("bench") << "contact detection cost exponent " << rows.back().figures["cost_exponent"];
  return rows;
}

}  // namespace

std::vector<BenchRow> fdem_benchmarks_step(const BenchOptions& o) { return fdem_step_bench(o); }
std::vector<BenchRow> fdem_benchmarks_detection(const BenchOptions& o) { return detection_bench(o); }

}  // namespace jetgroove::bench
