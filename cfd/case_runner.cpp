// Running one OpenFOAM case: meshing programs, the watched solver, failure diagnosis.
#include "cfd/case_runner.hpp"

#include <algorithm>
#include <csignal>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>

#include "cfd/extraction.hpp"
#include "cfd/raw_surface.hpp"
#include "cfd/subprocess.hpp"
#include "common/error.hpp"
#include "common/files.hpp"
#include "common/log.hpp"

namespace jetgroove::cfd {
namespace fs = std::filesystem;
using common::cat;
using common::ExternalToolError;

namespace {

// Reads what was appended to a growing file since the last call.
class FileTail {
public:
  explicit FileTail(fs::path p) : path_(std::move(p)) {}
  std::string read_new() {
    std::ifstream in(path_, std::ios::binary);
    if (!in) return "";
    in.seekg(0, std::ios::end);
    const std::streamoff end = in.tellg();
    if (end <= pos_) return "";
    in.seekg(pos_);
    std::string s(static_cast<std::size_t>(end - pos_), '\0');
    in.read(s.data(), static_cast<std::streamsize>(s.size()));
    pos_ = end;
    return s;
  }

private:
  fs::path path_;
  std::streamoff pos_ = 0;
};

ProcessSpec program(const fs::path& case_dir, const CfdSettings& s, const std::string& name) {
  ProcessSpec p;
  p.argv = {(fs::path(s.openfoam_bin_dir) / name).string()};
  p.cwd = case_dir;
  p.log = case_dir / ("log." + name);
  p.env = {{"WM_PROJECT_DIR", s.openfoam_dir}};
  return p;
}

void require_openfoam(const CfdSettings& s) {
  for (const char* prog : {"blockMesh", "extrudeMesh", "checkMesh", "simpleFoam"}) {
    const fs::path p = fs::path(s.openfoam_bin_dir) / prog;
    if (!fs::exists(p))
      throw ExternalToolError(cat("OpenFOAM not found: ", p.string(), " does not exist (Debian: apt-get install openfoam;"
                                  " or set cfd.openfoam_bin_dir)"));
  }
  if (!fs::exists(fs::path(s.openfoam_dir) / "etc" / "controlDict"))
    throw ExternalToolError(cat("OpenFOAM not found: ", s.openfoam_dir, "/etc/controlDict does not exist (set cfd.openfoam_dir"
                                " to the WM_PROJECT_DIR of the installation)"));
}

void run_step(const fs::path& case_dir, const CfdSettings& s, const std::string& name, CaseResult& out) {
  const ProcessSpec spec = program(case_dir, s, name);
  const ProcessResult r = run_process(spec);
  out.program_wall_s[name] = r.wall_s;
  out.program_cpu_s[name] = r.cpu_s;
  if (!r.ok())
    throw ExternalToolError(cat(name, " failed (", r.describe(), ") in ", case_dir.string(), "; end of ", spec.log.string(),
                                ":\n", tail_file(spec.log.string(), 25)));
}

// checkMesh exits 0 even when checks fail: read its verdict.
long long check_mesh(const fs::path& case_dir, const CfdSettings& s, CaseResult& out) {
  run_step(case_dir, s, "checkMesh", out);
  const fs::path log = case_dir / "log.checkMesh";
  const std::string text = common::read_file(log);
  static const std::regex failed("Failed ([0-9]+) mesh checks");
  std::smatch m;
  if (std::regex_search(text, m, failed) || text.find("Mesh OK.") == std::string::npos)
    throw ExternalToolError(cat("checkMesh: mesh check failed for ", case_dir.string(), " (", log.string(), "):\n",
                                tail_file(log.string(), 40)));
  static const std::regex cells("cells: +([0-9]+)");
  return std::regex_search(text, m, cells) ? std::stoll(m[1]) : 0;
}

}  // namespace

std::string openfoam_version_from_log(const fs::path& log) {
  std::ifstream in(log);
  static const std::regex build("Build +: +OPENFOAM=([0-9]+)( patch=([0-9]+))?");
  std::smatch m;
  for (std::string l; std::getline(in, l);)
    if (std::regex_search(l, m, build)) return cat("v", m[1].str(), m[3].matched ? " patch " + m[3].str() : "");
  return "unknown";
}

Profile extract_case(const fs::path& case_dir, const common::NozzleSetting& n, const MeshPlan& plan) {
  const fs::path pp = case_dir / "postProcessing";
  const fs::path target = latest_time_dir(pp / "targetPressure"), exit = latest_time_dir(pp / "exitPlane");
  const RawSurface wall = read_raw_surface(target / "p_target.raw");
  const WallProfile w = wall_profile(wall, n.density, n.back_pressure, plan.wedge_angle, plan.nozzle_radius);
  const ExitFlow f =
      exit_flow(read_raw_surface(exit / "U_exit.raw"), read_raw_surface(exit / "p_exit.raw"), n.density, plan.nozzle_radius,
                plan.n_core_r);
  Profile pr;
  pr.standoff = plan.standoff;
  pr.r = w.r;
  pr.p = w.p;
  pr.force = force_integral(pr.r, pr.p, n.back_pressure);
  pr.cell_count = plan.cell_count();
  pr.exit_velocity = f.bulk_velocity;
  pr.mass_flow = f.mass_flow;
  pr.momentum_flux = f.momentum_flux;
  pr.cd = f.mass_flow / (n.density * n.exit_area() * n.ideal_velocity());
  pr.cv = f.momentum_velocity / n.ideal_velocity();
  return pr;
}

namespace {

// Watches simpleFoam while it runs: feeds the residual log and the stagnation probe,
// decides divergence (stop with SIGTERM) and convergence: the targets are checked at the
// written iterations K, 2K, ... in order, each as soon as the log has passed it, and the
// first that passes is the result (the solver is stopped; later output is discarded).
class SolverWatch {
public:
  SolverWatch(const fs::path& case_dir, const common::NozzleSetting& n, const CfdSettings& s, const CaseProgressFn& progress)
      : log_(case_dir / "log.simpleFoam"), probe_(case_dir / "postProcessing" / "stagnation" / "0" / "p"),
        force_(case_dir / "postProcessing" / "targetForce" / "0" / "surfaceFieldValue.dat"), s_(s),
        p_ref_(n.driving_pressure() / n.density), progress_(progress) {}

