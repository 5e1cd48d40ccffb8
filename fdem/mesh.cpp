// gmsh-based mesh generation and reading, and the tet quality check.
#include "fdem/mesh.hpp"

#include <gmsh.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <string>
#include <unordered_map>

#include "common/error.hpp"
#include "common/log.hpp"

namespace jetgroove::fdem {

using common::cat;

bool Box3::contains(const double* p, double tol) const {
  for (int d = 0; d < 3; ++d)
    if (p[d] < lo[d] - tol || p[d] > hi[d] + tol) return false;
  return true;
}

namespace {

// gmsh holds global state: one session at a time, always finalized.
std::mutex& gmsh_mutex() {
  static std::mutex m;
  return m;
}

// gmsh's General.NumThreads calls omp_set_num_threads: restore the caller's setting after.
class GmshSession {
public:
  GmshSession() : omp_threads_(omp_get_max_threads()) {
    gmsh::initialize(0, nullptr, false);
    gmsh::option::setNumber("General.Terminal", 0);
    gmsh::option::setNumber("General.Verbosity", 1);
    gmsh::option::setNumber("General.NumThreads", 1);  // reproducible meshes
  }
  ~GmshSession() {
    gmsh::finalize();
    omp_set_num_threads(omp_threads_);
  }
  GmshSession(const GmshSession&) = delete;
  GmshSession& operator=(const GmshSession&) = delete;

private:
  int omp_threads_;
};

// Extracts the tets of the current gmsh model (renumbered nodes 0..N-1, orientation fixed
// to positive volume only if gmsh gave them all negative, which it never should).
TetMesh extract_tets() {
  std::vector<std::size_t> node_tags;
  std::vector<double> coord, param;
  gmsh::model::mesh::getNodes(node_tags, coord, param, -1, -1, false, false);
  std::unordered_map<std::size_t, int32_t> index;
  index.reserve(node_tags.size());
  TetMesh m;
  m.x = coord;
  for (std::size_t i = 0; i < node_tags.size(); ++i) index[node_tags[i]] = static_cast<int32_t>(i);

  std::vector<std::pair<int, int>> vols;
  gmsh::model::getEntities(vols, 3);
  // physical tag of each volume entity
  std::unordered_map<int, int> phys_of;
  std::vector<std::pair<int, int>> groups;
  gmsh::model::getPhysicalGroups(groups, 3);
  for (auto& g : groups) {
    std::vector<int> ents;
    gmsh::model::getEntitiesForPhysicalGroup(3, g.second, ents);
    for (int e : ents) phys_of[e] = g.second;
  }
  for (auto& v : vols) {
    std::vector<std::size_t> etags, enodes;
    gmsh::model::mesh::getElementsByType(4, etags, enodes, v.second);
    const int tag = phys_of.count(v.second) ? phys_of[v.second] : 0;
    for (std::size_t k = 0; k < enodes.size(); ++k) m.tets.push_back(index.at(enodes[k]));
    m.tet_tag.insert(m.tet_tag.end(), etags.size(), tag);
  }
  return m;
}

void set_mesh_options() {
  gmsh::option::setNumber("Mesh.Algorithm3D", 1);  // Delaunay
  gmsh::option::setNumber("Mesh.Optimize", 1);
  gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 0);
  gmsh::option::setNumber("Mesh.MeshSizeFromPoints", 0);
  gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 0);
}

void require_positive(double v, const char* what) {
  if (!(v > 0.0) || !std::isfinite(v))
    throw common::ConfigError(cat("fdem mesh: ", what, " must be a positive length [m], got ", v));
}

int add_box_field(const BoxMeshSpec& s) {
  require_positive(s.h_fine, "h_fine");
  const int f = gmsh::model::mesh::field::add("Box");
  gmsh::model::mesh::field::setNumber(f, "VIn", s.h_fine);
  gmsh::model::mesh::field::setNumber(f, "VOut", s.h_coarse);
  const char* keys[6] = {"XMin", "YMin", "ZMin", "XMax", "YMax", "ZMax"};
  for (int k = 0; k < 3; ++k) {
    gmsh::model::mesh::field::setNumber(f, keys[k], s.refined.lo[k]);
    gmsh::model::mesh::field::setNumber(f, keys[k + 3], s.refined.hi[k]);
  }
  gmsh::model::mesh::field::setNumber(f, "Thickness", s.transition);
  return f;
}

