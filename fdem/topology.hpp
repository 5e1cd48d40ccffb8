// FDEM topology built from a conforming tet mesh: fracturable tets own their 4 nodes, every
// interior face touching the fracturable zone carries a 6-node joint, continuum tets share
// nodes; boundary faces; node -> force-slot incidence lists for gather assembly.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "fdem/mesh.hpp"

namespace jetgroove::fdem {

enum class Zone : uint8_t { Fracturable = 0, Continuum = 1 };

// Compressed lists node -> slots, each node's slots in increasing order (this fixed order
// makes the gather sum, hence the result, independent of the thread count).
struct Incidence {
  std::vector<int32_t> offset;  // [N+1] slots of node i are slot[offset[i] .. offset[i+1])
  std::vector<int32_t> slot;    // slot ids (meaning depends on the list, see Topology)
};

struct Topology {
  int32_t n_nodes = 0;
  std::vector<double> x0;            // [3N] reference coordinates, xyz per node [m]
  std::vector<int32_t> node_origin;  // [N] mesh node this FDEM node is a copy of
  std::vector<int32_t> tet_nodes;    // [4T] FDEM node ids, positive orientation
  std::vector<uint8_t> tet_zone;     // [T] Zone
  std::vector<int32_t> tet_tag;      // [T] mesh physical tag (material/grain source)
  // Joints: nodes 0-2 face A (outward from tet A, i.e. normal from A to B), nodes 3-5 the
  // coincident copies on tet B (node 3+i matches node i).
  std::vector<int32_t> joint_nodes;  // [6J]
  std::vector<int32_t> joint_tets;   // [2J] tet A, tet B
  // Boundary faces (faces of exactly one tet), nodes ordered so (x1-x0)x(x2-x0) is outward.
  std::vector<int32_t> face_nodes;   // [3F]
  std::vector<int32_t> face_tet;     // [F]
  // Gather lists. tet_inc slots s = 4 t + corner (force at f_tet[3 s]); joint_inc slots
  // s = 6 j + k (force at f_joint[3 s]); face_inc slots s = 3 f + k (force at f_face[3 s]).
  Incidence tet_inc, joint_inc, face_inc;

  int32_t tet_count() const { return static_cast<int32_t>(tet_nodes.size() / 4); }
  int32_t joint_count() const { return static_cast<int32_t>(joint_nodes.size() / 6); }
  int32_t face_count() const { return static_cast<int32_t>(face_nodes.size() / 3); }
};

// Local faces of a positively oriented tet, outward ordered; face k is opposite corner k.
constexpr int kTetFaces[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};

// tet_zone: [T] zone of each mesh tet (empty = everything fracturable).
Topology build_topology(const TetMesh& mesh, const std::vector<uint8_t>& tet_zone);

// Boundary faces whose three reference nodes lie within tol of the plane x[axis] = value.
std::vector<int32_t> faces_on_plane(const Topology& topo, int axis, double value, double tol);
// Distinct nodes of a face list, sorted.
std::vector<int32_t> nodes_of_faces(const Topology& topo, const std::vector<int32_t>& faces);

// Mean edge length of tet t in the reference configuration [m].
double tet_mean_edge(const Topology& topo, int32_t t);

}  // namespace jetgroove::fdem