  void poll(int pid) {
    residuals.feed(log_.read_new());
    read_probe();
    if (!diverged.empty() || stop_sent_) return;
    diverged = divergence();
    if (!diverged.empty()) {
      stop_process_group(pid);
      return;
    }
    if (check()) {
      stop_process_group(pid);
      stop_sent_ = true;
    }
    report();
  }
  // After the solver exited: the rest of the log, and the checks it ran past.
  void finish() {
    residuals.feed(log_.read_new());
    read_probe();
    exited_ = true;
    if (diverged.empty() && converged_iteration_ == 0) check();
  }

  ResidualLog residuals;
  std::vector<double> force_values;  // [m4/s2] area integral of kinematic p over the wedge patch
  std::string diverged;  // reason, "" if not
  int converged_iteration() const { return converged_iteration_; }  // 0 if not converged

private:
  // Appends the "iteration value" rows of a function-object file (comments skipped).
  static void read_series(FileTail& file, std::string& pending, std::vector<double>& values) {
    std::istringstream in(pending + file.read_new());
    pending.clear();
    for (std::string l; std::getline(in, l);) {
      if (in.eof()) {  // incomplete last line: keep for the next poll
        pending = l;
        break;
      }
      if (l.empty() || l[0] == '#') continue;
      double it = 0, v = 0;
      if (std::sscanf(l.c_str(), "%lf %lf", &it, &v) == 2) values.push_back(v);
    }
  }
  void read_probe() {
    read_series(probe_, pending_probe_, probe_values_);
    read_series(force_, pending_force_, force_values);
  }

