// Validation, writer and validating reader of boundary_table.h5 (layout in docs/formats.md).
#include "coupling/table/boundary_table.hpp"

#include <H5Cpp.h>

#include <cmath>

#include "common/error.hpp"
#include "common/files.hpp"
#include "common/h5.hpp"
#include "common/log.hpp"

namespace jetgroove::coupling {

using common::cat;
using common::IoError;
namespace h5 = common::h5;

const char* to_string(RampShape shape) {
  return shape == RampShape::Linear ? "linear" : "smoothstep";
}

const char* to_string(PathKind kind) {
  switch (kind) {
    case PathKind::Fixed: return "fixed";
    case PathKind::Line: return "line";
    case PathKind::Arc: return "arc";
  }
  return "?";
}

namespace {

void check_grid(const std::vector<double>& g, const std::string& where, const char* name,
                std::size_t min_size) {
  if (g.size() < min_size)
    throw IoError(cat(where, ":/grid/", name, ": expected at least ", min_size,
                      " points, got ", g.size()));
  for (std::size_t i = 0; i < g.size(); ++i) {
    if (!std::isfinite(g[i]))
      throw IoError(cat(where, ":/grid/", name, ": non-finite value ", g[i], " at index ", i));
    if (i > 0 && !(g[i] > g[i - 1]))
      throw IoError(cat(where, ":/grid/", name, ": expected strictly increasing values, but ",
                        name, "[", i - 1, "] = ", g[i - 1], " >= ", name, "[", i, "] = ", g[i]));
  }
}

void check_finite(double v, const std::string& where, const char* name) {
  if (!std::isfinite(v)) throw IoError(cat(where, ": ", name, " must be finite, got ", v));
}

void check_time(const TimeHistory& th, const std::string& where) {
  check_finite(th.t_start, where, "/time attribute t_start");
  if (std::isnan(th.t_stop) || th.t_stop <= th.t_start)
    throw IoError(cat(where, ":/time: t_stop (", th.t_stop, ") must be after t_start (",
                      th.t_start, ")"));
  if (!std::isfinite(th.t_ramp) || th.t_ramp < 0)
    throw IoError(cat(where, ":/time: t_ramp must be finite and >= 0 [s], got ", th.t_ramp));
  if (!std::isfinite(th.spike_factor) || th.spike_factor < 0)
    throw IoError(cat(where, ":/time: spike_factor must be >= 0, got ", th.spike_factor));
  if (th.spike_factor > 0 && !(std::isfinite(th.spike_duration) && th.spike_duration > 0))
    throw IoError(cat(where, ":/time: spike_duration must be > 0 [s] when spike_factor > 0, got ",
                      th.spike_duration));
}

void check_path(const JetPath& p, const std::string& where) {
  for (double v : {p.x0, p.y0, p.vx, p.vy, p.centre_x, p.centre_y, p.radius, p.omega, p.phase0})
    check_finite(v, where, "/path attribute");
  if (p.kind == PathKind::Arc && !(p.radius > 0))
    throw IoError(cat(where, ":/path: arc radius must be > 0 [m], got ", p.radius));
}

}  // namespace

void validate(const BoundaryTable& t, const std::string& where) {
  check_grid(t.r, where, "r", 2);
  check_grid(t.s, where, "s", 2);
  if (t.r.front() < 0)
    throw IoError(cat(where, ":/grid/r: expected r >= 0 [m], got r[0] = ", t.r.front()));
  if (t.dp.size() != t.r.size() * t.s.size())
    throw IoError(cat(where, ":/grid/dp: expected ", t.s.size() * t.r.size(), " values [ns = ",
                      t.s.size(), "][nr = ", t.r.size(), "], got ", t.dp.size()));
  for (std::size_t k = 0; k < t.dp.size(); ++k)
    if (!std::isfinite(t.dp[k]))
      throw IoError(cat(where, ":/grid/dp: non-finite value ", t.dp[k], " at [s index ",
                        k / t.r.size(), ", r index ", k % t.r.size(), "] (s = ",
                        t.s[k / t.r.size()], " m, r = ", t.r[k % t.r.size()], " m)"));
  check_finite(t.back_pressure, where, "/ attribute back_pressure");
  check_finite(t.nozzle_height, where, "/ attribute nozzle_height");
  if (!(t.nozzle_height > 0))
    throw IoError(cat(where, ": / attribute nozzle_height must be > 0 [m], got ", t.nozzle_height));
  if (!std::isfinite(t.tail_exponent) || t.tail_exponent < 0)
    throw IoError(cat(where, ": / attribute tail_exponent must be finite and >= 0, got ",
                      t.tail_exponent));
  check_time(t.time, where);
  check_path(t.path, where);
}

// ---------------------------------------------------------------- writer

namespace {

void write_with_units(H5::Group& g, const std::string& name, const std::vector<double>& v,
                      const std::vector<hsize_t>& dims, const std::string& units) {
  h5::write_doubles(g, name, v, dims);
  H5::DataSet ds = g.openDataSet(name);
  h5::set_attr(ds, "units", units);
}

void write_time_path(H5::H5File& f, const BoundaryTable& t) {
  H5::Group tg = f.createGroup("/time");
  h5::set_attr(tg, "t_start", t.time.t_start);
  h5::set_attr(tg, "t_stop", t.time.t_stop);
  h5::set_attr(tg, "t_ramp", t.time.t_ramp);
  h5::set_attr(tg, "ramp_shape", std::string(to_string(t.time.shape)));
  h5::set_attr(tg, "spike_factor", t.time.spike_factor);
  h5::set_attr(tg, "spike_duration", t.time.spike_duration);
  H5::Group pg = f.createGroup("/path");
  const JetPath& p = t.path;
  h5::set_attr(pg, "kind", std::string(to_string(p.kind)));
  const std::pair<const char*, double> attrs[] = {
      {"x0", p.x0},         {"y0", p.y0},         {"vx", p.vx},
      {"vy", p.vy},         {"centre_x", p.centre_x}, {"centre_y", p.centre_y},
      {"radius", p.radius}, {"omega", p.omega},   {"phase0", p.phase0}};
  for (const auto& [name, v] : attrs) h5::set_attr(pg, name, v);
}

void write_fit(H5::H5File& f, const BoundaryTable& t) {
  H5::Group g = f.createGroup("/fit");
  const FitRecord& fr = t.fit;
  h5::set_attr(g, "shape", fr.shape);
  h5::set_attr(g, "p_core", fr.p_core);
  h5::set_attr(g, "x_c", fr.x_c);
  h5::set_attr(g, "n", fr.n);
  h5::set_attr(g, "decay_defaults", static_cast<long long>(fr.decay_defaults ? 1 : 0));
  const hsize_t n = fr.standoff.size();
  write_with_units(g, "standoff", fr.standoff, {n}, "m");
  write_with_units(g, "p0", fr.p0, {n}, "Pa");
  write_with_units(g, "width", fr.width, {n}, "m");
  write_with_units(g, "exponent", fr.exponent, {n}, "1");
}

}  // namespace

void write_boundary_table(const std::filesystem::path& file, const BoundaryTable& t) {
  validate(t, file.string());
  const std::size_t nf = t.fit.standoff.size();
  if (t.fit.p0.size() != nf || t.fit.width.size() != nf || t.fit.exponent.size() != nf)
    throw IoError(cat(file.string(), ":/fit: standoff, p0, width and exponent must have the "
                      "same length"));
  common::AtomicPath out(file);
  try {
    H5::H5File f(out.tmp().string(), H5F_ACC_TRUNC);
    h5::set_attr(f, "schema", std::string(kBoundaryTableSchema));
    h5::set_attr(f, "schema_version", static_cast<long long>(kBoundaryTableVersion));
    h5::set_attr(f, "back_pressure", t.back_pressure);
    h5::set_attr(f, "nozzle_height", t.nozzle_height);
    h5::set_attr(f, "nozzle_diameter", t.nozzle_diameter);
    h5::set_attr(f, "tail_exponent", t.tail_exponent);
    H5::Group g = f.createGroup("/grid");
    write_with_units(g, "r", t.r, {t.r.size()}, "m");
    write_with_units(g, "s", t.s, {t.s.size()}, "m");
    write_with_units(g, "dp", t.dp, {t.s.size(), t.r.size()}, "Pa");
    write_time_path(f, t);
    write_fit(f, t);
    H5::Group pv = f.createGroup("/provenance");
    for (const auto& [k, v] : t.provenance) h5::set_attr(pv, k, v);
  } catch (const H5::Exception& e) {
    throw IoError(cat(file.string(), ": cannot write boundary table: ", e.getDetailMsg()));
  }
  out.commit();
}

}  // namespace jetgroove::coupling
