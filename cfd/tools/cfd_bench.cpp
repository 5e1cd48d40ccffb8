// cfd_bench: runs the cfd stage for a case file holding `nozzle`, `fluid` and `cfd` blocks
// and prints the validation figures (docs/validation.md, section CFD).
//   cfd_bench CASE.yaml OUT_DIR [--jobs N] [--mesh LEVEL] [--standoffs 3,4 (mm)]
//   cfd_bench subset IN.h5 OUT_BASE --standoffs 3,4   (writes OUT_BASE.h5 and OUT_BASE.csv)
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "cfd/cfd_settings.hpp"
#include "cfd/cfd_stage.hpp"
#include "cfd/profile_import.hpp"
#include "cfd/profile_metrics.hpp"
#include "common/config.hpp"
#include "common/error.hpp"
#include "common/files.hpp"
#include "common/log.hpp"
#include "common/manifest.hpp"
#include "common/nozzle.hpp"

using namespace jetgroove;
namespace fs = std::filesystem;

namespace {

struct Args {
  fs::path case_file, out_dir;
  int jobs = 1;
  std::string mesh;
  std::vector<double> standoffs;  // [m]
};

Args parse_args(int argc, char** argv) {
  Args a;
  std::vector<std::string> pos;
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) throw common::ConfigError(s + ": missing value");
      return argv[++i];
    };
    if (s == "--jobs") a.jobs = std::stoi(next());
    else if (s == "--mesh") a.mesh = next();
    else if (s == "--standoffs") {
      std::istringstream in(next());
      for (std::string t; std::getline(in, t, ',');) a.standoffs.push_back(std::stod(t) * 1e-3);
    } else pos.push_back(s);
  }
  if (pos.size() != 2)
    throw common::ConfigError("usage: cfd_bench CASE.yaml OUT_DIR [--jobs N] [--mesh coarse|medium|fine] "
                              "[--standoffs 3,4 (mm)]");
  a.case_file = pos[0];
  a.out_dir = pos[1];
  return a;
}

std::string report(const common::NozzleSetting& n, const cfd::ProfileSet& set, const common::Manifest& m) {
  std::ostringstream o;
  char line[512];
  const double dp = n.driving_pressure();
  o << "| s [mm] | s/d | cells | iterations | wall [s] | cpu [s] | p0-Pb [MPa] | (p0-Pb)/dP | r_half/d | F [N] | J [N] | F/J | Cd | Cv |\n"
       "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::vector<double> s, p0;
  for (const auto& pr : set.profiles) {
    const std::string name = cfd::standoff_dir_name(pr.standoff);
    const auto t = m.timings_s.find(name), cpu = m.timings_s.find(name + ".cpu");
    const auto note = m.notes.find(name);
    const double inc = cfd::stagnation_increment(pr, n.back_pressure);
    std::snprintf(line, sizeof line, "| %.3g | %.3g | %lld | %s | %.0f | %.0f | %.2f | %.4f | %.4f | %.1f | %.1f | %.4f | %.4f | %.4f |\n",
                  pr.standoff * 1e3, pr.standoff / n.diameter, pr.cell_count,
                  note == m.notes.end() ? "?" : note->second.substr(0, note->second.find(',')).c_str(),
                  t == m.timings_s.end() ? NAN : t->second, cpu == m.timings_s.end() ? NAN : cpu->second, inc * 1e-6, inc / dp,
                  cfd::half_width(pr, n.back_pressure) / n.diameter, pr.force, pr.momentum_flux,
                  pr.force / pr.momentum_flux, pr.cd, pr.cv);
    o << line;
    s.push_back(pr.standoff);
    p0.push_back(inc);
  }
  if (s.size() >= 3) {
    const cfd::CoreFit f = cfd::fit_core_length(s, p0);
    std::snprintf(line, sizeof line, "\ncore fit: x_c = %.3f mm = %.2f d, p_core = %.2f MPa (%.4f dP), rms %.2f MPa\n",
                  f.core_length * 1e3, f.core_length / n.diameter, f.core_pressure * 1e-6, f.core_pressure / dp,
                  f.rms * 1e-6);
    o << line;
  }
  return o.str();
}

// Copies the profiles at the requested standoffs (to 1 um) into a new .h5 and a CSV copy.
int subset(const Args& a) {
  const cfd::ProfileSet in = cfd::read_profiles(a.case_file);
  cfd::ProfileSet out{in.nozzle, in.source, {}};
  for (double s : a.standoffs)
    for (const auto& pr : in.profiles)
      if (std::abs(pr.standoff - s) < 1e-6) out.profiles.push_back(pr);
  if (out.profiles.size() != a.standoffs.size())
    throw common::ConfigError(a.case_file.string() + ": not every requested standoff is in the file");
  fs::path base = a.out_dir;
  cfd::write_profiles(base.replace_extension(".h5"), out);
  cfd::write_profile_csv(base.replace_extension(".csv"), out);
  return 0;
}

int run(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "subset") return subset(parse_args(argc - 1, argv + 1));
  const Args a = parse_args(argc, argv);
  common::KeySpec root = common::KeySpec::map("", "cfd benchmark case",
                                              {common::nozzle_schema(), common::fluid_schema(), cfd::cfd_schema()});
  const common::Config cfg = common::Config::load(a.case_file, root);
  const common::NozzleSetting n = common::parse_nozzle(cfg.root());
  cfd::CfdSettings s = cfd::parse_cfd_settings(cfg.root().map("cfd"));
  if (!a.mesh.empty()) s.mesh_level = a.mesh;
  if (!a.standoffs.empty()) s.standoffs = a.standoffs;
  cfd::run_cfd(n, s, a.out_dir, a.jobs, cfg.defaults_used());
  const cfd::ProfileSet set = cfd::read_profiles(a.out_dir / "pressure_profiles.h5");
  const auto m = common::Manifest::read(a.out_dir);
  const std::string text = report(n, set, *m);
  std::cout << text;
  common::write_file_atomic(a.out_dir / "report.md", text);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const common::Error& e) {
    std::cerr << "cfd_bench: " << e.kind() << ": " << e.what() << "\n";
    return static_cast<int>(e.exit_code());
  } catch (const std::exception& e) {
    std::cerr << "cfd_bench: " << e.what() << "\n";
    return 3;
  }
}
