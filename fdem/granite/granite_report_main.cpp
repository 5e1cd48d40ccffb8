// granite_report: validation command for the granite microstructure (docs/validation.md
// "Granite"): per seed, generation and 1e6-centroid assignment times, realised fractions and
// grain sizes, jet targets for every location option, and a section PNG.
//   granite_report [--edge MM] [--seeds 1,2,3] [--grid N] [--out DIR]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "common/log.hpp"
#include "fdem/granite/jet_target.hpp"
#include "fdem/granite/microstructure.hpp"
#include "fdem/granite/section_image.hpp"

using namespace jetgroove;
using namespace jetgroove::fdem;

namespace {

struct Args {
  double edge = 0.020;           // [m] cube edge
  std::vector<uint64_t> seeds{1, 2, 3, 4, 5};
  int grid = 100;                // centroids per side (grid^3 in total)
  std::string out = "granite_report";
};

Args parse_args(int argc, char** argv) {
  Args a;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--edge") a.edge = std::atof(v.c_str()) * 1e-3;
    else if (k == "--grid") a.grid = std::atoi(v.c_str());
    else if (k == "--out") a.out = v;
    else if (k == "--seeds") {
      a.seeds.clear();
      for (size_t p = 0; p < v.size();) {
        const size_t q = v.find(',', p);
        a.seeds.push_back(std::strtoull(v.substr(p, q - p).c_str(), nullptr, 10));
        p = q == std::string::npos ? v.size() : q + 1;
      }
    } else throw common::ConfigError("granite_report: unknown option " + k + " (--edge MM, --seeds a,b, --grid N, --out DIR)");
  }
  return a;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void report_seed(const Args& a, const MaterialLibrary& lib, uint64_t seed) {
  MicrostructureSpec spec;
  spec.region.lo = {-0.5 * a.edge, -0.5 * a.edge, -a.edge};
  spec.region.hi = {0.5 * a.edge, 0.5 * a.edge, 0.0};
  spec.seed = seed;
  spec.minerals = lib.composition;
  auto t0 = std::chrono::steady_clock::now();
  const Microstructure ms = generate_microstructure(spec);
  const double t_gen = seconds_since(t0);
  std::vector<double> c;
  c.reserve(3 * size_t(a.grid) * a.grid * a.grid);
  for (int k = 0; k < a.grid; ++k)
    for (int j = 0; j < a.grid; ++j)
      for (int i = 0; i < a.grid; ++i) {
        const int ijk[3] = {i, j, k};
        for (int d = 0; d < 3; ++d)
          c.push_back(spec.region.lo[d] + (ijk[d] + 0.5) * (spec.region.hi[d] - spec.region.lo[d]) / a.grid);
      }
  t0 = std::chrono::steady_clock::now();
  const auto tg = assign_grains(ms, c.data(), c.size() / 3);
  const double t_assign = seconds_since(t0);
  std::printf("seed %llu: %d grains, %d tuning iterations, generation %.2f s, %zu centroids assigned in %.3f s\n",
              static_cast<unsigned long long>(seed), ms.grain_count(), ms.iterations, t_gen, tg.size(), t_assign);
  for (const auto& s : microstructure_report(ms, spec, tg, {}))
    std::printf("  %-9s fraction %.4f (req %.2f, %+5.2f %%)  mean size %.2f mm (req %.2f, %+5.1f %%)  range %.2f-%.2f mm  %d grains\n",
                lib.minerals[s.mineral].name.c_str(), s.realised_fraction, s.requested_fraction,
                100 * (s.realised_fraction / s.requested_fraction - 1), s.realised_mean_size * 1e3,
                s.requested_mean_size * 1e3, 100 * (s.realised_mean_size / s.requested_mean_size - 1),
                s.realised_min_size * 1e3, s.realised_max_size * 1e3, s.grains);
  JetTarget last;
  for (auto mode : {JetTargetMode::FeldsparCenter, JetTargetMode::QuartzCenter, JetTargetMode::BiotiteQuartzBoundary}) {
    JetTargetSpec js;
    js.mode = mode;
    last = place_jet(ms, lib, js);
    // Minerals within 2 um of the axis (two of them on a boundary).
    std::string seen;
    for (int k = 0; k < 16; ++k) {
      const double a = 2.0 * 3.14159265358979 * k / 16;
      const double p[3] = {last.x + 2e-6 * std::cos(a), last.y + 2e-6 * std::sin(a), -1e-9};
      const std::string& name = lib.minerals[ms.grain_mineral[ms.locate(p)]].name;
      if (seen.find(name) == std::string::npos) seen += (seen.empty() ? "" : " + ") + name;
    }
    std::printf("  jet %-24s axis (%+.3f, %+.3f) mm on %s\n", jet_target_mode_name(mode), last.x * 1e3, last.y * 1e3,
                seen.c_str());
  }
  write_section_png(a.out + "/section_seed" + std::to_string(seed) + ".png", ms, lib, &last);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Args a = parse_args(argc, argv);
    common::set_log_level(common::LogLevel::Warn);
    const MaterialLibrary lib = load_material_library(std::string(JETGROOVE_SOURCE_DIR) + "/cases/materials/sidobre.yaml");
    for (uint64_t s : a.seeds) report_seed(a, lib, s);
    return 0;
  } catch (const common::Error& e) {
    std::fprintf(stderr, "granite_report: %s: %s\n", e.kind(), e.what());
    return static_cast<int>(e.exit_code());
  }
}
