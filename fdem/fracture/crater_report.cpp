// Crater CSV / YAML / VTP writers (see crater_report.hpp).
#include "fdem/fracture/crater_report.hpp"

#include <algorithm>
#include <map>
#include <sstream>
#include <vector>

#include "common/files.hpp"

namespace jetgroove::fdem {
namespace {

// Flat (name, value) list shared by the CSV row and crater.yaml, in a fixed order.
std::vector<std::pair<std::string, double>> scalars(const CraterRecord& r) {
  std::vector<std::pair<std::string, double>> v = {
      {"time_s", r.time},
      {"max_depth_m", r.metrics.max_depth},
      {"width_m", r.metrics.width},
      {"removed_volume_m3", r.metrics.removed_volume},
      {"removed_mass_kg", r.metrics.removed_mass},
      {"removed_tets", r.metrics.removed_tets},
      {"removed_fragments", r.removed.fragments},
      {"removed_momentum_x_kg_m_s", r.removed.momentum[0]},
      {"removed_momentum_y_kg_m_s", r.removed.momentum[1]},
      {"removed_momentum_z_kg_m_s", r.removed.momentum[2]},
      {"removed_kinetic_energy_J", r.removed.kinetic_energy},
      {"fragments", r.fragments.count},
      {"detached_fragments", r.fragments.detached},
      {"wetted_faces", r.wetted_faces},
      {"broken_joints", r.joints.total}};
  for (int k = 0; k < kJointRoles; ++k)
    v.push_back({"broken_" + std::string(kJointRoleNames[k]), r.joints.by_role(k)});
  for (int m = 1; m < 4; ++m)
    v.push_back({"broken_" + std::string(kFailureModeNames[m]), r.joints.by_mode(m)});
  return v;
}

std::string num(double x) {
  std::ostringstream os;
  os.precision(10);
  os << x;
  return os.str();
}

}  // namespace

std::string crater_csv_header() {
  std::string s;
  for (const auto& [k, v] : scalars(CraterRecord{})) {
    if (!s.empty()) s += ',';
    s += k;
  }
  s += '\n';
  return s;
}

std::string crater_csv_row(const CraterRecord& r) {
  std::string s;
  for (const auto& [k, v] : scalars(r)) {
    if (!s.empty()) s += ',';
    s += num(v);
  }
  s += '\n';
  return s;
}

std::string crater_yaml(const CraterRecord& r, int largest) {
  std::ostringstream os;
  os << "# Crater metrics (fdem_fracture, docs/fdem.md \"Crater metrics\"); SI units in the keys.\n";
  for (const auto& [k, v] : scalars(r)) os << k << ": " << num(v) << "\n";
  const auto list = [&](const char* key, const std::vector<double>& xs, size_t n) {
    os << key << ": [";
    for (size_t i = 0; i < std::min(n, xs.size()); ++i) os << (i ? ", " : "") << num(xs[i]);
    os << "]\n";
  };
  list("profile_s_m", r.metrics.profile_s, r.metrics.profile_s.size());
  list("profile_depth_m", r.metrics.profile_depth, r.metrics.profile_depth.size());
  list("largest_fragment_volumes_m3", r.fragments.volumes, static_cast<size_t>(std::max(largest, 0)));
  return os.str();
}

void write_crater_yaml(const std::filesystem::path& path, const CraterRecord& r) {
  common::write_file_atomic(path, crater_yaml(r));
}

void write_faces_vtp(const std::filesystem::path& path, const SurfaceFaces& s,
                     std::span<const int32_t> faces, std::span<const double> x,
                     std::span<const uint8_t> wetted) {
  std::map<int32_t, int32_t> local;  // node id -> point index, in increasing node order
  for (int32_t f : faces)
    for (int k = 0; k < 3; ++k) local.emplace(s.nodes[3 * f + k], 0);
  int32_t next = 0;
  for (auto& [node, idx] : local) idx = next++;
  std::ostringstream os;
  os.precision(12);
  os << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
     << "<PolyData>\n<Piece NumberOfPoints=\"" << local.size() << "\" NumberOfPolys=\"" << faces.size()
     << "\">\n<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const auto& [node, idx] : local)
    os << x[3 * node] << ' ' << x[3 * node + 1] << ' ' << x[3 * node + 2] << '\n';
  os << "</DataArray>\n</Points>\n<Polys>\n<DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">\n";
  for (int32_t f : faces)
    os << local[s.nodes[3 * f]] << ' ' << local[s.nodes[3 * f + 1]] << ' ' << local[s.nodes[3 * f + 2]] << '\n';
  os << "</DataArray>\n<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">\n";
  for (size_t i = 0; i < faces.size(); ++i) os << 3 * (i + 1) << '\n';
  os << "</DataArray>\n</Polys>\n<CellData>\n<DataArray type=\"Int32\" Name=\"face\" format=\"ascii\">\n";
  for (int32_t f : faces) os << f << '\n';
  os << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"wetted\" format=\"ascii\">\n";
  for (int32_t f : faces) os << (wetted.empty() ? 0 : int(wetted[f])) << '\n';
  os << "</DataArray>\n</CellData>\n</Piece>\n</PolyData>\n</VTKFile>\n";
  common::write_file_atomic(path, os.str());
}

}  // namespace jetgroove::fdem
