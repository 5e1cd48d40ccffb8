// Golden-set comparison of a run (profiles, fits, table, maps) and golden-set updates.
#include "coupling/regression.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <iomanip>
#include <sstream>

#include "cfd/profiles/pressure_profiles.hpp"
#include "common/error.hpp"
#include "common/files.hpp"
#include "common/log.hpp"
#include "common/manifest.hpp"
#include "common/units.hpp"
#include "coupling/coupling_stage.hpp"
#include "coupling/pressure_map.hpp"
#include "coupling/table/boundary_table.hpp"

namespace jetgroove::coupling {

using common::cat;
using common::KeySpec;
namespace fs = std::filesystem;

namespace {

struct ToleranceSpec {
  const char* name;
  const char* unit;
  const char* atol;  // default, YAML text
  const char* rtol;
  const char* doc;
};

// Defaults: goldens come from the same code, so platform rounding (~1e-12) is the only
// legitimate difference; rtol 1e-3 leaves a factor 10 below a 1 % change in any value, and
// the position tolerances sit well below the 0.1 mm a misplaced jet would move.
const std::vector<ToleranceSpec>& tolerance_specs() {
  static const std::vector<ToleranceSpec> specs = {
      {"profile_increment", "Pa", "0.05 MPa", "1e-3", "p - Pb at every profile point"},
      {"fit_p0", "Pa", "0", "1e-3", "fitted peak increment per standoff"},
      {"fit_width", "m", "1 um", "1e-3", "fitted width per standoff"},
      {"fit_exponent", "", "0", "1e-3", "fitted shape exponent per standoff"},
      {"decay_p_core", "Pa", "0", "1e-3", "core peak of the decay law"},
      {"decay_x_c", "m", "1 um", "1e-3", "core length of the decay law"},
      {"decay_n", "", "0", "1e-3", "decay exponent"},
      {"table_increment", "Pa", "0.05 MPa", "1e-3", "boundary-table dp(r, s)"},
      {"map_pressure", "Pa", "0.05 MPa", "1e-3", "absolute pressure per map pixel"},
      {"map_force", "N", "0", "1e-3", "total jet force over a map"},
      {"map_centre", "m", "10 um", "0", "centre of pressure (x, y) of a map"},
      {"map_peak", "Pa", "0", "1e-3", "peak increment of a map"},
      {"map_peak_location", "m", "20 um", "0", "(x, y) of the peak of a map"},
  };
  return specs;
}

}  // namespace

KeySpec regression_schema() {
  KeySpec tol = KeySpec::map("tolerances", "atol + rtol per quantity").def("{}");
  for (const ToleranceSpec& t : tolerance_specs())
    tol.add(KeySpec::map(t.name, t.doc,
                         {KeySpec::number("atol", t.unit, "absolute tolerance").non_negative().def(t.atol),
                          KeySpec::number("rtol", "", "relative tolerance").non_negative().def(t.rtol)})
                .def("{}"));
  return KeySpec::map("reference", "Golden set of `jetgroove regress` (reference.yaml)", {
      KeySpec::string("schema", "must be jetgroove.regression"),
      KeySpec::integer("schema_version", "must be 1"),
      KeySpec::string("description", "what the golden set is").def("\"\""),
      KeySpec::string_list("created_with", "tool versions that produced the golden files").def("[]"),
      tol,
  });
}

namespace {

struct Reference {
  std::string description;
  std::map<std::string, Tolerance> tol;
};

Reference load_reference(const fs::path& file) {
  const common::Config cfg = common::Config::load(file, regression_schema());
  const common::ConfigView root = cfg.root();
  if (root.string("schema") != kRegressionSchema)
    root.fail("schema", cat("expected \"", kRegressionSchema, "\", got \"", root.string("schema"), "\""));
  if (root.integer("schema_version") != kRegressionVersion)
    root.fail("schema_version", cat("version ", root.integer("schema_version"),
                                    " is not supported (expected ", kRegressionVersion, ")"));
  Reference ref;
  ref.description = root.string("description");
  const common::ConfigView t = root.map("tolerances");
  for (const ToleranceSpec& s : tolerance_specs())
    ref.tol[s.name] = {t.map(s.name).number("atol"), t.map(s.name).number("rtol")};
  return ref;
}

Reference default_reference() {
  Reference ref;
  for (const ToleranceSpec& s : tolerance_specs()) {
    std::string why;
    ref.tol[s.name] = {*common::parse_quantity(s.atol, s.unit, why),
                       *common::parse_quantity(s.rtol, "", why)};
  }
  return ref;
}

const char* unit_of(const std::string& quantity) {
  for (const ToleranceSpec& s : tolerance_specs())
    if (quantity == s.name) return s.unit;
  return "";
}

// Element-wise comparison; where(i) names value i for the report.
QuantityCheck compare(const std::string& name, const std::string& quantity,
                      const std::vector<double>& run, const std::vector<double>& golden,
                      const Tolerance& tol, const std::function<std::string(std::size_t)>& where) {
  QuantityCheck c;
  c.name = name;
  c.unit = unit_of(quantity);
  c.tol = tol;
  if (run.size() != golden.size()) {
    c.problem = cat("run has ", run.size(), " values, golden ", golden.size());
    return c;
  }
  c.count = golden.size();
  double sum = 0;
  for (std::size_t i = 0; i < golden.size(); ++i) {
    const double err = std::abs(run[i] - golden[i]);
    const bool ok = err <= tol.atol + tol.rtol * std::abs(golden[i]);  // false for NaN
    if (!ok) ++c.failed;
    if (!(err <= c.max_abs_error)) {  // also picks up NaN
      c.max_abs_error = err;
      c.worst_at = where(i);
    }
    // Relative errors of values indistinguishable from zero (below atol) mean nothing.
    if (std::abs(golden[i]) > tol.atol && golden[i] != 0)
      c.max_rel_error = std::max(c.max_rel_error, err / std::abs(golden[i]));
    sum += err;
  }
  c.mean_abs_error = c.count ? sum / double(c.count) : 0.0;
  return c;
}

std::string at_index(const std::string& what, std::size_t i) { return cat(what, "[", i, "]"); }

void check_profiles(const fs::path& run_file, const fs::path& gold_file, const Reference& ref,
                    RegressReport& rep) {
  const cfd::ProfileSet run = cfd::read_profiles(run_file), gold = cfd::read_profiles(gold_file);
  if (run.profiles.size() != gold.profiles.size()) {
    QuantityCheck c;
    c.name = "profile_count";
    c.problem = cat("run has ", run.profiles.size(), " profiles, golden ", gold.profiles.size());
    rep.checks.push_back(c);
    return;
  }
  for (std::size_t k = 0; k < gold.profiles.size(); ++k) {
    const cfd::Profile &a = run.profiles[k], &g = gold.profiles[k];
    std::vector<double> da(a.p), dg(g.p);
    for (double& v : da) v -= run.nozzle.back_pressure;
    for (double& v : dg) v -= gold.nozzle.back_pressure;
    QuantityCheck c = compare(cat("profile_s", k, ".increment"), "profile_increment", da, dg,
                              ref.tol.at("profile_increment"), [&](std::size_t i) {
                                return cat("r = ", g.r[i], " m at standoff ", g.standoff, " m");
                              });
    if (c.problem.empty() && a.r != g.r) {
      const QuantityCheck rc = compare("r", "fit_width", a.r, g.r, ref.tol.at("fit_width"),
                                       [](std::size_t i) { return at_index("r", i); });
      if (!rc.passed()) c.problem = cat("radii differ (largest by ", rc.max_abs_error, " m)");
    }
    rep.checks.push_back(c);
  }
}

void check_table(const fs::path& run_file, const fs::path& gold_file, const Reference& ref,
                 RegressReport& rep) {
  const BoundaryTable a = read_boundary_table(run_file), g = read_boundary_table(gold_file);
  const auto standoff = [&](std::size_t i) {
    return i < g.fit.standoff.size() ? cat("standoff ", g.fit.standoff[i], " m") : at_index("fit", i);
  };
  rep.checks.push_back(compare("fit_p0", "fit_p0", a.fit.p0, g.fit.p0, ref.tol.at("fit_p0"), standoff));
  rep.checks.push_back(
      compare("fit_width", "fit_width", a.fit.width, g.fit.width, ref.tol.at("fit_width"), standoff));
  rep.checks.push_back(compare("fit_exponent", "fit_exponent", a.fit.exponent, g.fit.exponent,
                               ref.tol.at("fit_exponent"), standoff));
  const auto one = [](std::size_t) { return std::string("(scalar)"); };
  rep.checks.push_back(compare("decay_p_core", "decay_p_core", {a.fit.p_core}, {g.fit.p_core},
                               ref.tol.at("decay_p_core"), one));
  rep.checks.push_back(compare("decay_x_c", "decay_x_c", {a.fit.x_c}, {g.fit.x_c},
                               ref.tol.at("decay_x_c"), one));
  rep.checks.push_back(compare("decay_n", "decay_n", {a.fit.n}, {g.fit.n}, ref.tol.at("decay_n"), one));
  QuantityCheck c = compare("table_increment", "table_increment", a.dp, g.dp,
                            ref.tol.at("table_increment"), [&](std::size_t i) {
                              return cat("r = ", g.r[i % g.r.size()], " m, s = ", g.s[i / g.r.size()], " m");
                            });
  if (c.problem.empty() && (a.r.size() != g.r.size() || a.s.size() != g.s.size()))
    c.problem = cat("grid is ", a.s.size(), " x ", a.r.size(), ", golden ", g.s.size(), " x ", g.r.size());
  rep.checks.push_back(c);
}

}  // namespace

namespace {

std::vector<fs::path> golden_maps(const fs::path& dir) {
  std::vector<fs::path> maps;
  if (fs::is_directory(dir))
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().extension() == ".vti") maps.push_back(e.path().filename());
  std::sort(maps.begin(), maps.end());
  return maps;
}

void check_map_stats(const std::string& stem, const PressureMap& a, const PressureMap& g,
                     const Reference& ref, RegressReport& rep) {
  const MapStats sa = map_stats(a), sg = map_stats(g);
  const auto one = [](std::size_t) { return std::string("(scalar)"); };
  const auto xy = [](std::size_t i) { return std::string(i == 0 ? "x" : "y"); };
  rep.checks.push_back(compare(stem + ".force", "map_force", {sa.force}, {sg.force},
                               ref.tol.at("map_force"), one));
  rep.checks.push_back(compare(stem + ".centre", "map_centre", {sa.centre_x, sa.centre_y},
                               {sg.centre_x, sg.centre_y}, ref.tol.at("map_centre"), xy));
  rep.checks.push_back(compare(stem + ".peak", "map_peak", {sa.peak}, {sg.peak},
                               ref.tol.at("map_peak"), one));
  rep.checks.push_back(compare(stem + ".peak_location", "map_peak_location", {sa.peak_x, sa.peak_y},
                               {sg.peak_x, sg.peak_y}, ref.tol.at("map_peak_location"), xy));
}

void check_maps(const fs::path& run_maps, const fs::path& gold_maps, const fs::path& diff_dir,
                const Reference& ref, RegressReport& rep) {
  for (const fs::path& name : golden_maps(gold_maps)) {
    const std::string stem = name.stem().string();
    const PressureMap g = read_map_vti(gold_maps / name);
    if (!fs::exists(run_maps / name)) {
      QuantityCheck c;
      c.name = stem + ".pressure";
      c.problem = cat("missing in the run: ", (run_maps / name).string());
      rep.checks.push_back(c);
      continue;
    }
    const PressureMap a = read_map_vti(run_maps / name);
    const Tolerance tol = ref.tol.at("map_pressure");
    QuantityCheck c = compare(stem + ".pressure", "map_pressure", a.pressure, g.pressure, tol,
                              [&](std::size_t i) {
                                return cat("(x, y) = (", g.origin_x + double(i % g.n) * g.spacing, ", ",
                                           g.origin_y + double(i / g.n) * g.spacing, ") m");
                              });
    const bool same_grid = a.n == g.n && std::abs(a.origin_x - g.origin_x) <= 1e-12 &&
                           std::abs(a.origin_y - g.origin_y) <= 1e-12 &&
                           std::abs(a.spacing - g.spacing) <= 1e-12 * g.spacing;
    if (c.problem.empty() && !same_grid)
      c.problem = cat("map grid differs (origin, spacing or size); run n = ", a.n, ", golden n = ", g.n);
    rep.checks.push_back(c);
    const fs::path diff = diff_dir / ("diff_" + name.string());
    write_difference_vti(diff, a, g, tol.atol, tol.rtol);
    rep.difference_files.push_back(diff);
    check_map_stats(stem, a, g, ref, rep);
  }
}

void copy_into_golden(const fs::path& from, const fs::path& to) {
  if (!fs::exists(from)) throw common::IoError(cat(from.string(), ": missing; cannot update the golden set"));
  fs::create_directories(to.parent_path());
  common::write_file_atomic(to, common::read_file(from));
}

std::string reference_yaml(const Reference& ref) {
  std::ostringstream os;
  os.precision(12);
  os << "# Golden set of `jetgroove regress` (written by --update-golden; review the diff).\n"
        "# A value passes when |run - golden| <= atol + rtol |golden| (atol in SI units).\n"
        "schema: " << kRegressionSchema << "\nschema_version: " << kRegressionVersion
     << "\ndescription: \"" << ref.description << "\"\ncreated_with:\n";
  for (const auto& [tool, version] : coupling_versions())
    os << "  - \"" << tool << " " << version << "\"\n";
  os << "tolerances:\n";
  for (const ToleranceSpec& s : tolerance_specs()) {
    const Tolerance& t = ref.tol.at(s.name);
    os << "  " << s.name << ": {atol: " << t.atol << ", rtol: " << t.rtol << "}  # "
       << (*s.unit ? s.unit : "-") << ": " << s.doc << "\n";
  }
  return os.str();
}

RegressReport update(const fs::path& run_dir, const fs::path& ref_dir) {
  const fs::path ref_file = ref_dir / "reference.yaml";
  const Reference ref = fs::exists(ref_file) ? load_reference(ref_file) : default_reference();
  const fs::path gold = ref_dir / "golden";
  copy_into_golden(run_dir / "cfd/pressure_profiles.h5", gold / "pressure_profiles.h5");
  copy_into_golden(run_dir / "coupling/boundary_table.h5", gold / "boundary_table.h5");
  for (const fs::path& old : golden_maps(gold / "maps")) fs::remove(gold / "maps" / old);
  for (const fs::path& name : golden_maps(run_dir / "coupling/maps"))
    copy_into_golden(run_dir / "coupling/maps" / name, gold / "maps" / name);
  common::write_file_atomic(ref_file, reference_yaml(ref));
  RegressReport rep;
  rep.run_dir = run_dir;
  rep.reference_dir = ref_dir;
  rep.updated = true;
  return rep;
}

}  // namespace

