// FDEM benchmarks: intact-phase step throughput of jointed granite blocks (1e4, 1e5, 1e6 tets)
// at 1 and 2 threads, per-kernel split and roofline fractions, cost growth and memory per tet;
// contact detection cost growth.
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <functional>
#include <string>

#include "bench/bench.hpp"
#include "common/config.hpp"
#include "common/log.hpp"
#include "fdem/fracture/detection_benchmark.hpp"
#include "fdem/joint_kernel.hpp"
#include "fdem/mesh.hpp"
#include "fdem/model_builder.hpp"
#include "fdem/node_kernel.hpp"
#include "fdem/settings.hpp"
#include "fdem/simulation.hpp"

namespace jetgroove::bench {

using common::cat;

fdem::FdemSettings macro_block_settings(double h, const std::string& time_map) {
  const std::string yaml = cat(R"(fdem:
  mesh: {source: box, domain: [-5e-3, -5e-3, -10e-3, 5e-3, 5e-3, 0], h_coarse: )", h, R"(}
  material: {density: 2630, youngs_modulus: 67.3e9, poisson_ratio: 0.27}
  joints: {tensile_strength: 8.9e6, cohesion: 22.9e6, tan_phi: 1.08, g_ic: 0.1, g_iic: 1}
  time: )", time_map, R"(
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

namespace {

// Seconds one call of f takes.
double seconds_of(const std::function<void()>& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Best wall time of one call of a and of b [s], called alternately (so both see the same
// machine state) for warmup untimed rounds and then `rounds` timed ones. The order flips every
// round: with identical code the call made second in a round was ~8 % faster (session 7,
// docs/fdem.md Performance), so a fixed order would bias the ratio.
std::pair<double, double> best_alternating(int rounds, int warmup, const std::function<void()>& a,
                                           const std::function<void()>& b) {
  double best_a = 1e30, best_b = 1e30;
  for (int i = 0; i < rounds + warmup; ++i) {
    double ta = 0.0, tb = 0.0;
    if (i % 2 == 0) {
      ta = seconds_of(a);
      tb = seconds_of(b);
    } else {
      tb = seconds_of(b);
      ta = seconds_of(a);
    }
    if (i < warmup) continue;
    best_a = std::min(best_a, ta);
    best_b = std::min(best_b, tb);
  }
  return {best_a, best_b};
}

constexpr double kBoxVolume = 1e-6;  // the 10 mm cube below [m3]
constexpr double kBoxEdge = 1e-2;    // [m]

// Mesh size giving about `tets` tetrahedra in the box. gmsh's count, fitted on the session-1
// runs (6.8e3 .. 6.1e5 tets): tets = c V / h^3 with c = 4.35 + 7.3 h / L (L the box edge:
// boundary layers are denser). Solved by fixed-point iteration.
double mesh_size_for(double tets) {
  double h = std::cbrt(4.5 * kBoxVolume / tets);
  for (int i = 0; i < 20; ++i) h = std::cbrt((4.35 + 7.3 * h / kBoxEdge) * kBoxVolume / tets);
  return h;
}

double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

// Solver state held by Simulation besides the model, per the array sizes in simulation.hpp:
// per node x, v, 4 energy books (80 B); per tet 12 force slots, viscous work, strain energy
// (112 B) and its entry in the fused or the other tet list (4 B); per joint 18 force slots, 3
// point states, dissipation, energy (232 B), the damaged flag (1 B) and the 6 gather codes
// (24 B); per tet 4 joint offsets of the fused kernel's prefetch list (16 B, tet_prefetch_,
// session 6) and its corners' joint codes (8 B, tet_joint_code_, session 8); per face 9 force
// slots (72 B); 4 B per node outside the fused tets (other nodes);
// with the joints in the sweep 4 B per tet (joint_start_) and 1 B per joint (cross_flag_; the
// cross-part list, a few % of the joints x 4 B, is left out).
double solver_state_bytes(const fdem::Topology& t, int32_t fused_tets, bool sweep) {
  return (sweep ? 4.0 * t.tet_count() + 1.0 * t.joint_count() : 0.0) + 80.0 * t.n_nodes + 140.0 * t.tet_count() +
         (18 * 8.0 + fdem::kJointPoints * sizeof(fdem::JointPointState) + 16 + 1 + 24) * t.joint_count() +
         72.0 * t.face_count() + 4.0 * (t.n_nodes - 4.0 * fused_tets);
}

struct KernelWork {  // bytes [B] and flops per step of one kernel
  const char* name;
  double bytes, flops, seconds;
};

void add_kernel_figures(BenchRow& r, const KernelWork& w, int steps, const MachineLimits& lim) {
  const std::string n = w.name;
  r.figures[n + "_time_per_step_s"] = w.seconds / steps;
  r.figures[n + "_bytes_per_step_B"] = w.bytes;
  r.figures[n + "_flops_per_step"] = w.flops;
  r.figures[n + "_bandwidth_B_per_s"] = w.bytes * steps / w.seconds;
  r.figures[n + "_roofline_fraction"] = roofline_fraction(w.flops * steps, w.bytes * steps, w.seconds, lim);
}

BenchRow time_steps(const fdem::Model& model, const fdem::FdemSettings& s, int threads,
                    int steps, bool quick) {
  const MachineLimits& lim = machine_limits(threads, quick);
  omp_set_num_threads(threads);
  fdem::Simulation sim(model, s.solver);
  for (int i = 0; i < 5; ++i) sim.step();  // warm-up: first touch, caches
  const fdem::KernelTimes k0 = sim.kernel_times();
  const double load0 = load_average(), c0 = cpu_seconds();
  const auto t0 = std::chrono::steady_clock::now();
  // Fastest step and fastest kernel calls: on a shared machine the mean carries the time the
  // threads were descheduled, the minimum over the steps is close to the idle-machine figure.
  // step, tets, joints, nodes, tets+nodes, joints+tets+nodes [s]
  double best[6] = {1e30, 1e30, 1e30, 1e30, 1e30, 1e30};
  for (int i = 0; i < steps; ++i) {
    const fdem::KernelTimes a = sim.kernel_times();
    const auto s0 = std::chrono::steady_clock::now();
    sim.step();
    const double d = std::chrono::duration<double>(std::chrono::steady_clock::now() - s0).count();
    const fdem::KernelTimes& b = sim.kernel_times();
    const double now[6] = {d, b.tets - a.tets, b.joints - a.joints, b.nodes - a.nodes,
                           b.tets_nodes - a.tets_nodes, b.joints - a.joints + b.tets_nodes - a.tets_nodes};
    for (int q = 0; q < 6; ++q) best[q] = std::min(best[q], now[q]);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double cpu = cpu_seconds() - c0;
  const fdem::Topology& topo = model.topo;
  const double T = topo.tet_count(), J = topo.joint_count(), N = topo.n_nodes;
  BenchRow r{"fdem_intact_step", {{"threads", std::to_string(threads)}, {"tets", cat(int64_t(T))},
                                  {"joints", cat(int64_t(J))}, {"steps", std::to_string(steps)}}, {}};
  r.figures["time_per_step_s"] = wall / steps;
  r.figures["cpu_time_per_step_s"] = cpu / steps;  // all threads, barrier spinning included
  r.figures["tet_updates_per_s"] = T * steps / wall;
  r.figures["joint_point_updates_per_s"] = fdem::kJointPoints * J * steps / wall;
  r.figures["node_updates_per_s"] = N * steps / wall;
  r.figures["best_time_per_step_s"] = best[0];
  r.figures["best_tet_updates_per_s"] = T / best[0];
  r.figures["load_average_1min"] = 0.5 * (load0 + load_average());
  r.figures["memory_per_tet_B"] =
      (fdem::model_memory_bytes(model) + solver_state_bytes(topo, sim.fused_tet_count(), sim.joints_in_sweep())) / T;
  const fdem::KernelTimes& k = sim.kernel_times();
  // The block is fully jointed: every tet goes through the fused tet + node kernel, unless the
  // solver has it off (then the separate tet and node kernels run).
  const int32_t fused = sim.fused_tet_count();
  // With the joints in the sweep (joints_in_sweep) the joints and the fused tet + node kernel
  // run as one, joints_tets_nodes: its work is counted as the sum of the two kernels' (the
  // same upper bound of the traffic), its time is the sweep's plus the cross-part joints'.
  const double jb = fdem::kJointIntactBytes * J, jf = fdem::kJointIntactFlops * J;
  const double tnb = fdem::tet_node_update_bytes(topo, fused), tnf = fdem::tet_node_update_flops(topo, fused);
  const KernelWork all[] = {
      {"tets", fdem::kTetBytes * T, fdem::kTetFlops * T, k.tets - k0.tets},
      {"joints", jb, jf, k.joints - k0.joints},
      {"nodes", fdem::node_update_bytes(topo), fdem::node_update_flops(topo), k.nodes - k0.nodes},
      {"tets_nodes", tnb, tnf, k.tets_nodes - k0.tets_nodes},
      {"joints_tets_nodes", jb + tnb, jf + tnf, k.joints - k0.joints + k.tets_nodes - k0.tets_nodes}};
  const bool fully_fused = fused == topo.tet_count(), sweep = sim.joints_in_sweep();
  double bytes = 0.0;
  for (int q = 0; q < 5; ++q) {
    const bool ran = sweep ? q == 4 : (fully_fused ? (q == 1 || q == 3) : (q <= 2));
    if (!ran) continue;  // kernels that did not run
    add_kernel_figures(r, all[q], steps, lim);
    const std::string n = all[q].name;
    r.figures[n + "_best_time_per_step_s"] = best[q + 1];
    r.figures[n + "_best_roofline_fraction"] = roofline_fraction(all[q].flops, all[q].bytes, best[q + 1], lim);
    bytes += all[q].bytes;
  }
  r.figures["loads_time_per_step_s"] = (k.loads - k0.loads) / steps;
  r.figures["bytes_per_step_B"] = bytes;
  r.figures["bytes_per_tet_step_B"] = bytes / T;
  common::log_info("bench") << "fdem " << int64_t(T) << " tets, " << threads << " thread(s): "
                            << r.figures["tet_updates_per_s"] << " tet updates/s, " << wall / steps * 1e3
                            << " ms/step (best " << best[0] * 1e3 << ", cpu " << cpu / steps * 1e3
                            << " ms/step; best joints " << best[2] * 1e3 << ", nodes " << best[3] * 1e3
                            << ", tets " << best[1] * 1e3 << ", tets+nodes " << best[4] * 1e3
                            << (sweep ? " (joints in the sweep: joints = the cross-part ones)" : "") << " ms), load "
                            << r.figures["load_average_1min"];
  return r;
}

// The session-1 joint kernel (the element function per joint, all 18 slots, every state
// written), kept as the reference the optimised kernel is measured against.
void reference_joint_forces(const fdem::JointKernelView& k) {
  for (int32_t j = 0; j < k.n_joints; ++j) {
    const int32_t* n = k.joint_nodes + 6 * j;
    double xl[18];
    for (int a = 0; a < 6; ++a)
      for (int c = 0; c < 3; ++c) xl[3 * a + c] = k.x[3 * n[a] + c];
    fdem::JointEval ev{0.0, 0.0};
    fdem::joint_forces(xl, k.h[j], k.props[k.prop[j]], k.state + fdem::kJointPoints * j,
                       k.f_slot + 18 * int64_t(j), &ev);
    k.dissipated[j] += ev.dissipated;
  }
}

// One thread, the model at its confined first-step state (intact, elastic): fastest of
// `reps` calls of the optimised and of the reference joint kernel.
BenchRow joint_kernel_ab(const fdem::Model& model, const std::vector<double>& x, int reps) {
  const int32_t nj = model.topo.joint_count();
  std::vector<fdem::JointPointState> st(fdem::kJointPoints * size_t(nj), fdem::kIntactJointPoint);
  std::vector<double> f(18 * size_t(nj), 0.0), diss(nj, 0.0);
  std::vector<uint8_t> damaged(nj, 0);  // as the solver passes it (all intact here)
  fdem::JointKernelView k;
  k.n_joints = nj;
  k.joint_nodes = model.topo.joint_nodes.data();
  k.h = model.joint_h.data();
  k.prop = model.joint_prop.data();
  k.props = model.joint_props.data();
  k.x = x.data();
  k.state = st.data();
  k.f_slot = f.data();
  k.dissipated = diss.data();
  k.parallel_min = 1 << 30;  // serial
  k.damaged = damaged.data();
  const auto [best_new, best_ref] =
      best_alternating(reps, 0, [&] { fdem::joint_forces_all(k); }, [&] { reference_joint_forces(k); });
  BenchRow r{"fdem_joint_kernel", {{"threads", "1"}, {"joints", cat(nj)}, {"reps", cat(reps)}}, {}};
  r.figures["joint_ns_per_joint"] = 1e9 * best_new / nj;
  r.figures["reference_ns_per_joint"] = 1e9 * best_ref / nj;
  r.figures["speedup_over_reference"] = best_ref / best_new;
  r.figures["joint_point_updates_per_s"] = fdem::kJointPoints * nj / best_new;
  common::log_info("bench") << "joint kernel, " << nj << " joints, 1 thread: "
                            << r.figures["joint_ns_per_joint"] << " ns/joint, reference "
                            << r.figures["reference_ns_per_joint"] << " ns/joint";
  return r;
}

// One thread, the fused tet + node kernel against the separate tet and node kernels: two
// solvers on the same model stepped alternately (so a change of the machine's load hits
// both), fastest step of each.
BenchRow fused_kernel_ab(const fdem::Model& model, const fdem::FdemSettings& s, int steps) {
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  fdem::SolverSettings off = s.solver;
  off.fuse_tets_nodes = false;
  fdem::Simulation a(model, s.solver), b(model, off);
  const auto [best_a, best_b] = best_alternating(steps, 5, [&] { a.step(); }, [&] { b.step(); });
  omp_set_num_threads(saved);
  BenchRow r{"fdem_fused_kernel", {{"threads", "1"}, {"tets", cat(model.topo.tet_count())}, {"steps", cat(steps)}}, {}};
  r.figures["fused_best_time_per_step_s"] = best_a;
  r.figures["separate_best_time_per_step_s"] = best_b;
  r.figures["speedup_over_separate"] = best_b / best_a;
  r.figures["bitwise_equal"] = a.x() == b.x() && a.v() == b.v() ? 1.0 : 0.0;
  common::log_info("bench") << "fused tet + node kernel, " << model.topo.tet_count() << " tets, 1 thread: best step "
                            << best_a * 1e3 << " ms, separate kernels " << best_b * 1e3 << " ms, same result: "
                            << (r.figures["bitwise_equal"] != 0.0 ? "yes" : "no");
  return r;
}

// Joints inside the tet + node sweep (SolverSettings::fuse_joints) against the joint kernel
// on its own before the fused tet + node kernel: two solvers on the same model stepped
// alternately at `threads`, fastest step of each, and whether they stay bitwise equal.
BenchRow joint_sweep_ab(const fdem::Model& model, const fdem::FdemSettings& s, int threads, int steps) {
  const int saved = omp_get_max_threads();
  omp_set_num_threads(threads);
  fdem::SolverSettings on = s.solver, off = s.solver;
  on.fuse_joints = true;
  off.fuse_joints = false;
  fdem::Simulation a(model, on), b(model, off);
  const auto [best_a, best_b] = best_alternating(steps, 5, [&] { a.step(); }, [&] { b.step(); });
  omp_set_num_threads(saved);
  BenchRow r{"fdem_joint_sweep", {{"threads", cat(threads)}, {"tets", cat(model.topo.tet_count())}, {"steps", cat(steps)}}, {}};
  r.figures["sweep_best_time_per_step_s"] = best_a;
  r.figures["separate_joints_best_time_per_step_s"] = best_b;
  r.figures["speedup_over_separate_joints"] = best_b / best_a;
  r.figures["bitwise_equal"] = a.x() == b.x() && a.v() == b.v() ? 1.0 : 0.0;
  r.figures["joints_in_sweep"] = a.joints_in_sweep() ? 1.0 : 0.0;
  common::log_info("bench") << "joints in the tet + node sweep, " << model.topo.tet_count() << " tets, " << threads
                            << " thread(s): best step " << best_a * 1e3 << " ms, joint kernel on its own "
                            << best_b * 1e3 << " ms, same result: " << (r.figures["bitwise_equal"] != 0.0 ? "yes" : "no");
  return r;
}

// One thread, the bound-based joint screen (fdem.joints.screen_interval) against none: two
// solvers on the same model stepped alternately, fastest step of each, the share of joint
// evaluations that skipped the strength check and whether the states stay bitwise equal.
BenchRow joint_screen_ab(const fdem::Model& model, const fdem::FdemSettings& s, int interval, int steps,
                         const std::string& state) {
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  fdem::SolverSettings on = s.solver, off = s.solver;
  on.joint_screen_interval = interval;
  off.joint_screen_interval = 0;
  fdem::Simulation a(model, on), b(model, off);
  const auto [best_a, best_b] = best_alternating(steps, 5, [&] { a.step(); }, [&] { b.step(); });
  omp_set_num_threads(saved);
  BenchRow r{"fdem_joint_screen",
             {{"threads", "1"}, {"tets", cat(model.topo.tet_count())}, {"steps", cat(steps)}, {"screen_interval", cat(interval)},
              {"state", state}},
             {}};
  r.figures["screen_best_time_per_step_s"] = best_a;
  r.figures["no_screen_best_time_per_step_s"] = best_b;
  r.figures["speedup_over_no_screen"] = best_b / best_a;
  r.figures["screened_fraction"] =
      double(a.screened_joint_evaluations()) / (double(a.step_count()) * model.topo.joint_count());
  r.figures["bitwise_equal"] = a.x() == b.x() && a.v() == b.v() ? 1.0 : 0.0;
  common::log_info("bench") << "joint screen every " << interval << " steps (" << state << "), " << model.topo.tet_count()
                            << " tets, 1 thread: best step " << best_a * 1e3 << " ms, without " << best_b * 1e3
                            << " ms, screened " << r.figures["screened_fraction"] << " of the joint evaluations, same result: "
                            << (r.figures["bitwise_equal"] != 0.0 ? "yes" : "no");
  return r;
}

// Least-squares slope of log(y) against log(x).
double log_log_slope(const std::vector<double>& x, const std::vector<double>& y) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = double(x.size());
  for (size_t i = 0; i < x.size(); ++i) {
    const double lx = std::log(x[i]), ly = std::log(y[i]);
    sx += lx, sy += ly, sxx += lx * lx, sxy += lx * ly;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

void add_growth_rows(std::vector<BenchRow>& rows, const std::vector<int>& threads) {
  for (int t : threads) {
    std::vector<double> tets, wall, cpu, speed1;
    for (const auto& r : rows)
      if (r.benchmark == "fdem_intact_step" && r.params.count("tets") &&
          r.params.at("threads") == std::to_string(t)) {
        tets.push_back(std::stod(r.params.at("tets")));
        wall.push_back(r.figures.at("time_per_step_s"));
        cpu.push_back(r.figures.at("cpu_time_per_step_s"));
      }
    if (tets.size() < 2) continue;
    rows.push_back({"fdem_intact_step", {{"threads", std::to_string(t)}, {"fit", "log-log over tets"}},
                    {{"time_per_step_exponent", log_log_slope(tets, wall)},
                     {"cpu_time_per_step_exponent", log_log_slope(tets, cpu)}}});
  }
  if (threads.size() < 2) return;
  const size_t n = rows.size();
  for (size_t i = 0; i < n; ++i)  // speed-up of the last thread count over the first
    for (size_t j = 0; j < n; ++j)
      if (rows[i].benchmark == "fdem_intact_step" && rows[j].benchmark == "fdem_intact_step" &&
          rows[i].params.count("tets") && rows[j].params.count("tets") &&
          rows[i].params.at("tets") == rows[j].params.at("tets") &&
          rows[i].params.at("threads") == std::to_string(threads.front()) &&
          rows[j].params.at("threads") == std::to_string(threads.back()))
        rows[j].figures["speedup_over_1_thread"] =
            rows[i].figures.at("time_per_step_s") / rows[j].figures.at("time_per_step_s");
}

std::vector<BenchRow> fdem_step_bench(const BenchOptions& o) {
  std::vector<BenchRow> rows;
  const int saved = omp_get_max_threads();
  for (double tets : o.quick ? std::vector<double>{1e4, 1e5} : std::vector<double>{1e4, 1e5, 1e6}) {
    const fdem::FdemSettings s = macro_block_settings(mesh_size_for(tets), "{end_time: 1e-6, audit_interval: 1000000, early_stop: {enabled: false}}");
    fdem::TetMesh mesh = fdem::make_mesh(s.mesh);
    const fdem::Model model = fdem::build_model(s, mesh);
    const int steps = int(std::clamp(2e7 / tets, 10.0, 400.0));
    for (int t : o.threads) rows.push_back(time_steps(model, s, t, steps, o.quick));
    if (tets <= 1e5) {  // in cache and the acceptance size: the joint kernel vs its reference
      fdem::Simulation sim(model, s.solver);
      sim.step();
      rows.push_back(joint_kernel_ab(model, sim.x(), 20));
      rows.push_back(fused_kernel_ab(model, s, tets < 5e4 ? 100 : 20));
      // The benchmark state (sudden confinement: nodes at ~1 m/s, so the displacement bound
      // rarely screens), and the block at rest without loads (every joint screened: the
      // upper bound of what skipping the check saves).
      const int ab_steps = tets < 5e4 ? 200 : 40;
      for (int t : o.threads) rows.push_back(joint_sweep_ab(model, s, t, ab_steps));
      rows.push_back(joint_screen_ab(model, s, 10, ab_steps, "confined"));
      fdem::Model rest = model;
      rest.loads.clear();
      for (double& g : rest.gravity) g = 0.0;
      rows.push_back(joint_screen_ab(rest, s, 100, ab_steps, "at rest"));
    }
  }
  omp_set_num_threads(saved);
  add_growth_rows(rows, o.threads);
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
