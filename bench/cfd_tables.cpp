// Run time against error, table (b) of issue 9: the cfd stage at s = 3 mm on the benchmark
// nozzle (cfd/cases/benchmark.yaml) for each mesh level, as cfd/tools/cfd_bench does.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "bench/bench.hpp"
#include "cfd/cfd_settings.hpp"
#include "cfd/cfd_stage.hpp"
#include "cfd/profile_metrics.hpp"
#include "common/config.hpp"
#include "common/error.hpp"
#include "common/log.hpp"
#include "common/manifest.hpp"
#include "common/nozzle.hpp"

namespace jetgroove::bench {

using common::cat;

namespace {

constexpr double kStandoff = 3e-3;  // [m] the model's standoff (docs/validation.md)

// JETGROOVE_BENCH_CFD_LEVELS (comma list, e.g. "coarse") limits the levels; default all three.
std::vector<std::string> mesh_levels() {
  const char* env = std::getenv("JETGROOVE_BENCH_CFD_LEVELS");
  if (!env || !*env) return {"coarse", "medium", "fine"};
  std::vector<std::string> out;
  std::istringstream in(env);
  for (std::string t; std::getline(in, t, ',');) {
    if (t != "coarse" && t != "medium" && t != "fine")
      throw common::ConfigError(cat("JETGROOVE_BENCH_CFD_LEVELS: unknown mesh level \"", t,
                                    "\"; expected a comma list of coarse, medium, fine"));
    out.push_back(t);
  }
  return out;
}

// One level: runs the stage into a scratch directory and reads its profile and manifest.
BenchRow run_level(const common::NozzleSetting& n, cfd::CfdSettings s, const std::string& level) {
  s.mesh_level = level;
  s.standoffs = {kStandoff};
  const auto dir = std::filesystem::temp_directory_path() / "jetgroove-bench-cfd" / level;
  std::filesystem::remove_all(dir);
  cfd::run_cfd(n, s, dir, 1);
  const cfd::ProfileSet set = cfd::read_profiles(dir / "pressure_profiles.h5");
  const auto man = common::Manifest::read(dir);
  if (set.profiles.size() != 1 || !man)
    throw common::IoError(cat(dir.string(), ": expected one profile and a manifest from the cfd stage"));
  const cfd::Profile& pr = set.profiles[0];
  const std::string name = cfd::standoff_dir_name(kStandoff);
  const auto timing = [&](const std::string& key) {
    const auto it = man->timings_s.find(key);
    return it == man->timings_s.end() ? NAN : it->second;
  };
  const auto note = man->notes.find(name);  // "<n> iterations, <stop reason>, ..."
  BenchRow r{"cfd_mesh_levels", {{"level", level}, {"standoff_mm", "3"}}, {}};
  r.figures["cells"] = static_cast<double>(pr.cell_count);
  r.figures["iterations"] = note == man->notes.end() ? NAN : std::atof(note->second.c_str());
  r.figures["wall_s"] = timing(name);
  r.figures["cpu_s"] = timing(name + ".cpu");
  r.figures["p0_minus_pb_Pa"] = cfd::stagnation_increment(pr, n.back_pressure);
  r.figures["p0_minus_pb_over_dP"] = r.figures["p0_minus_pb_Pa"] / n.driving_pressure();
  r.figures["r_half_over_d"] = cfd::half_width(pr, n.back_pressure) / n.diameter;
  r.figures["force_over_momentum_flux"] = pr.force / pr.momentum_flux;
  r.figures["cv"] = pr.cv;
  r.figures["load_average_1min"] = load_average();
  std::filesystem::remove_all(dir);
  common::log_info("bench") << "cfd " << level << " at 3 mm: " << pr.cell_count << " cells, wall "
                            << r.figures["wall_s"] << " s, cpu " << r.figures["cpu_s"] << " s, p0-Pb "
                            << r.figures["p0_minus_pb_Pa"] * 1e-6 << " MPa, r_half/d " << r.figures["r_half_over_d"];
  return r;
}

}  // namespace

std::vector<BenchRow> cfd_benchmarks_mesh_levels(const BenchOptions& o) {
  if (o.quick) {
    common::log_info("bench") << "cfd_mesh_levels: full bench only (the fine level takes ~10 min)";
    return {};
  }
  const std::filesystem::path file = std::filesystem::path(JETGROOVE_SOURCE_DIR) / "cfd/cases/benchmark.yaml";
  const common::KeySpec root = common::KeySpec::map(
      "", "cfd benchmark case", {common::nozzle_schema(), common::fluid_schema(), cfd::cfd_schema()});
  const common::Config cfg = common::Config::load(file, root);
  const common::NozzleSetting n = common::parse_nozzle(cfg.root());
  const cfd::CfdSettings s = cfd::parse_cfd_settings(cfg.root().map("cfd"));
  std::vector<BenchRow> rows;
  for (const std::string& level : mesh_levels()) rows.push_back(run_level(n, s, level));
  // Change to the finest level run: the discretisation error estimate of each level [-].
  const BenchRow& fine = rows.back();
  for (BenchRow& r : rows) {
    r.params["finest_level"] = fine.params.at("level");
    for (const char* k : {"p0_minus_pb_Pa", "r_half_over_d"})
      r.figures[cat(k, "_change_to_finest_fraction")] = r.figures[k] / fine.figures.at(k) - 1.0;
  }
  return rows;
}

}  // namespace jetgroove::bench
