// The coupling stage: fit, decay, table, maps, plots and manifest.
#include "coupling/coupling_stage.hpp"

#include <vtkVersion.h>

#include <Eigen/Core>
#include <chrono>
#include <cmath>
#include <sstream>

#include "common/error.hpp"
#include "common/files.hpp"
#include "common/log.hpp"
#include "common/manifest.hpp"
#include "common/nozzle.hpp"
#include "coupling/coupling_plots.hpp"

namespace jetgroove::coupling {

using common::cat;
namespace fs = std::filesystem;

IncrementProfile increment_profile(const cfd::Profile& p, double back_pressure) {
  IncrementProfile ip;
  ip.standoff = p.standoff;
  ip.r = p.r;
  ip.dp.resize(p.p.size());
  for (std::size_t i = 0; i < p.p.size(); ++i) ip.dp[i] = p.p[i] - back_pressure;
  return ip;
}

namespace {

// Force of the table at standoff s: trapezoid of JetLoad::increment over a fine r grid.
double table_force(const JetLoad& load, double s) {
  const int m = 4000;
  const double r_max = load.table().r.back(), h = r_max / m;
  double f = 0;
  for (int k = 0; k < m; ++k) {
    const double r0 = k * h, r1 = r0 + h;
    f += 0.5 * h * (load.increment(r0, s) * r0 + load.increment(r1, s) * r1);
  }
  return 2.0 * M_PI * f;
}

StandoffResult fit_standoff(const cfd::Profile& p, double pb, const CouplingSettings& s) {
  StandoffResult r;
  r.profile = increment_profile(p, pb);
  for (const ShapeEntry& e : shape_registry()) {
    r.all_fits.push_back(e.fit(r.profile, s.fit));
    r.all_quality.push_back(assess_fit(r.all_fits.back(), r.profile));
    if (s.shape == e.name) {
      r.fit = r.all_fits.back();
      r.quality = r.all_quality.back();
    }
  }
  return r;
}

}  // namespace

CouplingResult compute_coupling(const cfd::ProfileSet& set, const CouplingSettings& s) {
  find_shape(s.shape);  // unknown names fail before any work
  if (set.profiles.empty())
    throw common::IoError("pressure profiles: the profile set holds no profile");
  CouplingResult res;
  const double pb = set.nozzle.back_pressure;
  std::vector<double> standoffs;
  std::vector<ShapeFit> fits;
  for (const cfd::Profile& p : set.profiles) {
    res.standoffs.push_back(fit_standoff(p, pb, s));
    standoffs.push_back(p.standoff);
    fits.push_back(res.standoffs.back().fit);
  }
  res.model = build_jet_model(standoffs, fits, s.x_c_default, s.n_default);
  res.table = build_table(res.model, s.grid, s.standoff, pb);
  res.table.nozzle_diameter = set.nozzle.diameter;
  res.table.time = s.time;
  if (s.spike_peak > 0) res.table.time.spike_factor = s.spike_peak / res.model.increment(0.0, s.standoff);
  res.table.path = s.path;
  const JetLoad load = JetLoad::from_table(res.table);
  for (StandoffResult& sr : res.standoffs) {
    const double data_force = trapezoid_force(sr.profile.r, sr.profile.dp);
    sr.table_force_error = table_force(load, sr.profile.standoff) / data_force - 1.0;
  }
  for (double t : s.maps.times)
    for (double d : s.maps.depths) res.maps.push_back(sample_map(load, t, d, s.maps));
  return res;
}

namespace {

std::string fits_csv(const CouplingResult& res, const std::string& selected) {
  std::ostringstream os;
  os.precision(10);
  os << "standoff_m,shape,selected,p0_Pa,width_m,exponent,rms,force_error,peak_error,"
        "table_force_error\n";
  for (const StandoffResult& sr : res.standoffs)
    for (std::size_t k = 0; k < sr.all_fits.size(); ++k) {
      const ShapeFit& f = sr.all_fits[k];
      const FitQuality& q = sr.all_quality[k];
      const bool sel = f.shape == selected;
      os << sr.profile.standoff << "," << f.shape << "," << (sel ? 1 : 0) << "," << f.p0 << ","
         << f.width << "," << f.exponent << "," << q.rms << "," << q.force_error << ","
         << q.peak_error << "," << (sel ? cat(sr.table_force_error) : std::string("")) << "\n";
    }
  return os.str();
}

}  // namespace

std::map<std::string, std::string> write_coupling_outputs(
    const CouplingResult& res, const CouplingSettings& s, const fs::path& out_dir,
    std::map<std::string, std::string>* notes) {
  std::map<std::string, std::string> outputs;
  write_boundary_table(out_dir / "boundary_table.h5", res.table);
  outputs["boundary_table"] = "boundary_table.h5";
  common::write_file_atomic(out_dir / "fits.csv", fits_csv(res, s.shape));
  outputs["fits"] = "fits.csv";
  std::size_t k = 0;
  for (std::size_t ti = 0; ti < s.maps.times.size(); ++ti)
    for (std::size_t di = 0; di < s.maps.depths.size(); ++di, ++k) {
      const std::string name = "maps/" + map_file_name(ti, di);
      write_map_vti(out_dir / name, res.maps[k]);
      outputs[name] = name;
    }
  if (!s.plots) return outputs;
  try {
    for (const auto& [name, rel] : write_coupling_plots(res, s, out_dir)) outputs[name] = rel;
  } catch (const common::ExternalToolError& e) {
    common::log_warn("coupling") << "plots not written: " << e.what();
    if (notes) (*notes)["plots"] = cat("not written: ", e.what());
  }
  return outputs;
}

std::map<std::string, std::string> coupling_versions() {
  std::map<std::string, std::string> v = common::base_versions();
  v["vtk"] = vtkVersion::GetVTKVersion();
  v["eigen"] = cat(EIGEN_WORLD_VERSION, ".", EIGEN_MAJOR_VERSION, ".", EIGEN_MINOR_VERSION);
  return v;
}

namespace {

void check_nozzle(const common::NozzleSetting& a, const common::NozzleSetting& b,
                  const fs::path& file) {
  const auto same = [](double x, double y) { return std::abs(x - y) <= 1e-9 * std::abs(y); };
  if (!same(a.diameter, b.diameter) || !same(a.chamber_pressure, b.chamber_pressure) ||
      !same(a.back_pressure, b.back_pressure))
    throw common::ConfigError(cat(file.string(), ": profiles were made for d = ", a.diameter,
                                  " m, Pc = ", a.chamber_pressure, " Pa, Pb = ", a.back_pressure,
                                  " Pa, but the case says d = ", b.diameter, " m, Pc = ",
                                  b.chamber_pressure, " Pa, Pb = ", b.back_pressure,
                                  " Pa; rerun the cfd stage"));
}

common::Manifest base_manifest(const common::StageContext& ctx, const CouplingSettings& s,
                               const fs::path& profiles_file) {
  common::Manifest m;
  m.stage = "coupling";
  m.config_yaml = settings_yaml(s);
  for (const std::string& d : ctx.config->defaults_used())
    if (d.rfind("coupling.", 0) == 0) m.defaults_used.push_back(d);
  m.input_hashes["cfd/pressure_profiles.h5"] = common::sha256_file(profiles_file);
  m.versions = coupling_versions();
  return m;
}

void add_notes(common::Manifest& m, const CouplingResult& res, const cfd::ProfileSet& set) {
  const DecayFit& d = res.model.decay;
  m.notes["profiles_source"] = set.source;
  m.notes["decay"] = d.note.empty() ? "x_c and n fitted" : d.note;
  m.notes["decay_law"] = cat("p_core = ", d.p_core, " Pa, x_c = ", d.x_c, " m, n = ", d.n);
  const WidthLaw& w = res.model.width;
  m.notes["width_law"] = cat("w_core = ", w.w_core, " m", w.w_fitted ? "" : " (single standoff)",
                             ", m = ", w.m, w.m_fitted ? " (fitted)" : " (n/2: force-conserving)");
  for (std::size_t i = 0; i < res.standoffs.size(); ++i)
    m.notes[cat("table_force_error_s", i)] = cat(res.standoffs[i].table_force_error);
}

}  // namespace

void run_stage(const common::StageContext& ctx) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  const common::ConfigView root = ctx.config->root();
  const common::NozzleSetting nozzle = common::parse_nozzle(root);
  const CouplingSettings s = parse_coupling_settings(root.map("coupling"), nozzle);
  const fs::path profiles_file = ctx.stage_dir("cfd") / "pressure_profiles.h5";
  const fs::path out_dir = ctx.stage_dir("coupling");
  if (!fs::exists(profiles_file))
    throw common::IoError(cat(profiles_file.string(), ": missing; run the cfd stage first "
                              "(or `jetgroove cfd import`)"));
  common::Manifest m = base_manifest(ctx, s, profiles_file);
  const cfd::ProfileSet set = cfd::read_profiles(profiles_file);
  check_nozzle(set.nozzle, nozzle, profiles_file);
  const auto t1 = clock::now();
  CouplingResult res = compute_coupling(set, s);
  res.table.provenance = m.input_hashes;
  res.table.provenance["coupling_config_sha256"] = common::sha256_hex(m.config_yaml);
  const auto t2 = clock::now();
  m.outputs = write_coupling_outputs(res, s, out_dir, &m.notes);
  const auto t3 = clock::now();
  add_notes(m, res, set);
  using sec = std::chrono::duration<double>;
  m.timings_s["read"] = sec(t1 - t0).count();
  m.timings_s["fit_and_table"] = sec(t2 - t1).count();
  m.timings_s["write"] = sec(t3 - t2).count();
  m.write(out_dir);
  const DecayFit& d = res.model.decay;
  common::log_info("coupling") << "wrote " << (out_dir / "boundary_table.h5").string() << " ("
                               << res.standoffs.size() << " standoffs, shape " << s.shape
                               << ", p_core " << d.p_core / 1e6 << " MPa, x_c " << d.x_c * 1e3
                               << " mm, n " << d.n << ")";
}

}  // namespace jetgroove::coupling
