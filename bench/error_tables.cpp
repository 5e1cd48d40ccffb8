// Run time against error (issue 9, point 6): (a) elastic half-space under a quadratic load,
// centre deflection error vs element size vs time; (d) time-step safety factor vs energy-audit
// residual vs time. Small models: each table takes well under a minute.
#include <omp.h>

#include <cmath>
#include <ctime>
#include <string>

#include "bench/bench.hpp"
#include "common/config.hpp"
#include "common/error.hpp"
#include "common/log.hpp"
#include "fdem/model_builder.hpp"
#include "fdem/run_model.hpp"

namespace jetgroove::bench {

using common::cat;

namespace {

double cpu_now() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

// (a) The set-up of tests/fdem/model_builder_test.cpp (ElasticBlock): quarter block of edge
// 6a, quadratic load p0 (1 - r^2/a^2), a = 1 mm, refined zone 1.5 a, continuum, equilibrium
// by the damped phase; reference: Boussinesq half-space corrected for the finite depth.
constexpr double kE = 50e9, kNu = 0.25, kRho = 2600.0, kP0 = 20e6, kA = 1e-3;

double quadratic_load(double r) { return r < kA ? kP0 * (1.0 - r * r / (kA * kA)) : 0.0; }

double halfspace_reference(double depth) {
  const int n = 2000;
  double w = 0.0;  // displacement of the half-space at `depth` below the load centre [m]
  for (int i = 0; i < n; ++i) {
    const double r = (i + 0.5) * kA / n, R = std::sqrt(r * r + depth * depth);
    const double dP = quadratic_load(r) * 2.0 * M_PI * r * kA / n;
    w += dP * (1.0 + kNu) / (2.0 * M_PI * kE * R) * (2.0 * (1.0 - kNu) + depth * depth / (R * R));
  }
  return (4.0 / 3.0) * (1 - kNu * kNu) * kP0 * kA / kE - w;
}

fdem::FdemSettings halfspace_settings(double len, double h_fine) {
  fdem::FdemSettings s;
  s.mesh.source = fdem::MeshSource::Box;
  s.mesh.box.domain = {{0, 0, -len}, {len, len, 0}};
  s.mesh.box.refined = {{0, 0, -1.5 * kA}, {1.5 * kA, 1.5 * kA, 0}};
  s.mesh.box.h_fine = h_fine;
  s.mesh.box.h_coarse = 2 * kA;
  s.mesh.box.transition = 2.0 * kA;
  s.material = {kRho, kE, kNu, 0.0};
  s.jointed = false;
  s.joints = {1e12, 2e12, 0.5, 1e6, 1e6, 10.0, 10.0};
  s.end_time = 1e-12;
  s.solver.safety_factor = 2.0;
  s.solver.audit_interval = 200;
  s.solver.audit_tolerance = 0.05;
  s.equilibrium = {true, 0.0, 1e-7, 1.0, 0.0};
  s.loads.gravity = {0, 0, 0};
  s.loads.constraints = {{"xmin", "x"}, {"ymin", "y"}, {"zmin", "xyz"}};
  s.loads.jet = true;
  return s;
}

std::vector<BenchRow> halfspace_table(const BenchOptions& o) {
  std::vector<BenchRow> rows;
  const double len = 6 * kA, ref = halfspace_reference(len);
  omp_set_num_threads(o.threads.front());  // one thread: CPU time is honest on a shared machine
  for (double div : o.quick ? std::vector<double>{2, 3} : std::vector<double>{2, 3, 4, 6}) {
    const fdem::FdemSettings s = halfspace_settings(len, kA / div);
    const fdem::TetMesh mesh = fdem::make_mesh(s.mesh);
    fdem::PressureField field = [](const double* xyz, std::size_t n, double, double* p) {
      for (std::size_t i = 0; i < n; ++i) p[i] = quadratic_load(std::hypot(xyz[3 * i], xyz[3 * i + 1]));
    };
    double w = 0.0;
    const double c0 = cpu_now();
    const fdem::RunResult rr = fdem::run_model(s, fdem::build_model(s, mesh, field), {},
                                               [&](const fdem::Simulation& sim) {
      w = fdem::axis_surface_deflection(sim);
    });
    BenchRow r{"fdem_halfspace_error", {{"h_fine", cat("a/", div)}, {"tets", cat(mesh.tet_count())},
                                        {"threads", cat(o.threads.front())}}, {}};
    r.figures["relative_error"] = std::abs(w / ref - 1.0);
    r.figures["wall_time_s"] = rr.wall_s;
    r.figures["cpu_time_s"] = cpu_now() - c0;
    r.figures["steps"] = double(rr.steps + rr.equilibrium_steps);
    r.figures["load_average_1min"] = load_average();
    common::log_info("bench") << "half-space, h_fine a/" << div << " (" << mesh.tet_count()
                              << " tets): error " << 100 * r.figures["relative_error"] << " %, wall "
                              << rr.wall_s << " s";
    rows.push_back(r);
  }
  return rows;
}

// (d) The confined, fully jointed Macro block of fdem_intact_step (~1e4 tets), confinement
// applied at once (no equilibrium phase): the stress waves make the audit's quadrature
// residual visible. Error: the largest relative audit residual over 2 us.
std::vector<BenchRow> safety_factor_table(const BenchOptions& o) {
  std::vector<BenchRow> rows;
  omp_set_num_threads(o.threads.front());  // one thread: CPU time is honest on a shared machine
  for (double sf : {0.25, 0.5, 1.0, 1.5}) {
    const fdem::FdemSettings s = macro_block_settings(
        0.78e-3, cat("{end_time: 2e-6, audit_interval: 20, audit_tolerance: 1.0, early_stop: {enabled: false}, safety_factor: ", sf, "}"));
    const fdem::TetMesh mesh = fdem::make_mesh(s.mesh);
    BenchRow r{"fdem_safety_factor", {{"safety_factor", cat(sf)}, {"tets", cat(mesh.tet_count())},
                                      {"threads", cat(o.threads.front())}}, {}};
    const double c0 = cpu_now();
    try {
      const fdem::RunResult rr = fdem::run_model(s, fdem::build_model(s, mesh), {});
      r.figures["max_audit_relative_residual"] = rr.max_relative_residual;
      r.figures["wall_time_s"] = rr.wall_s;
      r.figures["steps"] = double(rr.steps);
      r.figures["dt_s"] = rr.time_step.dt;
    } catch (const common::NumericsError& e) {
      r.params["outcome"] = "unstable";  // the audit stopped the run (not finite / too large)
      common::log_warn("bench") << "safety factor " << sf << ": " << e.what();
    }
    r.figures["cpu_time_s"] = cpu_now() - c0;
    r.figures["load_average_1min"] = load_average();
    common::log_info("bench") << "safety factor " << sf << ": residual "
                              << r.figures["max_audit_relative_residual"] << ", cpu "
                              << r.figures["cpu_time_s"] << " s";
    rows.push_back(r);
  }
  return rows;
}

}  // namespace

std::vector<BenchRow> fdem_benchmarks_halfspace(const BenchOptions& o) { return halfspace_table(o); }
std::vector<BenchRow> fdem_benchmarks_safety(const BenchOptions& o) { return safety_factor_table(o); }

}  // namespace jetgroove::bench
