// Validating reader of boundary_table.h5: every missing or malformed object is reported as
// "<file>:<object>: expected ..., got ..." before any value is used.
#include <H5Cpp.h>

#include "common/error.hpp"
#include "common/h5.hpp"
#include "common/log.hpp"
#include "coupling/table/boundary_table.hpp"

namespace jetgroove::coupling {

using common::cat;
using common::IoError;
namespace h5 = common::h5;

namespace {

struct Reader {
  std::string file;

  // `name` must exist under `parent` and be of `type` (a group where a dataset should be, or
  // a dangling link, is reported as such instead of as a bare HDF5 failure).
  void need_object(const H5::Group& parent, const std::string& obj, const std::string& name,
                   H5O_type_t type, const char* what) const {
    if (!parent.nameExists(name))
      throw IoError(cat(file, ":", obj, ": missing ", what, " (expected by schema ",
                        kBoundaryTableSchema, " version ", kBoundaryTableVersion, ")"));
    H5O_type_t got = H5O_TYPE_UNKNOWN;
    try {
      got = parent.childObjType(name);
    } catch (const H5::Exception&) {
      throw IoError(cat(file, ":", obj, ": cannot be opened (broken link or corrupt object)"));
    }
    if (got != type)
      throw IoError(cat(file, ":", obj, ": expected a ", what, ", found another kind of object"));
  }

  H5::Group group(const H5::Group& parent, const std::string& name) const {
    need_object(parent, name, name, H5O_TYPE_GROUP, "group");
    return parent.openGroup(name);
  }

  void need_attr(const H5::H5Object& o, const std::string& obj, const std::string& name) const {
    if (!h5::has_attr(o, name))
      throw IoError(cat(file, ":", obj, ": missing attribute '", name, "'"));
  }
  double number(const H5::H5Object& o, const std::string& obj, const std::string& name) const {
    need_attr(o, obj, name);
    return h5::attr_double(o, name);
  }
  std::string text(const H5::H5Object& o, const std::string& obj, const std::string& name) const {
    need_attr(o, obj, name);
    return h5::attr_string(o, name);
  }