  std::string divergence() const {
    if (residuals.saw_nan()) return "a non-finite value (NaN/inf) in the solver output";
    if (residuals.saw_fatal()) return "a fatal error in the solver output";
    for (const auto& [field, h] : residuals.history())
      for (double v : h)
        if (v > s_.blowup_residual) return cat("the ", field, " residual blew up to ", v);
    if (!probe_values_.empty() && std::abs(probe_values_.back()) > 100 * p_ref_)
      return cat("the stagnation pressure blew up to ", probe_values_.back(), " m2/s2 (dP/rho = ", p_ref_, ")");
    return "";
  }

  bool below_targets(std::size_t i) const {
    const auto& h = residuals.history();
    for (const auto& [field, v] : h) {
      if (field == "Uz" || i >= v.size()) continue;  // Uz: noise on a zero field of the wedge
      const double target = field == "p" ? s_.residuals.p : (field == "Ux" || field == "Uy") ? s_.residuals.u
                                                                                               : s_.residuals.turbulence;
      if (!(v[i] <= target)) return false;
    }
    return !h.empty();
  }

  // Last iteration whose residuals, probe and force rows are all complete: the log has
  // started the next one, and the function objects write an iteration's rows before that.
  int checked_through() const {
    const int complete = exited_ ? residuals.iterations() : residuals.iterations() - 1;
    return std::min({complete, static_cast<int>(probe_values_.size()), static_cast<int>(force_values.size())});
  }

  // Runs the due checks in order; true (and the iteration kept) at the first that passes.
  bool check() {
    for (; checked_through() >= next_check_; next_check_ += s_.check_interval)
      if (converged_at(next_check_)) {
        converged_iteration_ = next_check_;
        return true;
      }
    return false;
  }

  // Range (max - min) of rows [from, to) of a per-iteration series.
  static double range(const std::vector<double>& v, int from, int to) {
    const auto [lo, hi] = std::minmax_element(v.begin() + from, v.begin() + to);
    return *hi - *lo;
  }

  // The targets over the window of iterations (it - w, it]; iteration n is row n - 1.
  bool converged_at(int it) const {
    const int w = s_.converged_window;
    if (it < w) return false;
    for (int i = it - w; i < it; ++i)
      if (!below_targets(static_cast<std::size_t>(i))) return false;
    if (range(probe_values_, it - w, it) > s_.stagnation_tolerance * p_ref_) return false;
    // Force: steady over the whole window (max - min), which a transient passing through
    // an extremum cannot fake the way a comparison of two means can.
    return range(force_values, it - w, it) <= s_.force_tolerance * std::abs(force_values[it - 1]);
  }

  void report() {
    if (!progress_) return;
    CaseProgress cp{"simpleFoam", residuals.last_iteration(), ""};
    for (const char* f : {"p", "Ux", "Uy", "k", "omega", "epsilon"}) {
      const double v = residuals.last(f);
      if (!std::isnan(v)) cp.residuals += cat(cp.residuals.empty() ? "" : " ", f, " ", std::to_string(v).substr(0, 8));
    }
    progress_(cp);
  }

  FileTail log_, probe_, force_;
  const CfdSettings& s_;
  double p_ref_;
  CaseProgressFn progress_;
  std::string pending_probe_, pending_force_;
  std::vector<double> probe_values_;  // [m2/s2] kinematic stagnation pressure per iteration
  bool stop_sent_ = false, exited_ = false;
  int next_check_ = s_.check_interval, converged_iteration_ = 0;
};

std::string residual_excerpt(const ResidualLog& r) {
  std::string out;
  for (const auto& [field, h] : r.history()) out += cat("    ", field, ": last initial residual ", r.last(field), "\n");
  return out;
}

// Removes the time directories after iteration `it` (fields and sampled surfaces the solver
// wrote before it was stopped), so the case holds the converged iteration as its latest.
void discard_after(const fs::path& case_dir, int it) {
  for (const fs::path& dir : {case_dir, case_dir / "postProcessing" / "targetPressure", case_dir / "postProcessing" / "exitPlane"}) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec))
      if (time_of_dir(e) > it) fs::remove_all(e.path());
  }
}

}  // namespace