// Size h inside the cylinder, growing linearly with the distance d outside it (the larger of
// the radial and axial excesses) up to h_coarse at d = transition: a MathEval field, because
// gmsh's Cylinder field has no transition layer.
int add_cylinder_field(const BoxMeshSpec& s) {
  const CylinderRefinement& c = s.cylinder;
  require_positive(c.h, "cylinder h");
  require_positive(c.transition, "cylinder transition");
  require_positive(c.z_hi - c.z_lo, "cylinder height");
  const std::string d =
      cat("Max(Max(Sqrt((x-(", c.x, "))^2+(y-(", c.y, "))^2)-", c.radius, ",0),Max(Max((", c.z_lo,
          ")-z,z-(", c.z_hi, ")),0))");
  const std::string size =
      cat("Min(", s.h_coarse, ",", c.h, "+(", s.h_coarse - c.h, ")*", d, "/", c.transition, ")");
  const int f = gmsh::model::mesh::field::add("MathEval");
  gmsh::model::mesh::field::setString(f, "F", size);
  return f;
}

// Disc refined at the loaded ends (DiscMeshSpec): a MathEval field of the x-y distance d to
// the nearer end, h_contact up to d = zone, then linear to h at d = 2 zone.
void add_disc_contact_field(const DiscMeshSpec& s) {
  require_positive(s.contact_zone, "disc contact_zone");
  const std::string d = cat("Min(Sqrt(x^2+(y-", s.radius, ")^2),Sqrt(x^2+(y+", s.radius, ")^2))");
  const std::string size = cat("Min(", s.h, ",", s.h_contact, "+(", s.h - s.h_contact, ")*Max(", d, "-",
                               s.contact_zone, ",0)/", s.contact_zone, ")");
  const int f = gmsh::model::mesh::field::add("MathEval");
  gmsh::model::mesh::field::setString(f, "F", size);
  gmsh::model::mesh::field::setAsBackgroundMesh(f);
}

}  // namespace

TetMesh generate_box_mesh(const BoxMeshSpec& s) {
  require_positive(s.h_coarse, "h_coarse");
  const auto& d = s.domain;
  for (int k = 0; k < 3; ++k) require_positive(d.hi[k] - d.lo[k], "domain extent");
  std::lock_guard<std::mutex> lock(gmsh_mutex());
  GmshSession session;
  gmsh::model::add("box");
  gmsh::model::occ::addBox(d.lo[0], d.lo[1], d.lo[2], d.hi[0] - d.lo[0], d.hi[1] - d.lo[1],
                           d.hi[2] - d.lo[2]);
  gmsh::model::occ::synchronize();
  set_mesh_options();
  const auto& r = s.refined;
  const bool refine = r.hi[0] > r.lo[0] && r.hi[1] > r.lo[1] && r.hi[2] > r.lo[2];
  const bool cylinder = s.cylinder.radius > 0.0;
  if (refine || cylinder) {
    std::vector<double> fields;
    if (refine) fields.push_back(add_box_field(s));
    if (cylinder) fields.push_back(add_cylinder_field(s));
    int f = static_cast<int>(fields[0]);
    if (fields.size() > 1) {
      f = gmsh::model::mesh::field::add("Min");
      gmsh::model::mesh::field::setNumbers(f, "FieldsList", fields);
    }
    gmsh::model::mesh::field::setAsBackgroundMesh(f);
  } else {
    gmsh::option::setNumber("Mesh.MeshSizeMin", s.h_coarse);
    gmsh::option::setNumber("Mesh.MeshSizeMax", s.h_coarse);
  }
  gmsh::model::mesh::generate(3);
  TetMesh m = extract_tets();
  common::log_info("fdem") << "gmsh box mesh: " << m.node_count() << " nodes, " << m.tet_count()
                           << " tets";
  return m;
}

TetMesh generate_disc_mesh(const DiscMeshSpec& s) {
  require_positive(s.radius, "disc radius");
  require_positive(s.thickness, "disc thickness");
  require_positive(s.h, "disc element size");
  std::lock_guard<std::mutex> lock(gmsh_mutex());
  GmshSession session;
  gmsh::model::add("disc");
  gmsh::model::occ::addCylinder(0, 0, 0, 0, 0, s.thickness, s.radius);
  gmsh::model::occ::synchronize();
  set_mesh_options();
  if (s.h_contact > 0.0 && s.h_contact < s.h) {
    add_disc_contact_field(s);
  } else {
    gmsh::option::setNumber("Mesh.MeshSizeMin", s.h);
    gmsh::option::setNumber("Mesh.MeshSizeMax", s.h);
  }
  gmsh::model::mesh::generate(3);
  TetMesh m = extract_tets();
  common::log_info("fdem") << "gmsh disc mesh: " << m.node_count() << " nodes, "
                           << m.tet_count() << " tets";
  return m;
}

