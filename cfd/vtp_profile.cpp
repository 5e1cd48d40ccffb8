// VTK XML PolyData (.vtp) profile files: a small reader for ASCII DataArrays (no VTK link:
// the cfd stage depends on common only) and the matching writer.
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "cfd/profile_import.hpp"
#include "common/error.hpp"
#include "common/files.hpp"
#include "common/log.hpp"

namespace jetgroove::cfd {
namespace fs = std::filesystem;
using common::cat;
using common::IoError;

namespace {

// A view of the file text that reports positions as line:col.
struct Xml {
  std::string text;
  std::string file;
  std::string at(std::size_t pos) const {
    int line = 1, col = 1;
    for (std::size_t i = 0; i < pos && i < text.size(); ++i) {
      if (text[i] == '\n') ++line, col = 1;
      else ++col;
    }
    return cat(file, ":", line, ":", col);
  }
};

std::string attribute(const std::string& tag, const std::string& name) {
  const std::string key = " " + name + "=\"";
  const auto a = tag.find(key);
  if (a == std::string::npos) return "";
  const auto b = tag.find('"', a + key.size());
  return tag.substr(a + key.size(), b - a - key.size());
}

// Finds the next <DataArray ...> in [from, to) with Name == name (or any if name is "").
struct Array {
  std::vector<double> values;
  int components = 1;
  std::size_t pos = 0;
};

bool find_array(const Xml& x, std::size_t from, std::size_t to, const std::string& name, Array& out) {
  for (std::size_t p = x.text.find("<DataArray", from); p != std::string::npos && p < to;
       p = x.text.find("<DataArray", p + 1)) {
    const std::size_t close = x.text.find('>', p);
    const std::string tag = x.text.substr(p, close - p);
    if (!name.empty() && attribute(tag, "Name") != name) continue;
    const std::string format = attribute(tag, "format");
    if (format != "ascii")
      throw IoError(cat(x.at(p), ": DataArray '", attribute(tag, "Name"), "' has format=\"", format,
                        "\"; only ascii is read (ParaView: Save Data, Data Mode Ascii)"));
    const std::size_t end = x.text.find("</DataArray>", close);
    if (end == std::string::npos) throw IoError(cat(x.at(p), ": DataArray without </DataArray> (truncated file?)"));
    out.components = attribute(tag, "NumberOfComponents").empty() ? 1 : std::atoi(attribute(tag, "NumberOfComponents").c_str());
    out.pos = p;
    std::istringstream in(x.text.substr(close + 1, end - close - 1));
    for (std::string tok; in >> tok;) {
      char* e = nullptr;
      const double v = std::strtod(tok.c_str(), &e);
      if (*e != '\0' || !std::isfinite(v))
        throw IoError(cat(x.at(p), ": DataArray '", attribute(tag, "Name"), "': expected finite numbers, got \"", tok, "\""));
      out.values.push_back(v);
    }
    return true;
  }
  return false;
}

Profile read_piece(const Xml& x, std::size_t from, std::size_t to, const common::NozzleSetting& n) {
  const std::string piece_tag = x.text.substr(from, x.text.find('>', from) - from);
  const long npts = std::strtol(attribute(piece_tag, "NumberOfPoints").c_str(), nullptr, 10);
  const std::size_t points = x.text.find("<Points>", from), pdata = x.text.find("<PointData", from);
  Array xyz, p;
  if (points == std::string::npos || points > to || !find_array(x, points, to, "", xyz) || xyz.components != 3)
    throw IoError(cat(x.at(from), ": Piece without a 3-component <Points> DataArray"));
  if (pdata == std::string::npos || pdata > to || !find_array(x, pdata, to, "p", p)) {
    const bool in_cells = x.text.find("<CellData", from) < to;
    throw IoError(cat(x.at(from), ": Piece without PointData array 'p' [Pa]",
                      in_cells ? " (is p in CellData? apply Cell Data to Point Data in ParaView)" : ""));
  }
  if (static_cast<long>(xyz.values.size()) != 3 * npts || static_cast<long>(p.values.size()) != npts)
    throw IoError(cat(x.at(from), ": NumberOfPoints=", npts, " but Points has ", xyz.values.size() / 3, " and p has ",
                      p.values.size(), " values (truncated file?)"));
  Profile pr;
  pr.standoff = npts > 0 ? xyz.values[0] : 0;
  for (long i = 0; i < npts; ++i) {
    if (std::abs(xyz.values[3 * i] - pr.standoff) > 1e-9 * std::max(std::abs(pr.standoff), 1e-3))
      throw IoError(cat(x.at(xyz.pos), ": point ", i, " has x = ", xyz.values[3 * i], " m, expected all on the target plane x = ",
                        pr.standoff, " m"));
    pr.r.push_back(std::hypot(xyz.values[3 * i + 1], xyz.values[3 * i + 2]));
    pr.p.push_back(p.values[i]);
    if (i > 0 && !(pr.r[i] > pr.r[i - 1]))
      throw IoError(cat(x.at(xyz.pos), ": point ", i, ": r = ", pr.r[i], " m is not greater than r = ", pr.r[i - 1],
                        " m of point ", i - 1, " (radii must be strictly increasing)"));
  }
  pr.force = force_integral(pr.r, pr.p, n.back_pressure);
  pr.exit_velocity = pr.mass_flow = pr.momentum_flux = pr.cd = pr.cv = std::nan("");
  return pr;
}

}  // namespace

ProfileSet read_profile_vtp(const fs::path& file, const common::NozzleSetting& n) {
  const Xml x{common::read_file(file), file.string()};
  if (x.text.find("<VTKFile") == std::string::npos || x.text.find("type=\"PolyData\"") == std::string::npos)
    throw IoError(cat(file.string(), ":1:1: not a VTK XML PolyData file (expected <VTKFile type=\"PolyData\">)"));
  if (x.text.find("</VTKFile>") == std::string::npos) throw IoError(cat(file.string(), ": no </VTKFile> (truncated file?)"));
  ProfileSet set{n, "import:" + file.string(), {}};
  for (std::size_t p = x.text.find("<Piece"); p != std::string::npos; p = x.text.find("<Piece", p + 1)) {
    const std::size_t end = x.text.find("</Piece>", p);
    if (end == std::string::npos) throw IoError(cat(x.at(p), ": <Piece> without </Piece> (truncated file?)"));
    set.profiles.push_back(read_piece(x, p, end, n));
  }
  if (set.profiles.empty()) throw IoError(cat(file.string(), ": no <Piece> in the PolyData"));
  return set;
}

void write_profile_vtp(const fs::path& file, const ProfileSet& set) {
  std::ostringstream o;
  o.precision(17);
  o << "<?xml version=\"1.0\"?>\n<!-- jetgroove pressure profiles: points on the target plane x = standoff, "
       "p absolute [Pa] -->\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n<PolyData>\n";
  for (const auto& pr : set.profiles) {
    const std::size_t n = pr.r.size();
    o << "<Piece NumberOfPoints=\"" << n << "\" NumberOfVerts=\"" << n << "\">\n<PointData Scalars=\"p\">\n"
      << "<DataArray type=\"Float64\" Name=\"p\" format=\"ascii\">\n";
    for (double v : pr.p) o << v << "\n";
    o << "</DataArray>\n</PointData>\n<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (double r : pr.r) o << pr.standoff << " " << r << " 0\n";
    o << "</DataArray>\n</Points>\n<Verts>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < n; ++i) o << i << "\n";
    o << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < n; ++i) o << i + 1 << "\n";
    o << "</DataArray>\n</Verts>\n</Piece>\n";
  }
  o << "</PolyData>\n</VTKFile>\n";
  common::write_file_atomic(file, o.str());
}

}  // namespace jetgroove::cfd