  // Dataset `obj` (absolute path) with the expected rank and `units` attribute.
  std::vector<double> dataset(const H5::Group& g, const std::string& obj, const std::string& name,
                              std::size_t rank, const std::string& units,
                              std::vector<hsize_t>* dims_out = nullptr) const {
    need_object(g, obj, name, H5O_TYPE_DATASET, "dataset");
    H5::DataSet ds = g.openDataSet(name);
    const int got_rank = ds.getSpace().getSimpleExtentNdims();
    if (got_rank != static_cast<int>(rank))
      throw IoError(cat(file, ":", obj, ": expected a rank-", rank, " dataset, got rank ",
                        got_rank));
    if (!h5::has_attr(ds, "units"))
      throw IoError(cat(file, ":", obj, ": missing attribute 'units' (expected \"", units, "\")"));
    const std::string got_units = h5::attr_string(ds, "units");
    if (got_units != units)
      throw IoError(cat(file, ":", obj, ": attribute 'units' is \"", got_units,
                        "\", expected \"", units, "\""));
    std::vector<hsize_t> dims;
    std::vector<double> v = h5::read_doubles(g, name, &dims);
    if (dims_out) *dims_out = dims;
    return v;
  }
};

void check_schema(const Reader& rd, const H5::H5File& f) {
  const std::string schema = rd.text(f, "/", "schema");
  if (schema != kBoundaryTableSchema)
    throw IoError(cat(rd.file, ":/: attribute 'schema' is \"", schema, "\", expected \"",
                      kBoundaryTableSchema, "\""));
  rd.need_attr(f, "/", "schema_version");
  const long long version = h5::attr_int(f, "schema_version");
  if (version != kBoundaryTableVersion)
    throw IoError(cat(rd.file, ":/: schema_version ", version, " is not supported (this reader "
                      "reads version ", kBoundaryTableVersion, ")"));
}

void read_grid(const Reader& rd, const H5::H5File& f, BoundaryTable& t) {
  H5::Group g = rd.group(f, "/grid");
  t.r = rd.dataset(g, "/grid/r", "r", 1, "m");
  t.s = rd.dataset(g, "/grid/s", "s", 1, "m");
  std::vector<hsize_t> dims;
  t.dp = rd.dataset(g, "/grid/dp", "dp", 2, "Pa", &dims);
  if (dims[0] != t.s.size() || dims[1] != t.r.size())
    throw IoError(cat(rd.file, ":/grid/dp: expected shape [", t.s.size(), ", ", t.r.size(),
                      "] (ns = len(/grid/s), nr = len(/grid/r)), got [", dims[0], ", ", dims[1],
                      "]"));
}

RampShape ramp_shape(const Reader& rd, const std::string& name) {
  if (name == "linear") return RampShape::Linear;
  if (name == "smoothstep") return RampShape::Smoothstep;
  throw IoError(cat(rd.file, ":/time: ramp_shape \"", name, "\" unknown (expected linear or "
                    "smoothstep)"));
}

PathKind path_kind(const Reader& rd, const std::string& name) {
  if (name == "fixed") return PathKind::Fixed;
  if (name == "line") return PathKind::Line;
  if (name == "arc") return PathKind::Arc;
  throw IoError(cat(rd.file, ":/path: kind \"", name, "\" unknown (expected fixed, line or arc)"));
}

void read_time_path(const Reader& rd, const H5::H5File& f, BoundaryTable& t) {
  H5::Group tg = rd.group(f, "/time");
  TimeHistory& th = t.time;
  th.t_start = rd.number(tg, "/time", "t_start");
  th.t_stop = rd.number(tg, "/time", "t_stop");
  th.t_ramp = rd.number(tg, "/time", "t_ramp");
  th.shape = ramp_shape(rd, rd.text(tg, "/time", "ramp_shape"));
  th.spike_factor = rd.number(tg, "/time", "spike_factor");
  th.spike_duration = rd.number(tg, "/time", "spike_duration");
  H5::Group pg = rd.group(f, "/path");
  JetPath& p = t.path;
  p.kind = path_kind(rd, rd.text(pg, "/path", "kind"));
  const std::pair<const char*, double*> attrs[] = {
      {"x0", &p.x0},         {"y0", &p.y0},         {"vx", &p.vx},
      {"vy", &p.vy},         {"centre_x", &p.centre_x}, {"centre_y", &p.centre_y},
      {"radius", &p.radius}, {"omega", &p.omega},   {"phase0", &p.phase0}};
  for (const auto& [name, dst] : attrs) *dst = rd.number(pg, "/path", name);
}

void read_fit(const Reader& rd, const H5::H5File& f, BoundaryTable& t) {
  H5::Group g = rd.group(f, "/fit");
  FitRecord& fr = t.fit;
  fr.shape = rd.text(g, "/fit", "shape");
  fr.p_core = rd.number(g, "/fit", "p_core");
  fr.x_c = rd.number(g, "/fit", "x_c");
  fr.n = rd.number(g, "/fit", "n");
  rd.need_attr(g, "/fit", "decay_defaults");
  fr.decay_defaults = h5::attr_int(g, "decay_defaults") != 0;
  fr.standoff = rd.dataset(g, "/fit/standoff", "standoff", 1, "m");
  fr.p0 = rd.dataset(g, "/fit/p0", "p0", 1, "Pa");
  fr.width = rd.dataset(g, "/fit/width", "width", 1, "m");
  fr.exponent = rd.dataset(g, "/fit/exponent", "exponent", 1, "1");
  const std::size_t n = fr.standoff.size();
  if (fr.p0.size() != n || fr.width.size() != n || fr.exponent.size() != n)
    throw IoError(cat(rd.file, ":/fit: standoff, p0, width and exponent must have the same "
                      "length, got ", n, ", ", fr.p0.size(), ", ", fr.width.size(), ", ",
                      fr.exponent.size()));
}

void read_provenance(const Reader& rd, const H5::H5File& f, BoundaryTable& t) {
  if (!f.nameExists("provenance")) return;  // optional: tables built by hand have none
  H5::Group g = f.openGroup("provenance");
  const int n = g.getNumAttrs();
  for (int i = 0; i < n; ++i) {
    const std::string name = g.openAttribute(static_cast<unsigned>(i)).getName();
    t.provenance[name] = rd.text(g, "/provenance", name);
  }
}

}  // namespace

namespace {

// HDF5 prints its error stack to stderr before throwing; the reader reports every failure
// itself, so the stack is silenced while reading and the previous handler restored after.
class QuietHdf5 {
 public:
  QuietHdf5() {
    H5::Exception::getAutoPrint(func_, &data_);
    H5::Exception::dontPrint();
  }
  ~QuietHdf5() { H5::Exception::setAutoPrint(func_, data_); }
  QuietHdf5(const QuietHdf5&) = delete;
  QuietHdf5& operator=(const QuietHdf5&) = delete;

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

}  // namespace

BoundaryTable read_boundary_table(const std::filesystem::path& file) {
  const QuietHdf5 quiet;
  Reader rd{file.string()};
  BoundaryTable t;
  H5::H5File f = h5::open_read(rd.file);
  try {
    check_schema(rd, f);
    t.back_pressure = rd.number(f, "/", "back_pressure");
    t.nozzle_height = rd.number(f, "/", "nozzle_height");
    t.nozzle_diameter = rd.number(f, "/", "nozzle_diameter");
    t.tail_exponent = rd.number(f, "/", "tail_exponent");
    read_grid(rd, f, t);
    read_time_path(rd, f, t);
    read_fit(rd, f, t);
    read_provenance(rd, f, t);
  } catch (const H5::Exception& e) {
    throw IoError(cat(rd.file, ": malformed boundary table: ", e.getDetailMsg()));
  }
  validate(t, rd.file);
  return t;
}

}  // namespace jetgroove::coupling
