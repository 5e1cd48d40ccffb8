// Report sections: nozzle setting, CFD profiles, fits and decay, pressure maps, crater
// metrics and history, crater section and depth profile, energy audit, wall time per stage.
#include "pipelines/report_stage.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <fstream>
#include <sstream>

#include "cfd/profiles/pressure_profiles.hpp"
#include "common/error.hpp"
#include "common/files.hpp"
#include "common/log.hpp"
#include "common/manifest.hpp"
#include "common/nozzle.hpp"
#include "common/plot.hpp"
#include "pipelines/crater_section.hpp"
#include "pipelines/pressure_map_plot.hpp"
#include "pipelines/report_document.hpp"
#include "pipelines/threshold_model.hpp"

namespace jetgroove::pipelines {

namespace fs = std::filesystem;
using common::cat;

namespace {

std::string num(double v, int precision = 4) {
  std::ostringstream os;
  os.precision(precision);
  os << v;
  return os.str();
}

// Rows of a small CSV with a header line.
struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  int column(const std::string& name) const {
    for (size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return int(i);
    return -1;
  }
};

Csv read_csv(const fs::path& p) {
  Csv c;
  std::ifstream in(p);
  std::string line;
  if (!std::getline(in, line)) return c;
  std::stringstream hs(line);
  for (std::string h; std::getline(hs, h, ',');) c.header.push_back(h);
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    std::vector<double> row;
    for (std::string v; std::getline(ls, v, ',');) row.push_back(std::strtod(v.c_str(), nullptr));
    if (row.size() == c.header.size()) c.rows.push_back(row);
  }
  return c;
}

void nozzle_section(ReportDocument& doc, const common::StageContext& ctx) {
  const auto n = common::parse_nozzle(ctx.config->root());
  doc.heading("Nozzle setting");
  doc.table({"quantity", "value"},
            {{"nozzle diameter d", num(n.diameter * 1e3) + " mm"},
             {"bore length", num(n.bore_length * 1e3) + " mm"},
             {"chamber pressure Pc", num(n.chamber_pressure / 1e6) + " MPa"},
             {"back pressure Pb", num(n.back_pressure / 1e6) + " MPa"},
             {"driving pressure dP = Pc - Pb", num(n.driving_pressure() / 1e6) + " MPa"},
             {"ideal jet speed sqrt(2 dP / rho)", num(n.ideal_velocity()) + " m/s"},
             {"fluid density / viscosity", num(n.density) + " kg/m3 / " + num(n.viscosity) + " Pa s"}});
}

void cfd_section(ReportDocument& doc, const fs::path& run) {
  doc.heading("CFD impingement profiles");
  const fs::path h5 = run / "cfd" / "pressure_profiles.h5";
  if (!fs::exists(h5)) return doc.paragraph("No CFD profiles in this run.");
  const cfd::ProfileSet set = cfd::read_profiles(h5);
  const double pb = set.nozzle.back_pressure, dp = set.nozzle.driving_pressure();
  std::vector<std::vector<std::string>> rows;
  for (const auto& p : set.profiles)
    rows.push_back({num(p.standoff * 1e3), num((p.p.front() - pb) / 1e6), num((p.p.front() - pb) / dp, 3),
                    num(p.force), std::isfinite(p.momentum_flux) ? num(p.momentum_flux) : "-",
                    p.mesh_level.empty() ? "-" : p.mesh_level + " (" + std::to_string(p.cell_count) + ")",
                    p.converged ? "yes" : "no"});
  doc.paragraph(cat("Source: ", set.source, "."));
  doc.table({"standoff [mm]", "p(0) - Pb [MPa]", "/ dP", "force [N]", "jet momentum flux [N]", "mesh (cells)",
             "converged"},
            rows);
  for (int i = 0;; ++i) {
    char name[64];
    std::snprintf(name, sizeof name, "profile_s%03d.png", i);
    const fs::path png = run / "coupling" / "plots" / name;
    if (!fs::exists(png)) break;
    doc.image(png, cat("Wall pressure and fitted shapes at standoff ", num(set.profiles[i].standoff * 1e3), " mm"));
  }
}

void coupling_section(ReportDocument& doc, const fs::path& run, const fs::path& out) {
  doc.heading("Jet load: fits, standoff decay, pressure map");
  const fs::path dir = run / "coupling";
  const Csv fits = read_csv(dir / "fits.csv");
  if (!fits.header.empty()) {
    std::vector<std::vector<std::string>> rows;
    for (const auto& r : fits.rows) {
      std::vector<std::string> cells;
      for (double v : r) cells.push_back(num(v));
      rows.push_back(cells);
    }
    doc.table(fits.header, rows);
  }
  for (const char* f : {"decay.png", "width.png"})
    if (fs::exists(dir / "plots" / f))
      doc.image(dir / "plots" / f, std::string(f) == "decay.png" ? "Stagnation increment p0(s) and the decay fit"
                                                                  : "Profile width against standoff");
  if (fs::exists(dir / "maps"))
    for (const auto& e : fs::directory_iterator(dir / "maps"))
      if (e.path().extension() == ".png") doc.image(e.path(), "Pressure map " + e.path().stem().string());
  if (!fs::exists(dir / "boundary_table.h5")) return;
  try {
    const fs::path png = out / "pressure_map.png";
    plot_pressure_map(dir / "boundary_table.h5", png);
    doc.image(png, "Pressure map of the boundary table: p - Pb at full load over radius and effective standoff "
                   "(a crater face at depth h below the surface sees the row s = standoff + h)");
  } catch (const common::ExternalToolError& e) {
    common::log_warn("report") << "pressure map left out: " << e.what();
  }
}

void crater_history_plot(const fs::path& csv_path, const fs::path& png) {
  const Csv c = read_csv(csv_path);
  const int t = c.column("time_s");
  if (t < 0 || c.rows.empty()) return;
  common::PlotSpec spec{"Crater growth", "time [ms]", "depth, width [mm]", false, false, {}};
  for (const char* col : {"max_depth_m", "width_m"}) {
    const int k = c.column(col);
    if (k < 0) continue;
    common::PlotSeries s{col, {}, {}, "-"};
    for (const auto& r : c.rows) s.x.push_back(r[t] * 1e3), s.y.push_back(r[k] * 1e3);
    spec.series.push_back(s);
  }
  if (!spec.series.empty()) common::plot_png(png, spec);
}

void fdem_section(ReportDocument& doc, const fs::path& run, const fs::path& out) {
  doc.heading("Crater");
  const fs::path dir = run / "fdem";
  if (fs::exists(dir / "crater.yaml")) {
    std::vector<std::vector<std::string>> rows;
    for (const auto& kv : YAML::LoadFile((dir / "crater.yaml").string()))
      if (kv.second.IsScalar()) rows.push_back({kv.first.as<std::string>(), kv.second.as<std::string>()});
    doc.table({"metric", "value"}, rows);
  } else {
    doc.paragraph("No crater metrics in this run.");
  }
  if (fs::exists(dir / "crater.csv")) {
    crater_history_plot(dir / "crater.csv", out / "crater_history.png");
    if (fs::exists(out / "crater_history.png")) doc.image(out / "crater_history.png", "Crater depth and width vs time");
  }
  for (const char* f : {"microstructure.png"})
    if (fs::exists(dir / f)) doc.image(dir / f, fs::path(f).stem().string());
  const Csv e = read_csv(dir / "energy.csv");
  const int rel = e.column("relative_residual");
  if (rel >= 0 && !e.rows.empty()) {
    double worst = 0;
    for (const auto& r : e.rows) worst = std::max(worst, std::fabs(r[rel]));
    std::vector<std::vector<std::string>> rows;
    for (size_t k = 0; k < e.header.size(); ++k) rows.push_back({e.header[k], num(e.rows.back()[k])});
    doc.paragraph(cat("Energy audit: ", e.rows.size(), " audits, largest relative residual ", num(worst, 3),
                      "; the last audit:"));
    doc.table({"quantity", "value"}, rows);
  }
}

// Threshold-model cross-check (pipelines/threshold_model.hpp) of the crater history: shown for
// 3 or more rows of nonzero depth; a failure of the fit is stated, never fatal to the report.
void threshold_section(ReportDocument& doc, const fs::path& run, const fs::path& out) {
  doc.heading("Threshold-model cross-check");
  const fs::path csv = run / "fdem" / "crater.csv";
  try {
    if (!fs::exists(csv)) return doc.paragraph("Not shown: this run has no fdem/crater.csv.");
    if (const int n = nonzero_depth_rows(read_depth_series(csv)); n < 3)
      return doc.paragraph(cat("Not shown: ", n, " rows of fdem/crater.csv have a nonzero depth; fitting p_th needs 3."));
    const ThresholdCrossCheck c = threshold_cross_check(run);
    doc.paragraph("PHYSICS.md section 5: erosion dh/dt = k (f(t) p(h) - p_th)+ / p_th with p(h) = p_core min(1, "
                  "(x_c / (S + h))^n) from the boundary table, least squares on the FDEM depth history (`jetgroove "
                  "threshold RUN`). A history that jumps to a bound fits poorly: read the rms residual.");
    doc.table({"quantity", "value"}, threshold_summary(c));
    common::PlotSpec spec{"FDEM depth and the fitted threshold model", "time [us]", "depth [mm]", false, false,
                          {{"FDEM max_depth_m", {}, {}, "o"}, {"threshold model", {}, {}, "-"}}};
    for (size_t i = 0; i < c.series.t.size(); ++i) {
      spec.series[0].x.push_back(c.series.t[i] * 1e6), spec.series[0].y.push_back(c.series.h[i] * 1e3);
      spec.series[1].x.push_back(c.series.t[i] * 1e6), spec.series[1].y.push_back(c.fit.h_fit[i] * 1e3);
    }
    try {
      common::plot_png(out / "threshold_fit.png", spec);
      doc.image(out / "threshold_fit.png", "FDEM crater depth against the fitted erosion law at the sample times");
    } catch (const common::ExternalToolError& e) {
      common::log_warn("report") << "threshold fit plot left out: " << e.what();
    }
  } catch (const common::Error& e) {
    common::log_warn("report") << "threshold cross-check left out: " << e.what();
    doc.paragraph(cat("Not shown: ", e.what()));
  }
}

// Jet axis at the start and the horizontal direction of the path. The granite jet target
// shifts the table's axis; the fdem stage records where it landed (granite.yaml).
struct AxisLine {
  double x = 0, y = 0, dx = 1, dy = 0;
  bool traverse = false;
};

AxisLine jet_axis_line(const common::StageContext& ctx) {
  AxisLine a;
  const auto path = ctx.config->root().map("coupling").map("path");
  const auto& start = path.numbers("start");
  a.x = start[0], a.y = start[1];
  a.dx = std::cos(path.number("heading")), a.dy = std::sin(path.number("heading"));
  a.traverse = path.string("kind") != "fixed";
  const fs::path granite = ctx.stage_dir("fdem") / "granite.yaml";
  if (fs::exists(granite)) {
    const YAML::Node g = YAML::LoadFile(granite.string());
    if (g["jet_axis_m"] && g["jet_axis_m"].size() == 2)
      a.x = g["jet_axis_m"][0].as<double>(), a.y = g["jet_axis_m"][1].as<double>();
  }
  return a;
}

// Crater cross section through the jet axis (from crater_surface.vtp) and the depth profile
// along the path (crater_profile.csv). Plots are diagnostics: a failure only warns.
void crater_geometry_section(ReportDocument& doc, const common::StageContext& ctx, const fs::path& out) {
  const fs::path dir = ctx.stage_dir("fdem");
  const AxisLine a = jet_axis_line(ctx);
  try {
    if (fs::exists(dir / "crater_surface.vtp")) {
      const CraterSection cut = crater_section(dir / "crater_surface.vtp", a.x, a.y, a.dx, a.dy);
      common::PlotSeries line{"wetted surface at the end", {}, {}, "-"};
      for (size_t i = 0; i < cut.s.size(); ++i) line.x.push_back(cut.s[i] * 1e3), line.y.push_back(cut.z[i] * 1e3);
      common::PlotSpec spec{"Crater cross section through the jet axis", "distance along the path direction [mm]",
                            "z [mm] (original surface 0)", false, false, {line}};
      if (cut.segments > 0) {
        common::plot_png(out / "crater_section.png", spec);
        doc.image(out / "crater_section.png",
                  cat("Vertical section through the jet axis at (", num(a.x * 1e3), ", ", num(a.y * 1e3),
                      ") mm along (", num(a.dx, 3), ", ", num(a.dy, 3), "): where it cuts the final wetted surface "
                      "(crater walls, open cracks and the top face)"));
      }
    }
    const Csv prof = read_csv(dir / "crater_profile.csv");
    const int s = prof.column("s_m"), d = prof.column("depth_m");
    if (s >= 0 && d >= 0 && !prof.rows.empty()) {
      common::PlotSeries line{"", {}, {}, "-"};
      for (const auto& r : prof.rows) line.x.push_back(r[s] * 1e3), line.y.push_back(-r[d] * 1e3);
      common::PlotSpec spec{a.traverse ? "Crater depth along the jet path" : "Crater depth along x through the axis",
                            "distance along the path from the start [mm]", "- depth [mm]", false, false, {line}};
      common::plot_png(out / "depth_profile.png", spec);
      doc.image(out / "depth_profile.png",
                a.traverse ? "Depth profile along the path: deepest removed point per bin along the traverse"
                           : "Deepest removed point per bin along the path direction (side view of the crater)");
    }
  } catch (const common::Error& e) {
    common::log_warn("report") << "crater section plots left out: " << e.what();
    doc.paragraph(cat("Crater section plots left out: ", e.what()));
  }
}

void timing_section(ReportDocument& doc, const fs::path& run) {
  doc.heading("Wall time per stage");
  std::vector<std::vector<std::string>> rows;
  for (const char* stage : {"cfd", "coupling", "fdem"}) {
    const auto m = common::Manifest::read(run / stage);
    if (!m) continue;
    double total = 0;
    std::string parts;
    for (const auto& [k, v] : m->timings_s) total += v, parts += (parts.empty() ? "" : ", ") + k + " " + num(v, 3) + " s";
    rows.push_back({stage, num(total, 4), parts});
  }
  doc.table({"stage", "wall time [s]", "phases"}, rows);
}

}  // namespace

