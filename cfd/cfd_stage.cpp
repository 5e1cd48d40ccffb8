// Stage driver: the worker pool over standoffs, progress, outputs and manifest (skipping
// unchanged inputs is the pipeline runner's job).
#include "cfd/cfd_stage.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>

#include "cfd/case_runner.hpp"
#include "cfd/openfoam_case.hpp"
#include "cfd/profile_import.hpp"
#include "common/error.hpp"
#include "common/files.hpp"
#include "common/log.hpp"
#include "common/manifest.hpp"
#include "common/plot.hpp"
#include "common/progress.hpp"

namespace jetgroove::cfd {
namespace fs = std::filesystem;
using common::cat;

std::string standoff_dir_name(double standoff) {
  std::ostringstream o;
  o << "s_" << std::round(standoff * 1e7) / 1e4 << "mm";  // 0.1 um resolution
  return o.str();
}

std::string nozzle_yaml(const common::NozzleSetting& n) {
  std::ostringstream o;
  o.precision(17);
  o << "nozzle: {diameter: " << n.diameter << ", bore_length: " << n.bore_length
    << ", chamber_pressure: " << n.chamber_pressure << ", back_pressure: " << n.back_pressure
    << "}\nfluid: {density: " << n.density << ", viscosity: " << n.viscosity << "}\n";
  return o.str();
}

namespace {

std::string templates_hash(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  std::string all;
  for (const auto& f : files) all += fs::relative(f, dir).string() + "\n" + common::sha256_file(f) + "\n";
  return common::sha256_hex(all);
}

common::Manifest new_manifest(const common::NozzleSetting& n, const CfdSettings& s) {
  common::Manifest m;
  m.stage = "cfd";
  m.config_yaml = nozzle_yaml(n) + "cfd:\n" + [&] {
    std::istringstream in(settings_yaml(s));
    std::string out;
    for (std::string l; std::getline(in, l);) out += "  " + l + "\n";
    return out;
  }();
  if (s.source == CfdSource::Import) m.input_hashes["import_file"] = common::sha256_file(s.import_file);
  else m.input_hashes["templates"] = templates_hash(default_template_dir());
  m.versions = common::base_versions();
  m.outputs["profiles"] = "pressure_profiles.h5";
  return m;
}

}  // namespace

void import_profiles(const fs::path& in, const fs::path& out_h5, const common::NozzleSetting& nozzle) {
  ProfileSet set = read_profile_file(in, nozzle);
  write_profiles(out_h5, set);
  common::log_info("cfd") << "imported " << set.profiles.size() << " profile(s) from " << in.string() << " into "
                          << out_h5.string();
}

namespace {

struct Slot {
  CaseProgress progress;
  CaseResult result;
  std::exception_ptr error;
  double wall_s = 0;  // [s] whole case, meshing included
  bool done = false;
};

void write_residuals_csv(const fs::path& file, const ResidualLog& log) {
  std::ostringstream o;
  o << "iteration";
  for (const auto& [field, h] : log.history()) o << "," << field;
  o << "\n";
  const auto& its = log.iteration_numbers();
  for (std::size_t i = 0; i < its.size(); ++i) {
    o << its[i];
    for (const auto& [field, h] : log.history()) o << "," << (i < h.size() ? h[i] : std::nan(""));
    o << "\n";
  }
  common::write_file_atomic(file, o.str());
}

void run_one(const common::NozzleSetting& n, const CfdSettings& s, const fs::path& stage_dir, double standoff,
             Slot& slot, std::mutex& mu) {
  const auto t0 = std::chrono::steady_clock::now();
  const fs::path dir = stage_dir / standoff_dir_name(standoff);
  std::error_code ec;
  fs::remove_all(dir, ec);  // a stale case would mix old and new time directories
  const MeshPlan plan = plan_mesh(n, s, standoff);
  write_case(default_template_dir(), dir, case_substitutions(n, s, plan));
  CaseResult r = run_case(dir, n, s, plan, [&](const CaseProgress& p) {
    std::lock_guard<std::mutex> lock(mu);
    slot.progress = p;
  });
  write_residuals_csv(dir / "residuals.csv", r.residuals);
  std::lock_guard<std::mutex> lock(mu);
  slot.result = std::move(r);
  slot.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Runs every standoff, at most `jobs` at a time; the calling thread draws the progress.
std::vector<Slot> run_series(const common::NozzleSetting& n, const CfdSettings& s, const fs::path& stage_dir, int jobs) {
  const std::size_t count = s.standoffs.size();
  std::vector<Slot> slots(count);
  std::mutex mu;
  std::condition_variable finished;  // a case ended: the stage need not sleep out its tick
  std::size_t ended = 0, seen = 0;   // cases ended (under mu) / as the progress loop last saw
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  auto worker = [&] {
    for (std::size_t i; !failed && (i = next++) < count;) {
      try {
        run_one(n, s, stage_dir, s.standoffs[i], slots[i], mu);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mu);
        slots[i].error = std::current_exception();
        failed = true;  // no new cases; running ones finish
      }
      {
        std::lock_guard<std::mutex> lock(mu);
        slots[i].done = true;
        ++ended;
      }
      finished.notify_one();
    }
  };
  const int workers = std::max(1, std::min<int>(jobs, static_cast<int>(count)));
  common::log_info("cfd") << "running " << count << " standoff(s) on the " << s.mesh_level << " mesh, " << workers
                          << " at a time";
  std::vector<std::thread> pool;
  for (int w = 0; w < workers; ++w) pool.emplace_back(worker);
  common::Progress bar("cfd", "cfd", static_cast<double>(count) * s.iterations, "it", 15.0);
  for (bool all = false; !all;) {
    double done = 0;
    std::string extra;
    {
      std::unique_lock<std::mutex> lock(mu);
      finished.wait_for(lock, std::chrono::milliseconds(500), [&] { return ended != seen; });
      seen = ended;
      all = true;
      for (std::size_t i = 0; i < count; ++i) {
        all = all && (slots[i].done || (failed && slots[i].progress.phase.empty()));
        done += slots[i].done ? s.iterations : slots[i].progress.iteration;
        if (!slots[i].done && !slots[i].progress.phase.empty())
          extra += cat(" | ", standoff_dir_name(s.standoffs[i]).substr(2), " ", slots[i].progress.phase, " it ",
                       slots[i].progress.iteration, " ", slots[i].progress.residuals);
      }
    }
    bar.update(done, extra);
  }
  for (auto& t : pool) t.join();
  bar.finish();
  for (auto& sl : slots)
    if (sl.error) std::rethrow_exception(sl.error);
  return slots;
}

void write_summary(const fs::path& file, const common::NozzleSetting& n, const std::vector<Slot>& slots) {
  std::ostringstream o;
  o.precision(6);
  o << "standoff [m],p0 - Pb [Pa],(p0 - Pb)/dP,force [N],momentum_flux [N],force/momentum_flux,"
       "patch_force [N],patch_force/momentum_flux,cd,cv,"
       "exit_velocity [m/s],mass_flow [kg/s],cells,iterations,stop,wall_time [s],cpu_time [s]\n";
  for (const auto& sl : slots) {
    const Profile& p = sl.result.profile;
    const double p0 = p.p.front() - n.back_pressure;
    o << p.standoff << "," << p0 << "," << p0 / n.driving_pressure() << "," << p.force << "," << p.momentum_flux << ","
      << p.force / p.momentum_flux << "," << sl.result.patch_force << "," << sl.result.patch_force / p.momentum_flux
      << "," << p.cd << "," << p.cv << "," << p.exit_velocity << "," << p.mass_flow << ","
      << p.cell_count << "," << sl.result.iterations << "," << sl.result.stop_reason << "," << sl.wall_s << ","
      << [&] {
           double c = 0;
           for (const auto& [prog, t] : sl.result.program_cpu_s) c += t;
           return c;
         }()
      << "\n";
  }
  common::write_file_atomic(file, o.str());
}

// profiles.png: (p - Pb)/dP over r/d per standoff. A missing matplotlib only warns.
void plot_profiles(const fs::path& png, const ProfileSet& set) {
  common::PlotSpec spec{"Target-wall pressure (" + set.source + ")", "r / d", "(p - Pb) / dP", false, false, {}};
  const auto& n = set.nozzle;
  for (const auto& pr : set.profiles) {
    common::PlotSeries line{cat("s = ", pr.standoff * 1e3, " mm"), {}, {}, "-"};
    for (std::size_t i = 0; i < pr.r.size() && pr.r[i] <= 4 * n.diameter; ++i) {
      line.x.push_back(pr.r[i] / n.diameter);
      line.y.push_back((pr.p[i] - n.back_pressure) / n.driving_pressure());
    }
    spec.series.push_back(line);
  }
  try {
    common::plot_png(png, spec);
  } catch (const common::ExternalToolError& e) {
    common::log_warn("cfd") << "no plot: " << e.what();
  }
}

}  // namespace

void run_cfd(const common::NozzleSetting& n, const CfdSettings& s, const fs::path& stage_dir, int jobs,
             const std::vector<std::string>& defaults_used) {
  common::Manifest m = new_manifest(n, s);
  m.defaults_used = defaults_used;
  const auto t0 = std::chrono::steady_clock::now();
  const fs::path h5 = stage_dir / "pressure_profiles.h5";
  if (s.source == CfdSource::Import) {
    import_profiles(s.import_file, h5, n);
    m.notes["source"] = "import:" + s.import_file.string();
  } else {
    const std::vector<Slot> slots = run_series(n, s, stage_dir, jobs);
    ProfileSet set{n, "openfoam", {}};
    for (const auto& sl : slots) {
      set.profiles.push_back(sl.result.profile);
      const std::string name = standoff_dir_name(sl.result.profile.standoff);
      m.timings_s[name] = sl.wall_s;
      double cpu = 0;
      for (const auto& [prog, t] : sl.result.program_wall_s) m.timings_s[name + "." + prog] = t;
      for (const auto& [prog, t] : sl.result.program_cpu_s) m.timings_s[name + "." + prog + ".cpu"] = t, cpu += t;
      m.timings_s[name + ".cpu"] = cpu;
      m.outputs[name] = name + "/";
      m.notes[name] = cat(sl.result.iterations, " iterations, ", sl.result.stop_reason, ", ",
                          sl.result.profile.cell_count, " cells, patch force ", sl.result.patch_force, " N");
    }
    write_profiles(h5, set);
    write_summary(stage_dir / "summary.csv", n, slots);
    plot_profiles(stage_dir / "profiles.png", set);
    m.outputs["summary"] = "summary.csv";
    m.outputs["plot"] = "profiles.png";
    m.versions["openfoam"] = set.profiles.front().openfoam_version;
  }
  m.timings_s["total"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  m.write(stage_dir);
  common::log_info("cfd") << "wrote " << h5.string() << " (" << common::format_duration(m.timings_s["total"]) << ")";
}

void run_stage(const common::StageContext& ctx) {
  if (!ctx.config) throw common::InternalError("cfd::run_stage: no configuration in the stage context");
  const common::ConfigView root = ctx.config->root();
  const common::NozzleSetting n = common::parse_nozzle(root);
  const CfdSettings s = parse_cfd_settings(root.map("cfd"));
  std::vector<std::string> defaults;
  for (const auto& d : ctx.config->defaults_used())
    if (d.rfind("cfd.", 0) == 0) defaults.push_back(d);
  run_cfd(n, s, ctx.stage_dir("cfd"), ctx.jobs, defaults);
}

}  // namespace jetgroove::cfd
