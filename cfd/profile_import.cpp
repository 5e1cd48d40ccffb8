// CSV and OpenFOAM raw profile files (readers with line/column errors, writers), and the
// extension -> reader table.
#include "cfd/profile_import.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "cfd/extraction.hpp"
#include "cfd/raw_surface.hpp"
#include "common/error.hpp"
#include "common/files.hpp"
#include "common/log.hpp"
#include "common/units.hpp"

namespace jetgroove::cfd {
namespace fs = std::filesystem;
using common::cat;
using common::IoError;

namespace {

std::string trim(const std::string& s) {
  std::size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

struct Field {
  std::string text;
  int col = 1;  // 1-based character column
};

std::vector<Field> split_csv(const std::string& line) {
  std::vector<Field> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    const std::string raw = line.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    std::size_t lead = 0;
    while (lead < raw.size() && std::isspace(static_cast<unsigned char>(raw[lead]))) ++lead;
    out.push_back({trim(raw), static_cast<int>(start + lead) + 1});
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

// One header column: "name [unit]" -> name and SI factor.
struct Column {
  std::string name;
  double factor = 1;
};

double unit_factor(const std::string& unit, const std::string& si, const std::string& where, const std::string& name) {
  std::string err;
  const auto v = common::parse_quantity("1 " + unit, si, err);
  if (!v) {
    std::string valid;
    for (const auto& u : common::accepted_units(si)) valid += (valid.empty() ? "" : ", ") + u;
    throw IoError(cat(where, ": column '", name, "': unit '", unit, "' is not a unit of ", si, " (valid: ", valid, ")"));
  }
  return *v;
}

Column parse_column(const Field& f, const std::string& where_line) {
  const std::string where = cat(where_line, ":", f.col);
  const auto open = f.text.find('['), close = f.text.find(']');
  const std::string name = trim(f.text.substr(0, open));
  static const std::map<std::string, std::string> si = {{"r", "m"}, {"standoff", "m"}, {"p", "Pa"}, {"dp", "Pa"}};
  const auto it = si.find(name);
  if (it == si.end())
    throw IoError(cat(where, ": unknown column '", name, "' (valid: r, p, dp, standoff; each with a unit, e.g. 'r [mm]')"));
  if (open == std::string::npos || close == std::string::npos || close < open || trim(f.text.substr(open + 1, close - open - 1)).empty())
    throw IoError(cat(where, ": column '", name, "': unit missing, expected '", name, " [", it->second, "]' or another unit"));
  return {name, unit_factor(trim(f.text.substr(open + 1, close - open - 1)), it->second, where, name)};
}

double parse_cell(const Field& f, const std::string& where_line, const std::string& column) {
  const std::string where = cat(where_line, ":", f.col, ": column '", column, "'");
  if (f.text.empty()) throw IoError(cat(where, ": expected a number, got an empty field"));
  char* end = nullptr;
  const double v = std::strtod(f.text.c_str(), &end);
  if (end == f.text.c_str() || *end != '\0') throw IoError(cat(where, ": expected a number, got \"", f.text, "\""));
  if (!std::isfinite(v)) throw IoError(cat(where, ": value \"", f.text, "\" is not finite"));
  return v;
}

// "# standoff: 3 mm" comment: the standoff of a file without a standoff column.
bool standoff_comment(const std::string& line, const std::string& where, double& standoff) {
  const std::string body = trim(line.substr(1));
  if (body.rfind("standoff:", 0) != 0) return false;
  std::string err;
  const auto v = common::parse_quantity(trim(body.substr(9)), "m", err);
  if (!v || !(*v > 0)) throw IoError(cat(where, ": standoff comment: ", err.empty() ? "expected a positive length" : err));
  standoff = *v;
  return true;
}

struct CsvPoint {
  double standoff, r, p;
  int line;
};

void finish_profile(Profile& pr, const common::NozzleSetting& n) {
  pr.force = force_integral(pr.r, pr.p, n.back_pressure);
  pr.exit_velocity = pr.mass_flow = pr.momentum_flux = pr.cd = pr.cv = std::nan("");
  pr.cell_count = 0;
  pr.converged = false;
}

// Groups rows by standoff (each group contiguous, radii strictly increasing, >= 0).
ProfileSet group_points(const std::vector<CsvPoint>& pts, const fs::path& file, const common::NozzleSetting& n) {
  ProfileSet set{n, "import:" + file.string(), {}};
  std::map<double, int> group_line;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const CsvPoint& q = pts[i];
    const std::string where = cat(file.string(), ":", q.line);
    if (i == 0 || q.standoff != pts[i - 1].standoff) {
      if (group_line.count(q.standoff))
        throw IoError(cat(where, ": standoff ", q.standoff, " m appears again (first block at line ", group_line[q.standoff],
                          "); keep each standoff's rows together"));
      group_line[q.standoff] = q.line;
      set.profiles.push_back({});
      set.profiles.back().standoff = q.standoff;
    } else if (!(q.r > pts[i - 1].r)) {
      throw IoError(cat(where, ": r = ", q.r, " m is ", q.r == pts[i - 1].r ? "a duplicate of" : "smaller than",
                        " r = ", pts[i - 1].r, " m on line ", pts[i - 1].line, ": radii must be strictly increasing"));
    }
    set.profiles.back().r.push_back(q.r);
    set.profiles.back().p.push_back(q.p);
  }
  for (auto& pr : set.profiles) {
    if (pr.r.size() < 2)
      throw IoError(cat(file.string(), ": standoff ", pr.standoff, " m has ", pr.r.size(), " point(s), needs at least 2"));
    finish_profile(pr, n);
  }
  std::sort(set.profiles.begin(), set.profiles.end(), [](const Profile& a, const Profile& b) { return a.standoff < b.standoff; });
  return set;
}

}  // namespace

ProfileSet read_profile_csv(const fs::path& file, const common::NozzleSetting& n) {
  std::ifstream in(file);
  if (!in) throw IoError(cat(file.string(), ": cannot open profile file"));
  std::vector<Column> cols;
  int ir = -1, ip = -1, idp = -1, is = -1;
  double comment_standoff = 0;
  std::vector<CsvPoint> pts;
  std::string line;
  for (int ln = 1; std::getline(in, line); ++ln) {
    const std::string where = cat(file.string(), ":", ln);
    if (trim(line).empty()) continue;
    if (trim(line)[0] == '#') {
      standoff_comment(trim(line), where, comment_standoff);
      continue;
    }
    const std::vector<Field> fields = split_csv(line);
    if (cols.empty()) {
      for (std::size_t c = 0; c < fields.size(); ++c) {
        cols.push_back(parse_column(fields[c], where));
        int& slot = cols.back().name == "r" ? ir : cols.back().name == "p" ? ip : cols.back().name == "dp" ? idp : is;
        if (slot >= 0) throw IoError(cat(where, ":", fields[c].col, ": column '", cols.back().name, "' appears twice"));
        slot = static_cast<int>(c);
      }
      if (ir < 0) throw IoError(cat(where, ": missing column 'r' (header must name r and p, e.g. 'r [m],p [Pa]')"));
      if (ip < 0 && idp < 0) throw IoError(cat(where, ": missing column 'p' (absolute) or 'dp' (p - Pb), e.g. 'p [Pa]'"));
      if (ip >= 0 && idp >= 0) throw IoError(cat(where, ": give either 'p' or 'dp', not both"));
      if (is < 0 && comment_standoff <= 0)
        throw IoError(cat(where, ": no 'standoff' column and no '# standoff: <length>' comment before the header"));
      continue;
    }
    if (fields.size() != cols.size())
      throw IoError(cat(where, ":", fields.back().col, ": expected ", cols.size(), " fields, got ", fields.size(),
                        fields.size() < cols.size() ? " (truncated line?)" : ""));
    CsvPoint q{comment_standoff, 0, 0, ln};
    q.r = parse_cell(fields[ir], where, "r") * cols[ir].factor;
    if (q.r < 0) throw IoError(cat(where, ":", fields[ir].col, ": column 'r': radius ", q.r, " m is negative"));
    q.p = ip >= 0 ? parse_cell(fields[ip], where, "p") * cols[ip].factor
                  : n.back_pressure + parse_cell(fields[idp], where, "dp") * cols[idp].factor;
    if (is >= 0) {
      q.standoff = parse_cell(fields[is], where, "standoff") * cols[is].factor;
      if (!(q.standoff > 0)) throw IoError(cat(where, ":", fields[is].col, ": column 'standoff': must be positive"));
    }
    pts.push_back(q);
  }
  if (cols.empty()) throw IoError(cat(file.string(), ": empty file: expected a header such as 'standoff [m],r [m],p [Pa]'"));
  if (pts.empty()) throw IoError(cat(file.string(), ": no data rows after the header"));
  return group_points(pts, file, n);
}

ProfileSet read_profile_raw(const fs::path& file, const common::NozzleSetting& n) {
  const RawSurface raw = read_raw_surface(file);
  const int cx = raw.column("x");
  if (raw.columns.size() != 4)
    throw IoError(cat(file.string(), ": expected a scalar pressure field (# x y z p), got ", raw.columns.size() - 3, " components"));
  double lo = raw.rows.front()[cx], hi = lo;
  for (const auto& row : raw.rows) lo = std::min(lo, row[cx]), hi = std::max(hi, row[cx]);
  if (hi - lo > 1e-9 * std::max(std::abs(hi), 1e-3) || !(lo > 0))
    throw IoError(cat(file.string(), ": face centres span x = ", lo, " .. ", hi,
                      " m: expected the target plane x = standoff > 0 (jet along +x from x = 0)"));
  // No wedge correction: an imported surface is taken as a plane section (r = sqrt(y^2+z^2)).
  const WallProfile w = wall_profile(raw, n.density, n.back_pressure, 0.0, n.diameter);
  ProfileSet set{n, "import:" + file.string(), {}};
  Profile pr;
  pr.standoff = 0.5 * (lo + hi);
  pr.r = w.r;
  pr.p = w.p;
  finish_profile(pr, n);
  set.profiles.push_back(pr);
  return set;
}

void write_profile_csv(const fs::path& file, const ProfileSet& set) {
  std::ostringstream o;
  o.precision(17);
  o << "# jetgroove pressure profiles: absolute wall pressure p(r) per standoff (" << set.source << ")\n";
  o << "standoff [m],r [m],p [Pa]\n";
  for (const auto& pr : set.profiles)
    for (std::size_t i = 0; i < pr.r.size(); ++i) o << pr.standoff << "," << pr.r[i] << "," << pr.p[i] << "\n";
  common::write_file_atomic(file, o.str());
}

void write_profile_raw(const fs::path& file, const Profile& pr, const common::NozzleSetting& n) {
  std::ostringstream o;
  o.precision(17);
  o << "# p  FACE_DATA " << pr.r.size() << "\n# x  y  z  p\n";
  for (std::size_t i = 0; i < pr.r.size(); ++i)
    o << pr.standoff << " " << pr.r[i] << " 0 " << (pr.p[i] - n.back_pressure) / n.density << "\n";
  common::write_file_atomic(file, o.str());
}

const std::vector<ProfileFormat>& profile_formats() {
  static const std::vector<ProfileFormat> formats = {
      {".csv", "CSV, header naming columns with units (standoff [m], r [m], p [Pa] | dp [Pa])", &read_profile_csv},
      {".raw", "OpenFOAM raw surface (# x y z p), kinematic gauge pressure on the plane x = standoff", &read_profile_raw},
      {".vtp", "VTK XML PolyData, ASCII, PointData p [Pa] absolute, one Piece per standoff", &read_profile_vtp},
  };
  return formats;
}

ProfileSet read_profile_file(const fs::path& file, const common::NozzleSetting& n) {
  if (!fs::exists(file)) throw IoError(cat(file.string(), ": profile file not found"));
  const std::string ext = file.extension().string();
  std::string valid;
  for (const auto& f : profile_formats()) {
    if (f.extension == ext) {
      ProfileSet set = f.read(file, n);
      const std::string bad = validate_profiles(set);
      if (!bad.empty()) throw IoError(cat(file.string(), ": ", bad));
      return set;
    }
    valid += cat(valid.empty() ? "" : ", ", f.extension, " (", f.description, ")");
  }
  throw IoError(cat(file.string(), ": unknown profile format '", ext, "'; valid: ", valid));
}

}  // namespace jetgroove::cfd