void run_solver(const fs::path& case_dir, const common::NozzleSetting& n, const CfdSettings& s,
                const CaseProgressFn& progress, CaseResult& out) {
  SolverWatch watch(case_dir, n, s, progress);
  const ProcessSpec spec = program(case_dir, s, "simpleFoam");
  // 0.1 s: the solver runs on past the converged iteration until a poll sees it (0.5 s was
  // ~40 coarse-mesh iterations, 8 % of the solve); a poll reads only the new log lines.
  const ProcessResult r = run_process(spec, [&](int pid) { watch.poll(pid); }, 0.1);
  watch.finish();
  out.program_wall_s["simpleFoam"] = r.wall_s;
  out.program_cpu_s["simpleFoam"] = r.cpu_s;
  out.residuals = watch.residuals;
  const int m = watch.converged_iteration();
  out.iterations = m > 0 ? m : watch.residuals.last_iteration();
  // Exact face-area force of the wedge patch, scaled to the full revolution [N].
  if (!watch.force_values.empty())
    out.patch_force = watch.force_values[std::min<std::size_t>(out.iterations, watch.force_values.size()) - 1] *
                      n.density * 360.0 / s.wedge_angle;
  const std::string log = spec.log.string();
  if (!watch.diverged.empty() || watch.residuals.saw_nan() || watch.residuals.saw_fatal()) {
    const int at = watch.residuals.trouble_line();
    const std::string excerpt =
        at > 0 ? excerpt_lines(common::read_file(spec.log), at - 12, at + 6) : tail_file(log, 25);
    throw ExternalToolError(cat("simpleFoam diverged in ", case_dir.string(), " at iteration ", out.iterations, ": ",
                                watch.diverged.empty() ? "the solver crashed" : watch.diverged, " (", r.describe(),
                                "); ", log, at > 0 ? cat(" around line ", at) : std::string(" (end)"), ":\n", excerpt));
  }
  const bool stopped_by_us = m > 0 && r.signal == SIGTERM;
  if (!r.ok() && !stopped_by_us)
    throw ExternalToolError(cat("simpleFoam failed (", r.describe(), ") in ", case_dir.string(), "; end of ", log, ":\n",
                                tail_file(log, 25)));
  if (m > 0) discard_after(case_dir, m);
  out.stop_reason = m > 0 ? "converged" : "iteration limit";
  if (m == 0) {
    const std::string msg = cat("simpleFoam did not converge within ", out.iterations, " iterations in ", case_dir.string(),
                                " (targets p ", s.residuals.p, ", U ", s.residuals.u, ", turbulence ", s.residuals.turbulence,
                                " for ", s.converged_window, " iterations, stagnation probe steady to ",
                                s.stagnation_tolerance, " dP/rho, target force to ", s.force_tolerance, "); ", log,
                                ":\n", residual_excerpt(watch.residuals),
                                tail_file(log, 10));
    if (s.require_convergence) throw ExternalToolError(msg);
    common::log_warn("cfd") << msg;
  }
}

CaseResult run_case(const fs::path& case_dir, const common::NozzleSetting& n, const CfdSettings& s, const MeshPlan& plan,
                    const CaseProgressFn& progress) {
  require_openfoam(s);
  CaseResult out;
  for (const char* step : {"blockMesh", "extrudeMesh"}) {
    if (progress) progress({step, 0, ""});
    run_step(case_dir, s, step, out);
  }
  if (progress) progress({"checkMesh", 0, ""});
  const long long cells = check_mesh(case_dir, s, out);
  if (progress) progress({"simpleFoam", 0, ""});
  run_solver(case_dir, n, s, progress, out);
  out.profile = extract_case(case_dir, n, plan);
  if (cells > 0) out.profile.cell_count = cells;
  out.profile.mesh_level = s.mesh_level;
  out.profile.turbulence_model = s.turbulence_model;
  out.profile.openfoam_version = openfoam_version_from_log(case_dir / "log.simpleFoam");
  out.profile.converged = out.stop_reason == "converged";
  if (progress) progress({"done", out.iterations, out.stop_reason});
  return out;
}

}  // namespace jetgroove::cfd
