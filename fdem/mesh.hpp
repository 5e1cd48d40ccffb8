// Tetrahedral meshes for fdem: generation with the gmsh C++ API (box with a refined zone, disc),
// reading .msh files, and the element quality check that rejects degenerate or inverted tets.
#pragma once
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace jetgroove::fdem {

// A conforming (node-sharing) tetrahedral mesh as read from gmsh.
struct TetMesh {
  std::vector<double> x;         // [3N] node coordinates, xyz interleaved per node [m]
  std::vector<int32_t> tets;     // [4T] node ids per tet, positive orientation
  std::vector<int32_t> tet_tag;  // [T] gmsh physical volume tag (0 if none) [-]
  int32_t node_count() const { return static_cast<int32_t>(x.size() / 3); }
  int32_t tet_count() const { return static_cast<int32_t>(tets.size() / 4); }
};

// Axis-aligned box [lo, hi] [m].
struct Box3 {
  std::array<double, 3> lo{0, 0, 0};  // [m]
  std::array<double, 3> hi{0, 0, 0};  // [m]
  bool contains(const double* p, double tol = 0.0) const;
};

// Optional finer zone around a vertical (jet) axis: size h inside the cylinder of `radius`
// about (x, y) for z in [z_lo, z_hi], growing linearly to the box sizes over `transition`.
// Makes the mesh near the axis finer without refining the whole box (radius 0 = none).
struct CylinderRefinement {
  double x = 0.0, y = 0.0;    // [m] axis
  double radius = 0.0;        // [m]
  double z_lo = 0.0, z_hi = 0.0;  // [m]
  double h = 0.0;             // [m] target edge length inside
  double transition = 0.0;    // [m]
};

// Box domain meshed with element size `h_coarse`, refined to `h_fine` inside `refined`
// (a gmsh Box field with a transition layer of `transition` [m]), and to cylinder.h inside
// `cylinder` if its radius is > 0 (the smaller size wins). A refined box with zero volume and
// no cylinder means a uniform mesh of size h_coarse.
struct BoxMeshSpec {
  Box3 domain;              // [m]
  Box3 refined;             // [m]
  double h_coarse = 0.0;    // [m] target edge length outside the refined zone
  double h_fine = 0.0;      // [m] target edge length inside it
  double transition = 0.0;  // [m] width over which the size grows from h_fine to h_coarse
  CylinderRefinement cylinder;
};

// Disc (Brazilian test): axis along z, centre at the origin, z from 0 to thickness.
// Optional finer zone at the two ends of the loaded diameter (0, +-radius): size h_contact
// within contact_zone of them in x-y, growing linearly to h over another contact_zone.
struct DiscMeshSpec {
  double radius = 0.0;     // [m]
  double thickness = 0.0;  // [m]
  double h = 0.0;          // [m] target edge length
  double h_contact = 0.0;     // [m] edge length at the loaded ends (0: uniform h)
  double contact_zone = 0.0;  // [m] radius of the refined zone about each loaded end
};

TetMesh generate_box_mesh(const BoxMeshSpec& spec);
TetMesh generate_disc_mesh(const DiscMeshSpec& spec);
// Reads the 4-node tetrahedra of a gmsh .msh file (any version gmsh reads). Throws IoError.
TetMesh read_msh(const std::filesystem::path& file);

// Reorders the tets along a Z-order (Morton) curve of their centroids, so that neighbouring
// tets, and the joints and nodes built from them, are close in memory (the gather assembly
// then reads its force slots with few cache misses).
void sort_tets_spatially(TetMesh& mesh);

// Shape quality of a tet: 6 sqrt(2) V / l_rms^3 (1 for the regular tet, 0 degenerate,
// negative if inverted) [-].
double tet_quality(const double* p0, const double* p1, const double* p2, const double* p3);

struct QualityReport {
  double min_quality = 1.0;   // [-]
  double mean_quality = 0.0;  // [-]
  int32_t worst_tet = -1;
  int32_t below_threshold = 0;  // tets with quality < threshold (inverted ones included)
  int32_t inverted = 0;
};
QualityReport mesh_quality(const TetMesh& mesh, double threshold);
// Throws common::ConfigError naming `where`, the worst tet and the counts if any tet falls
// below `threshold`; logs the report otherwise.
void check_mesh_quality(const TetMesh& mesh, double threshold, const std::string& where);

}  // namespace jetgroove::fdem