bool RegressReport::passed() const {
  return std::all_of(checks.begin(), checks.end(), [](const QuantityCheck& c) { return c.passed(); });
}

std::string RegressReport::text() const {
  std::ostringstream os;
  if (updated) {
    os << "regress: golden set " << reference_dir.string() << " rewritten from " << run_dir.string()
       << "; review `git diff` before committing\n";
    return os.str();
  }
  const auto failed = std::count_if(checks.begin(), checks.end(), [](const QuantityCheck& c) { return !c.passed(); });
  os << "regress " << run_dir.string() << " against " << reference_dir.string() << ": "
     << (failed ? cat("FAILED (", failed, " of ", checks.size(), " quantities out of tolerance)")
                : cat("passed (", checks.size(), " quantities)"))
     << "\n";
  os << std::left << std::setw(7) << "" << std::setw(30) << "quantity" << std::right << std::setw(7)
     << "values" << std::setw(6) << "out" << std::setw(13) << "max |err|" << std::setw(13)
     << "mean |err|" << std::setw(11) << "max rel" << std::setw(11) << "atol" << std::setw(8)
     << "rtol" << "  unit  worst at\n";
  os << std::setprecision(3);
  for (const QuantityCheck& c : checks) {
    os << std::left << std::setw(7) << (c.passed() ? "  ok" : "  FAIL") << std::setw(30) << c.name
       << std::right << std::setw(7) << c.count << std::setw(6) << c.failed << std::setw(13)
       << c.max_abs_error << std::setw(13) << c.mean_abs_error << std::setw(11) << c.max_rel_error
       << std::setw(11) << c.tol.atol << std::setw(8) << c.tol.rtol << "  " << std::left
       << std::setw(4) << (c.unit.empty() ? "-" : c.unit) << "  "
       << (c.problem.empty() ? c.worst_at : c.problem) << "\n";
  }
  for (const fs::path& f : difference_files) os << "difference image: " << f.string() << "\n";
  return os.str();
}

RegressReport regress(const fs::path& run_dir, const fs::path& reference_dir, bool update_golden) {
  if (!fs::is_directory(run_dir)) throw common::IoError(cat(run_dir.string(), ": no such run directory"));
  if (update_golden) return update(run_dir, reference_dir);
  const fs::path ref_file = reference_dir / "reference.yaml";
  if (!fs::exists(ref_file))
    throw common::IoError(cat(ref_file.string(), ": missing; create the golden set with --update-golden"));
  const Reference ref = load_reference(ref_file);
  const fs::path gold = reference_dir / "golden";
  RegressReport rep;
  rep.run_dir = run_dir;
  rep.reference_dir = reference_dir;
  check_profiles(run_dir / "cfd/pressure_profiles.h5", gold / "pressure_profiles.h5", ref, rep);
  check_table(run_dir / "coupling/boundary_table.h5", gold / "boundary_table.h5", ref, rep);
  check_maps(run_dir / "coupling/maps", gold / "maps", run_dir / "regress", ref, rep);
  return rep;
}

}  // namespace jetgroove::coupling