void run_report(const common::StageContext& ctx) {
  const fs::path out = ctx.stage_dir("report");
  fs::create_directories(out);
  const auto root = ctx.config->root();
  ReportDocument doc("jetgroove report: " + ctx.case_name);
  const std::time_t now = std::time(nullptr);
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  doc.paragraph(cat(root.map("case").string("description"), ". Generated ", date, " by jetgroove ",
                    JETGROOVE_VERSION, " (git ", common::base_versions().at("git_revision"), ") from ",
                    ctx.case_file.string(), "."));
  nozzle_section(doc, ctx);
  cfd_section(doc, ctx.run_dir);
  coupling_section(doc, ctx.run_dir, out);
  fdem_section(doc, ctx.run_dir, out);
  threshold_section(doc, ctx.run_dir, out);
  crater_geometry_section(doc, ctx, out);
  timing_section(doc, ctx.run_dir);
  common::write_file_atomic(out / "report.md", doc.markdown(out));
  common::write_file_atomic(out / "report.html", doc.html());
  common::Manifest m;
  m.stage = "report";
  m.config_yaml = ctx.config->resolved_yaml("case");
  m.versions = common::base_versions();
  m.outputs = {{"markdown", "report.md"}, {"html", "report.html"}};
  m.write(out);
  common::log_info("report") << "wrote " << (out / "report.html").string();
}

}  // namespace jetgroove::pipelines