TetMesh read_msh(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file))
    throw common::IoError(cat(file.string(), ": mesh file not found"));
  std::lock_guard<std::mutex> lock(gmsh_mutex());
  GmshSession session;
  try {
    gmsh::open(file.string());
  } catch (const std::exception& e) {
    throw common::IoError(cat(file.string(), ": gmsh cannot read it: ", e.what()));
  } catch (const std::string& why) {  // gmsh 4.8 throws its error message as a std::string
    throw common::IoError(cat(file.string(), ": gmsh cannot read it: ", why));
  } catch (...) {
    throw common::IoError(cat(file.string(), ": gmsh cannot read it"));
  }
  TetMesh m = extract_tets();
  if (m.tet_count() == 0)
    throw common::IoError(cat(file.string(), ": no 4-node tetrahedra (gmsh type 4) found"));
  return m;
}

namespace {

// Interleaves the low 21 bits of x, y, z into a 63-bit Morton code.
uint64_t spread3(uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}

}  // namespace

void sort_tets_spatially(TetMesh& m) {
  const int32_t nt = m.tet_count();
  if (nt == 0) return;
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (int32_t i = 0; i < m.node_count(); ++i)
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], m.x[3 * i + k]);
      hi[k] = std::max(hi[k], m.x[3 * i + k]);
    }
  std::vector<std::pair<uint64_t, int32_t>> key(nt);
  for (int32_t t = 0; t < nt; ++t) {
    uint64_t code = 0;
    for (int k = 0; k < 3; ++k) {
      double c = 0.0;
      for (int a = 0; a < 4; ++a) c += 0.25 * m.x[3 * m.tets[4 * t + a] + k];
      const double u = hi[k] > lo[k] ? (c - lo[k]) / (hi[k] - lo[k]) : 0.0;
      code |= spread3(static_cast<uint64_t>(u * 2097151.0)) << k;
    }
    key[t] = {code, t};
  }
  std::sort(key.begin(), key.end());
  std::vector<int32_t> tets(m.tets.size()), tag(m.tet_tag.size());
  for (int32_t t = 0; t < nt; ++t) {
    for (int a = 0; a < 4; ++a) tets[4 * t + a] = m.tets[4 * key[t].second + a];
    if (!tag.empty()) tag[t] = m.tet_tag[key[t].second];
  }
  m.tets.swap(tets);
  m.tet_tag.swap(tag);
}

double tet_quality(const double* p0, const double* p1, const double* p2, const double* p3) {
  double e[3][3];
  for (int k = 0; k < 3; ++k) {
    e[0][k] = p1[k] - p0[k];
    e[1][k] = p2[k] - p0[k];
    e[2][k] = p3[k] - p0[k];
  }
  const double vol = (e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
                      e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
                      e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0])) /
                     6.0;
  const double* p[4] = {p0, p1, p2, p3};
  double l2 = 0.0;
  for (int a = 0; a < 4; ++a)
    for (int b = a + 1; b < 4; ++b)
      for (int k = 0; k < 3; ++k) l2 += (p[a][k] - p[b][k]) * (p[a][k] - p[b][k]);
  const double lrms = std::sqrt(l2 / 6.0);
  if (lrms <= 0.0) return 0.0;
  return 6.0 * std::sqrt(2.0) * vol / (lrms * lrms * lrms);
}

QualityReport mesh_quality(const TetMesh& m, double threshold) {
  QualityReport r;
  double sum = 0.0;
  for (int32_t t = 0; t < m.tet_count(); ++t) {
    const int32_t* n = &m.tets[4 * t];
    const double q = tet_quality(&m.x[3 * n[0]], &m.x[3 * n[1]], &m.x[3 * n[2]], &m.x[3 * n[3]]);
    sum += q;
    if (q < r.min_quality || r.worst_tet < 0) {
      r.min_quality = q;
      r.worst_tet = t;
    }
    if (q < threshold) ++r.below_threshold;
    if (q <= 0.0) ++r.inverted;
  }
  r.mean_quality = m.tet_count() > 0 ? sum / m.tet_count() : 0.0;
  return r;
}

void check_mesh_quality(const TetMesh& m, double threshold, const std::string& where) {
  const QualityReport r = mesh_quality(m, threshold);
  if (r.below_threshold > 0) {
    const int32_t* n = &m.tets[4 * r.worst_tet];
    throw common::ConfigError(
        cat(where, ": ", r.below_threshold, " of ", m.tet_count(),
            " tetrahedra have quality below the threshold ", threshold, " (", r.inverted,
            " inverted or degenerate); worst is tet ", r.worst_tet, " with quality ",
            r.min_quality, " at (", m.x[3 * n[0]], ", ", m.x[3 * n[0] + 1], ", ",
            m.x[3 * n[0] + 2], ") m; remesh or lower fdem.mesh.min_quality"));
  }
  common::log_info("fdem") << where << ": mesh quality min " << r.min_quality << ", mean "
                           << r.mean_quality << " over " << m.tet_count() << " tets";
}

}  // namespace jetgroove::fdem
