// Writer and validating reader of pressure_profiles.h5 (docs/formats.md).
#include "cfd/profiles/pressure_profiles.hpp"

#include <H5Cpp.h>

#include <cmath>

#include "common/error.hpp"
#include "common/files.hpp"
#include "common/h5.hpp"
#include "common/log.hpp"

namespace jetgroove::cfd {
namespace h5 = common::h5;
using common::cat;
using common::IoError;

namespace {

std::string group_name(std::size_t i) {
  std::string digits = std::to_string(i);
  if (digits.size() < 3) digits.insert(0, 3 - digits.size(), '0');
  return "s_" + digits;
}

std::string check_profile(const Profile& pr) {
  if (!(std::isfinite(pr.standoff) && pr.standoff > 0))
    return cat("standoff ", pr.standoff, " m is not a positive finite number");
  if (pr.r.size() != pr.p.size())
    return cat("r has ", pr.r.size(), " values but p has ", pr.p.size());
  if (pr.r.size() < 2) return cat("needs at least 2 points, has ", pr.r.size());
  for (std::size_t i = 0; i < pr.r.size(); ++i) {
    if (!std::isfinite(pr.r[i]) || pr.r[i] < 0)
      return cat("r[", i, "] = ", pr.r[i], " m is not a finite radius >= 0");
    if (!std::isfinite(pr.p[i])) return cat("p[", i, "] = ", pr.p[i], " Pa is not finite");
    if (i > 0 && !(pr.r[i] > pr.r[i - 1]))
      return cat("r[", i, "] = ", pr.r[i], " m is not greater than r[", i - 1, "] = ", pr.r[i - 1],
                 " m (radii must be strictly increasing)");
  }
  return "";
}

void write_profile(H5::Group& g, const Profile& pr) {
  h5::write_doubles(g, "r", pr.r);
  h5::write_doubles(g, "p", pr.p);
  H5::DataSet r = g.openDataSet("r"), p = g.openDataSet("p");
  h5::set_attr(r, "units", std::string("m"));
  h5::set_attr(p, "units", std::string("Pa"));
  h5::set_attr(g, "standoff", pr.standoff);
  h5::set_attr(g, "force", pr.force);
  h5::set_attr(g, "mesh_level", pr.mesh_level);
  h5::set_attr(g, "turbulence_model", pr.turbulence_model);
  h5::set_attr(g, "openfoam_version", pr.openfoam_version);
  h5::set_attr(g, "cell_count", pr.cell_count);
  h5::set_attr(g, "converged", static_cast<long long>(pr.converged ? 1 : 0));
  h5::set_attr(g, "exit_velocity", pr.exit_velocity);
  h5::set_attr(g, "mass_flow", pr.mass_flow);
  h5::set_attr(g, "momentum_flux", pr.momentum_flux);
  h5::set_attr(g, "cd", pr.cd);
  h5::set_attr(g, "cv", pr.cv);
}

void write_root(H5::H5File& f, const ProfileSet& set) {
  H5::Group root = f.openGroup("/");
  h5::set_attr(root, "schema", std::string(kProfilesSchema));
  h5::set_attr(root, "schema_version", static_cast<long long>(kProfilesSchemaVersion));
  h5::set_attr(root, "source", set.source);
  const auto& n = set.nozzle;
  h5::set_attr(root, "nozzle_diameter", n.diameter);
  h5::set_attr(root, "bore_length", n.bore_length);
  h5::set_attr(root, "chamber_pressure", n.chamber_pressure);
  h5::set_attr(root, "back_pressure", n.back_pressure);
  h5::set_attr(root, "density", n.density);
  h5::set_attr(root, "viscosity", n.viscosity);
}

// Reads a required attribute, turning absence into a precise IoError.
template <class Get>
auto need(const H5::H5Object& o, const std::string& name, Get get) {
  if (!h5::has_attr(o, name))
    throw IoError(cat(h5::where(o), ": missing attribute '", name, "' (docs/formats.md)"));
  return get(o, name);
}
double need_d(const H5::H5Object& o, const std::string& n) { return need(o, n, h5::attr_double); }
long long need_i(const H5::H5Object& o, const std::string& n) { return need(o, n, h5::attr_int); }
std::string need_s(const H5::H5Object& o, const std::string& n) {
  return need(o, n, h5::attr_string);
}

Profile read_profile(const H5::Group& g) {
  Profile pr;
  for (const char* ds : {"r", "p"})
    if (!g.nameExists(ds))
      throw IoError(cat(h5::where(g), ": missing dataset '", ds, "' (docs/formats.md)"));
  pr.r = h5::read_doubles(g, "r");
  pr.p = h5::read_doubles(g, "p");
  pr.standoff = need_d(g, "standoff");
  pr.force = need_d(g, "force");
  pr.mesh_level = need_s(g, "mesh_level");
  pr.turbulence_model = need_s(g, "turbulence_model");
  pr.openfoam_version = need_s(g, "openfoam_version");
  pr.cell_count = need_i(g, "cell_count");
  pr.converged = need_i(g, "converged") != 0;
  pr.exit_velocity = need_d(g, "exit_velocity");
  pr.mass_flow = need_d(g, "mass_flow");
  pr.momentum_flux = need_d(g, "momentum_flux");
  pr.cd = need_d(g, "cd");
  pr.cv = need_d(g, "cv");
  std::string bad = check_profile(pr);
  if (!bad.empty()) throw IoError(cat(h5::where(g), ": ", bad));
  return pr;
}

common::NozzleSetting read_nozzle(const H5::H5Object& root) {
  common::NozzleSetting n;
  n.diameter = need_d(root, "nozzle_diameter");
  n.bore_length = need_d(root, "bore_length");
  n.chamber_pressure = need_d(root, "chamber_pressure");
  n.back_pressure = need_d(root, "back_pressure");
  n.density = need_d(root, "density");
  n.viscosity = need_d(root, "viscosity");
  return n;
}

}  // namespace

double force_integral(const std::vector<double>& r, const std::vector<double>& p, double pb) {
  double f = 0;
  for (std::size_t i = 1; i < r.size() && i < p.size(); ++i) {
    const double a = (p[i - 1] - pb) * r[i - 1], b = (p[i] - pb) * r[i];
    f += 0.5 * (a + b) * (r[i] - r[i - 1]);
  }
  return 2.0 * M_PI * f;
}

std::string validate_profiles(const ProfileSet& set) {
  if (set.profiles.empty()) return "no profiles";
  const auto& n = set.nozzle;
  if (!(n.diameter > 0 && n.density > 0 && std::isfinite(n.back_pressure)))
    return "nozzle setting incomplete (diameter and density must be > 0, Pb finite)";
  for (std::size_t i = 0; i < set.profiles.size(); ++i) {
    const Profile& pr = set.profiles[i];
    std::string bad = check_profile(pr);
    if (bad.empty() && i > 0 && !(pr.standoff > set.profiles[i - 1].standoff))
      bad = cat("standoff ", pr.standoff, " m is not greater than the previous one (",
                set.profiles[i - 1].standoff, " m)");
    if (!bad.empty()) return cat("profile ", i, " (standoff ", pr.standoff, " m): ", bad);
  }
  return "";
}

void write_profiles(const std::filesystem::path& path, const ProfileSet& set) {
  std::string bad = validate_profiles(set);
  if (!bad.empty()) throw IoError(cat(path.string(), ": refusing to write invalid profiles: ", bad));
  common::AtomicPath out(path);
  try {
    H5::H5File f(out.tmp().string(), H5F_ACC_TRUNC);
    write_root(f, set);
    H5::Group all = f.createGroup("profiles");
    for (std::size_t i = 0; i < set.profiles.size(); ++i) {
      H5::Group g = all.createGroup(group_name(i));
      write_profile(g, set.profiles[i]);
    }
  } catch (const H5::Exception& e) {
    throw IoError(cat(path.string(), ": HDF5 write failed: ", e.getDetailMsg()));
  }
  out.commit();
}

ProfileSet read_profiles(const std::filesystem::path& path) {
  H5::H5File f = h5::open_read(path.string());
  try {
    H5::Group root = f.openGroup("/");
    const std::string schema = need_s(root, "schema");
    if (schema != kProfilesSchema)
      throw IoError(cat(path.string(), ":/: schema is '", schema, "', expected '", kProfilesSchema, "'"));
    const long long version = need_i(root, "schema_version");
    if (version != kProfilesSchemaVersion)
      throw IoError(cat(path.string(), ":/: schema_version ", version, " is not supported (expected ",
                        kProfilesSchemaVersion, ")"));
    ProfileSet set;
    set.source = need_s(root, "source");
    set.nozzle = read_nozzle(root);
    if (!f.nameExists("profiles"))
      throw IoError(cat(path.string(), ":/profiles: missing group (docs/formats.md)"));
    H5::Group all = f.openGroup("profiles");
    const hsize_t n = all.getNumObjs();
    for (hsize_t i = 0; i < n; ++i) {
      const std::string name = group_name(i);
      if (!all.nameExists(name))
        throw IoError(cat(path.string(), ":/profiles: expected groups s_000 .. s_", n - 1,
                          " without gaps, '", name, "' is missing"));
      set.profiles.push_back(read_profile(all.openGroup(name)));
    }
    std::string bad = validate_profiles(set);
    if (!bad.empty()) throw IoError(cat(path.string(), ":/profiles: ", bad));
    return set;
  } catch (const H5::Exception& e) {
    throw IoError(cat(path.string(), ": HDF5 read failed: ", e.getDetailMsg()));
  }
}

}  // namespace jetgroove::cfd
