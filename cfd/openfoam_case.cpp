// Mesh planning and template instantiation of the per-standoff OpenFOAM cases.
#include "cfd/openfoam_case.hpp"

#include <cmath>
#include <regex>
#include <set>
#include <sstream>

#include "common/error.hpp"
#include "common/files.hpp"
#include "common/log.hpp"

namespace jetgroove::cfd {
namespace fs = std::filesystem;
using common::cat;

Progression geometric_cells(double h0, double q, double length) {
  Progression out;
  if (q <= 1.0 + 1e-12) {
    out.n = std::max(1, static_cast<int>(std::lround(length / h0)));
    out.next_size = length / out.n;
    return out;
  }
  out.n = std::max(1, static_cast<int>(std::lround(std::log(1 + length * (q - 1) / h0) / std::log(q))));
  // Bisection for the exact ratio m with h0 (m^n - 1)/(m - 1) = length.
  double lo = 1.0 + 1e-12, hi = 4.0;
  for (int it = 0; it < 200; ++it) {
    const double m = 0.5 * (lo + hi);
    const double total = h0 * (std::pow(m, out.n) - 1) / (m - 1);
    (total < length ? lo : hi) = m;
  }
  const double m = 0.5 * (lo + hi);
  out.grading = std::pow(m, out.n - 1);
  out.next_size = h0 * std::pow(m, out.n);
  return out;
}

MeshPlan plan_mesh(const common::NozzleSetting& nozzle, const CfdSettings& s, double standoff) {
  MeshPlan m;
  m.bore_length = nozzle.bore_length;
  m.nozzle_radius = 0.5 * nozzle.diameter;
  m.tip_radius = s.tip_radius * nozzle.diameter;
  m.outer_radius = s.outer_radius * nozzle.diameter;
  m.standoff = standoff;
  m.wedge_angle = s.wedge_angle;
  m.n_core_r = s.cells_per_radius();
  const double dr = m.nozzle_radius / m.n_core_r, dx = s.axial_aspect * dr;
  m.n_bore_x = std::max(2, static_cast<int>(std::lround(m.bore_length / dx)));
  m.n_gap_x = std::max(2, static_cast<int>(std::lround(standoff / dx)));
  const Progression tip = geometric_cells(dr, s.radial_growth, m.tip_radius - m.nozzle_radius);
  const Progression outer = geometric_cells(tip.next_size, s.radial_growth, m.outer_radius - m.tip_radius);
  m.n_tip_r = tip.n;
  m.grade_tip_r = tip.grading;
  m.n_outer_r = outer.n;
  m.grade_outer_r = outer.grading;
  m.exit_plane_x = -0.25 * m.bore_length / m.n_bore_x;
  m.probe_x = standoff * (1.0 - 0.5 / m.n_gap_x);
  m.probe_r = 0.25 * dr;
  return m;
}

namespace {

std::string num(double v) {
  std::ostringstream o;
  o.precision(12);
  o << v;
  return o.str();
}

// Inlet and entrained-fluid turbulence from intensity and length scale (k = 1.5 (I U)^2,
// omega = sqrt(k) / (Cmu^0.25 l), epsilon = Cmu^0.75 k^1.5 / l).
void turbulence_values(const common::NozzleSetting& n, const CfdSettings& s, std::map<std::string, std::string>& v) {
  const double u = n.ideal_velocity(), cmu = 0.09, l = 0.07 * n.diameter;
  const double k = 1.5 * std::pow(s.inlet_intensity * u, 2);
  v["K_INIT"] = num(k);
  v["OMEGA_INIT"] = num(std::sqrt(k) / (std::pow(cmu, 0.25) * l));
  v["EPSILON_INIT"] = num(std::pow(cmu, 0.75) * std::pow(k, 1.5) / l);
  v["MIXING_LENGTH"] = num(l);
  v["INLET_INTENSITY"] = num(s.inlet_intensity);
  // Entrained fluid: quiet, with an eddy viscosity of 10 nu.
  const double ka = std::max(1.5 * std::pow(s.ambient_intensity * u, 2), 1e-12);
  const double nut = 10 * n.viscosity / n.density;
  v["K_AMBIENT"] = num(ka);
  v["OMEGA_AMBIENT"] = num(ka / nut);
  v["EPSILON_AMBIENT"] = num(cmu * ka * ka / nut);
}

}  // namespace

std::map<std::string, std::string> case_substitutions(const common::NozzleSetting& n, const CfdSettings& s,
                                                      const MeshPlan& m) {
  std::map<std::string, std::string> v;
  v["BORE_LENGTH"] = num(m.bore_length);
  v["NOZZLE_RADIUS"] = num(m.nozzle_radius);
  v["TIP_RADIUS"] = num(m.tip_radius);
  v["OUTER_RADIUS"] = num(m.outer_radius);
  v["STANDOFF"] = num(m.standoff);
  v["SLAB_THICKNESS"] = num(0.1 * m.nozzle_radius);
  v["N_BORE_X"] = std::to_string(m.n_bore_x);
  v["N_GAP_X"] = std::to_string(m.n_gap_x);
  v["N_CORE_R"] = std::to_string(m.n_core_r);
  v["N_TIP_R"] = std::to_string(m.n_tip_r);
  v["N_OUTER_R"] = std::to_string(m.n_outer_r);
  v["GRADE_BORE_X"] = "1";
  v["GRADE_GAP_X"] = "1";
  v["GRADE_TIP_R"] = num(m.grade_tip_r);
  v["GRADE_OUTER_R"] = num(m.grade_outer_r);
  v["WEDGE_ANGLE"] = num(m.wedge_angle);
  v["EXIT_PLANE_X"] = num(m.exit_plane_x);
  v["ITERATIONS"] = std::to_string(s.iteration_limit());
  v["CHECK_INTERVAL"] = std::to_string(s.check_interval);
  v["CONSISTENT"] = "no";
  v["PROBE_X"] = num(m.probe_x);
  v["PROBE_R"] = num(m.probe_r);
  v["RELAX_P"] = num(s.relaxation.p);
  v["RELAX_U"] = num(s.relaxation.u);
  v["RELAX_TURB"] = num(s.relaxation.turbulence);
  v["NU"] = num(n.viscosity / n.density);
  v["TURBULENCE_MODEL"] = s.turbulence_model;
  v["INLET_TOTAL_PRESSURE"] = num(n.driving_pressure() / n.density);  // kinematic dP/rho
  turbulence_values(n, s, v);
  return v;
}

namespace {

std::string substitute(const std::string& text, const fs::path& file, const std::map<std::string, std::string>& subst,
                       std::set<std::string>& used) {
  static const std::regex placeholder("@([A-Z_]+)@");
  std::string out;
  std::size_t last = 0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), placeholder); it != std::sregex_iterator(); ++it) {
    const std::string key = (*it)[1].str();
    const auto found = subst.find(key);
    if (found == subst.end())
      throw common::InternalError(cat(file.string(), ": template placeholder @", key, "@ has no value"));
    used.insert(key);
    out.append(text, last, static_cast<std::size_t>(it->position()) - last);
    out += found->second;
    last = static_cast<std::size_t>(it->position() + it->length());
  }
  out.append(text, last, std::string::npos);
  return out;
}

}  // namespace

void write_case(const fs::path& template_dir, const fs::path& case_dir, const std::map<std::string, std::string>& subst) {
  if (!fs::is_directory(template_dir))
    throw common::IoError(cat(template_dir.string(), ": case template directory not found"));
  std::set<std::string> used;
  for (const auto& entry : fs::recursive_directory_iterator(template_dir)) {
    if (!entry.is_regular_file()) continue;
    const fs::path rel = fs::relative(entry.path(), template_dir);
    const fs::path out = case_dir / rel;
    common::write_file_atomic(out, substitute(common::read_file(entry.path()), entry.path(), subst, used));
    fs::permissions(out, fs::status(entry.path()).permissions());
  }
  for (const auto& [key, value] : subst)
    if (!used.count(key)) throw common::InternalError(cat(template_dir.string(), ": value for @", key, "@ is unused"));
}

fs::path default_template_dir() { return fs::path(JETGROOVE_SOURCE_DIR) / "cfd" / "templates"; }

}  // namespace jetgroove::cfd
