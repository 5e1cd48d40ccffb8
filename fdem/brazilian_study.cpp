// Brazilian case file, study variants (seeds x DI x mesh sizes, rate check) and the command's
// summary tables (see brazilian.hpp).
#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/error.hpp"
#include "common/files.hpp"
#include "common/log.hpp"
#include "common/plot.hpp"
#include "fdem/brazilian.hpp"

namespace jetgroove::fdem {

using common::cat;
using common::ConfigView;
using common::KeySpec;

KeySpec brazilian_file_schema() {
  std::vector<KeySpec> keys = brazilian_test_keys();
  keys.push_back(KeySpec::string("material_file", "rock material library, relative to this file's folder; its "
                                                  "Macro row is the homogeneous disc"));
  keys.push_back(KeySpec::map(
      "microstructure", "granite microstructure filling the disc; absent: homogeneous Macro",
      {KeySpec::integer("seed", "microstructure seed").min(0),
       KeySpec::number("defect_intensity", "", "DI: fraction of microstructure joints made flaws").fraction(),
       KeySpec::integer("defect_seed", "seed of the flaw choice; absent: seed").min(0).optional(),
       composition_schema("minerals", "fractions and grain sizes; absent: the material file's composition")
           .optional()})
                     .optional());
  keys.push_back(KeySpec::map(
      "study", "variants run by the command (every combination)",
      {KeySpec::number_list("mesh_sizes", "m", "mesh sizes; absent: mesh_size").optional(),
       KeySpec::number_list("defect_intensities", "", "DI values (microstructure); absent: its defect_intensity")
           .optional(),
       KeySpec::number_list("seeds", "", "microstructure seeds (integers); absent: its seed").optional(),
       KeySpec::boolean("rate_check", "also run the first variant at half the platen speed").def("false")})
                     .optional());
  return KeySpec::map("", "Brazilian-disc test file", {KeySpec::map("brazilian", "Brazilian-disc virtual test", keys)});
}

namespace {

BrazilianRun base_run(const ConfigView& v) {
  BrazilianRun r;
  r.spec = parse_brazilian(v);
  const std::filesystem::path given = v.string("material_file");
  r.material_file = given.is_absolute() ? given : std::filesystem::path(v.loc("material_file").file).parent_path() / given;
  if (!std::filesystem::exists(r.material_file))
    v.fail("material_file", cat("material library not found: ", r.material_file.string()));
  r.library = load_material_library(r.material_file);
  if (v.has("microstructure")) {
    const ConfigView m = v.map("microstructure");
    r.spec.microstructure = true;
    r.granite.microstructure.seed = static_cast<uint64_t>(m.integer("seed"));
    r.granite.defect_intensity = m.number("defect_intensity");
    r.granite.defect_seed = m.has("defect_seed") ? static_cast<uint64_t>(m.integer("defect_seed"))
                                                 : r.granite.microstructure.seed;
    r.granite.microstructure.minerals =
        m.has("minerals") ? parse_composition(m.maps("minerals"), m, "minerals", r.library) : r.library.composition;
  }
  return r;
}

std::string variant_label(const BrazilianRun& r) {
  std::ostringstream os;
  os << (r.spec.microstructure ? "micro" : "macro") << "_h" << std::lround(r.spec.mesh_size * 1e6) << "um";
  if (r.spec.microstructure) os << "_di" << std::lround(r.granite.defect_intensity * 100) << "_s" << r.granite.microstructure.seed;
  return os.str();
}

std::vector<double> list_or(const ConfigView& st, const char* key, double fallback) {
  return st.has(key) ? st.numbers(key) : std::vector<double>{fallback};
}

}  // namespace

std::vector<BrazilianRun> load_brazilian_study(const std::filesystem::path& file) {
  const auto cfg = common::Config::load(file, brazilian_file_schema());
  const ConfigView v = cfg.root().map("brazilian");
  const BrazilianRun base = base_run(v);
  std::vector<double> hs{base.spec.mesh_size}, dis{base.granite.defect_intensity},
      seeds{static_cast<double>(base.granite.microstructure.seed)};
  bool rate_check = false;
  if (v.has("study")) {
    const ConfigView st = v.map("study");
    if (!base.spec.microstructure && (st.has("seeds") || st.has("defect_intensities")))
      st.fail("seeds", "seeds and defect_intensities need the microstructure block");
    hs = list_or(st, "mesh_sizes", hs[0]);
    dis = list_or(st, "defect_intensities", dis[0]);
    seeds = list_or(st, "seeds", seeds[0]);
    rate_check = st.boolean("rate_check");
    for (double h : hs)
      if (!(h > 0.0) || h > base.spec.diameter / 10.0) st.fail("mesh_sizes", "expected sizes in (0, D / 10]");
    for (double s : seeds)
      if (s < 0 || s != std::floor(s)) st.fail("seeds", "expected non-negative integers");
  }
  std::vector<BrazilianRun> runs;
  for (double h : hs)
    for (double di : dis)
      for (double seed : seeds) {
        BrazilianRun r = base;
        r.spec.mesh_size = h;
        // A mesh study refines the contact zone by the same factor as the rest of the disc.
        r.spec.contact_mesh_size = base.spec.contact_mesh_size * h / base.spec.mesh_size;
        r.granite.defect_intensity = di;
        r.granite.microstructure.seed = static_cast<uint64_t>(seed);
        if (!(v.has("microstructure") && v.map("microstructure").has("defect_seed")))
          r.granite.defect_seed = r.granite.microstructure.seed;
        r.label = variant_label(r);
        runs.push_back(std::move(r));
      }
  if (rate_check) {
    BrazilianRun r = runs.front();
    r.spec.platen_speed *= 0.5;
    r.spec.ramp_time *= 2.0;
    r.label += "_half_rate";
    runs.push_back(std::move(r));
  }
  return runs;
}

namespace {

struct Stats {
  double mean = 0.0, sd = 0.0, lo = 0.0, hi = 0.0;
  int n = 0;
};
Stats stats(const std::vector<double>& v) {
  Stats s;
  s.n = static_cast<int>(v.size());
  if (v.empty()) return s;
  s.lo = s.hi = v[0];
  for (double x : v) {
    s.mean += x / s.n;
    s.lo = std::min(s.lo, x);
    s.hi = std::max(s.hi, x);
  }
  for (double x : v) s.sd += s.n > 1 ? (x - s.mean) * (x - s.mean) / (s.n - 1) : 0.0;
  s.sd = std::sqrt(s.sd);
  return s;
}

std::string group_of(const BrazilianRun& r) {
  std::ostringstream os;
  os << (r.spec.microstructure ? "micro" : "macro") << " h " << r.spec.mesh_size * 1e3 << " mm";
  if (r.spec.microstructure) os << " DI " << r.granite.defect_intensity;
  if (r.label.find("_half_rate") != std::string::npos) os << " half rate";
  return os.str();
}

void write_summary(const std::filesystem::path& dir, const std::vector<BrazilianRun>& runs,
                   const std::vector<BrazilianResult>& res) {
  std::ostringstream csv, md;
  csv.precision(8);
  md.precision(4);
  csv << "label,microstructure,mesh_size_m,defect_intensity,seed,platen_speed_m_per_s,tets,joints,steps,cpu_s,"
         "peak_force_N,strength_Pa,strength_over_T,first_crack_x_m,first_crack_y_m,first_crack_central,"
         "first_damage_x_m,first_damage_y_m,first_damage_central,jaws,contact_angle_deg,corrected_strength_Pa,"
         "corrected_strength_over_T,first_crack_mode\n";
  md << "sigma_t = 2P / (pi D t); corrected = k sigma_t, k the Hondros centre-stress factor of the loaded arc 2 alpha "
        "at the peak (the value compared with T)\n\n"
        "| run | tets | steps | CPU s | P [N] | sigma_t [MPa] | sigma_t / T | 2 alpha [deg] | k | corrected / T | "
        "first crack (x, y) [mm] | mode | central third | first damage (x, y) [mm] | central third |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::vector<std::pair<std::string, std::vector<double>>> groups;
  for (size_t i = 0; i < runs.size(); ++i) {
    const BrazilianRun& r = runs[i];
    const BrazilianResult& x = res[i];
    const FirstCrack& c = x.first_crack;
    csv << r.label << ',' << r.spec.microstructure << ',' << r.spec.mesh_size << ',' << r.granite.defect_intensity << ','
        << r.granite.microstructure.seed << ',' << r.spec.platen_speed << ',' << x.tets << ',' << x.joints << ','
        << x.steps << ',' << x.cpu_s << ',' << x.peak_force << ',' << x.strength << ','
        << x.strength / x.reference_strength << ',' << c.x << ',' << c.y << ',' << c.central << ','
        << x.first_damage.x << ',' << x.first_damage.y << ',' << x.first_damage.central << ','
        << (r.spec.jaws == JawShape::Arc ? "arc" : "flat") << ',' << x.contact_angle * 180.0 / M_PI << ','
        << x.corrected_strength << ',' << x.corrected_strength / x.reference_strength << ',' << failure_mode_name(c.mode)
        << '\n';
    md << "| " << r.label << " | " << x.tets << " | " << x.steps << " | " << x.cpu_s << " | " << x.peak_force << " | "
       << x.strength * 1e-6 << " | " << x.strength / x.reference_strength << " | "
       << x.contact_angle * 180.0 / M_PI << " | " << x.centre_factor << " | "
       << x.corrected_strength / x.reference_strength << " | " << (c.found ? "" : "none ") << c.x * 1e3 << ", "
       << c.y * 1e3 << " | " << failure_mode_name(c.mode) << " | " << (c.central ? "yes" : "no") << " | " << x.first_damage.x * 1e3
       << ", " << x.first_damage.y * 1e3 << " | " << (x.first_damage.central ? "yes" : "no") << " |\n";
    const std::string g = group_of(r);
    auto it = std::find_if(groups.begin(), groups.end(), [&](const auto& p) { return p.first == g; });
    if (it == groups.end()) it = groups.insert(groups.end(), {g, {}});
    it->second.push_back(x.strength);
  }
  md << "\n| group | n | mean sigma_t [MPa] | sd [MPa] | min | max |\n|---|---|---|---|---|---|\n";
  for (const auto& [g, v] : groups) {
    const Stats s = stats(v);
    md << "| " << g << " | " << s.n << " | " << s.mean * 1e-6 << " | " << s.sd * 1e-6 << " | " << s.lo * 1e-6 << " | "
       << s.hi * 1e-6 << " |\n";
  }
  if (runs.size() > 1 && runs.back().label.find("_half_rate") != std::string::npos)
    md << "\nrate sensitivity |P_half / P - 1| = " << rate_sensitivity(res.front().peak_force, res.back().peak_force)
       << " (quasi-static below 0.03)\n";
  common::write_file_atomic(dir / "study.csv", csv.str());
  common::write_file_atomic(dir / "study.md", md.str());
}

void plot_curves(const std::filesystem::path& dir, const std::vector<BrazilianRun>& runs,
                 const std::vector<BrazilianResult>& res) {
  common::PlotSpec spec{"Brazilian disc: force against platen closure", "closure [mm]", "force P [kN]", false, false, {}};
  for (size_t i = 0; i < runs.size(); ++i) {
    common::PlotSeries s{runs[i].label, {}, {}, "-"};
    for (size_t k = 0; k < res[i].time.size(); ++k) {
      s.x.push_back(2e3 * res[i].displacement[k]);
      s.y.push_back(1e-3 * res[i].force[k]);
    }
    spec.series.push_back(std::move(s));
  }
  common::plot_png(dir / "curves.png", spec);
}

}  // namespace

int brazilian_command(const std::filesystem::path& file, const std::filesystem::path& runs_dir) {
  const std::vector<BrazilianRun> runs = load_brazilian_study(file);
  const std::filesystem::path dir = runs_dir / "brazilian" / file.stem();
  std::filesystem::create_directories(dir);
  std::vector<BrazilianResult> res;
  for (const BrazilianRun& r : runs) {
    common::log_info("brazilian") << "variant " << res.size() + 1 << " of " << runs.size() << ": " << r.label;
    res.push_back(run_brazilian(r, dir / r.label));
    // Rewritten after every variant, so a long study shows its progress and keeps what finished.
    write_summary(dir, std::vector<BrazilianRun>(runs.begin(), runs.begin() + res.size()), res);
  }
  plot_curves(dir, runs, res);
  common::log_info("brazilian") << "results in " << (dir / "study.md").string();
  return 0;
}

}  // namespace jetgroove::fdem
