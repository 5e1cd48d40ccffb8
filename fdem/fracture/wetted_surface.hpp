// The wetted surface: the faces the water touches. Starts from seed faces (the top), grows
// incrementally (BFS from the changes only) through broken-joint faces reachable across shared
// reference edges and through faces uncovered by removed fragments; wetted faces stay wetted.
#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace jetgroove::fdem {

// Every face water could touch, in one table: faces [0, F) are the external boundary faces
// (the solver's boundary face ids), face F + 2 j + s is side s of joint j (s = 0 on tet A,
// s = 1 on tet B). Node order is outward for the face's own tet, so traction -p n uses it.
struct SurfaceFaces {
  int32_t n_boundary = 0;        // F
  std::vector<int32_t> nodes;    // [3NF] node ids, outward ordered w.r.t. tet
  std::vector<int32_t> tet;      // [NF] the tet the face belongs to
  std::vector<int32_t> joint;    // [NF] joint id, -1 for boundary faces
  std::vector<int32_t> adj_off;  // [NF+1] face -> faces sharing an edge of the reference mesh
  std::vector<int32_t> adj;      // neighbours, increasing per face
  int32_t count() const { return static_cast<int32_t>(tet.size()); }
  int32_t joint_face(int32_t j, int s) const { return n_boundary + 2 * j + s; }
};

// face_nodes [3F] outward, face_tet [F]; joint_nodes [6J] (0-2 on tet A ordered with the
// normal from A to B, 3+i coincident with i), joint_tets [2J]; node_origin [N] reference mesh
// node of each node (edges are shared in the reference mesh; empty = node ids themselves).
SurfaceFaces build_surface_faces(std::span<const int32_t> face_nodes,
                                 std::span<const int32_t> face_tet,
                                 std::span<const int32_t> joint_nodes,
                                 std::span<const int32_t> joint_tets,
                                 std::span<const int32_t> node_origin);

class WettedSurface {
public:
  // n_tets: T; aperture_threshold: a broken joint's faces are wettable only when its opening
  // exceeds it [m] (<= 0: any broken joint).
  WettedSurface(SurfaceFaces faces, int32_t n_tets, double aperture_threshold);

  // Wets the seed faces (e.g. the top boundary faces) and what they reach.
  void seed(std::span<const int32_t> faces);
  // Incremental update from the joints that broke and the tets removed since the last call.
  // aperture: [J] current joint openings [m] (needed only with a threshold). A removed tet that
  // carried a wetted face floods its void: the faces it uncovers are wetted. Returns the number
  // of faces wetted by this call.
  int32_t update(std::span<const int32_t> newly_broken, std::span<const int32_t> newly_removed,
                 std::span<const double> aperture);

  // Finite crack filling (fdem.fracture.fill_aperture > 0): a broken joint the water reaches
  // is not wetted at once but joins the filling list; advance_filling adds to each listed
  // joint's filled fraction, and at 1 both its faces are wetted (and the water goes on from
  // them). Faces uncovered by a removal (void walls) are wetted at once as before.
  void enable_filling();
  bool filling_enabled() const { return filling_; }
  // Joints being filled, in the order the water reached them.
  const std::vector<int32_t>& filling() const { return filling_list_; }
  double filled(int32_t joint) const { return fill_[joint]; }  // filled fraction [-]
  // dfill[k] [-] is added to the filled fraction of filling()[k]; returns the faces wetted.
  int32_t advance_filling(std::span<const double> dfill, std::span<const double> aperture);

  // The whole dynamic state (checkpoints with filling on: it is not a replay of the breaks).
  struct State {
    std::vector<uint8_t> wet, broken, removed, flooded, reached;  // [NF], [J], [T], [T], [J]
    std::vector<int32_t> pending, filling;                        // faces, joints
    std::vector<double> fill;                                     // [J] filled fraction [-]
  };
  State state() const;
  // Throws common::IoError naming `where` if the sizes do not fit this surface.
  void set_state(State s, const std::string& where);

  const SurfaceFaces& faces() const { return f_; }
  const std::vector<uint8_t>& wetted() const { return wet_; }  // [NF] (ever wetted)
  bool active(int32_t face) const { return !removed_[f_.tet[face]]; }
  // Wetted faces whose tet is still present, increasing.
  void active_wetted_faces(std::vector<int32_t>& out) const;
  // [T] 1 = the tet carries an active wetted face.
  void wetted_tets(std::vector<uint8_t>& out) const;

private:
  bool eligible(int32_t face, std::span<const double> aperture) const;
  bool blocked(int32_t face) const;
  bool near_wet(int32_t face) const;
  void wet(int32_t face);
  void admit(int32_t face);  // an eligible face: wetted, or (a crack, filling on) its joint listed
  void flood(int32_t tet);
  void drain(std::span<const double> aperture);

  SurfaceFaces f_;
  double threshold_;
  std::vector<uint8_t> wet_, broken_, removed_, flooded_;  // [NF], [J], [T], [T]
  std::vector<int32_t> tet_face_off_, tet_face_;           // tet -> its faces in the table
  std::vector<int32_t> queue_, void_queue_, pending_;      // BFS frontiers, blocked faces
  int32_t wetted_now_ = 0;
  bool filling_ = false;
  std::vector<uint8_t> reached_;       // [J] 1 = listed for filling once (filling on)
  std::vector<int32_t> filling_list_;  // joints being filled
  std::vector<double> fill_;           // [J] filled fraction [-]
};

// The network the water could reach through the listed joints alone, as if they were all broken
// and nothing else (a diagnostic of the granite's flaw network: granite.yaml `flaw_network`):
// the surface grown from `seeds` as WettedSurface grows it. x0: [3N] node coordinates [m].
struct JointReach {
  int32_t joints = 0;   // listed joints whose faces the water reaches [-]
  double depth = 0.0;   // deepest vertex of those faces below the highest seed vertex [m]
};
JointReach reachable_joints(SurfaceFaces faces, int32_t n_tets, std::span<const int32_t> seeds,
                            std::span<const int32_t> joints, std::span<const double> x0);

// Opening of a joint: mean over its node pairs of the gap along face A's normal [m]; n its 6
// node ids, x [3N] [m].
double joint_aperture(const int32_t* n, const double* x);
// The same for every joint: joint_nodes [6J], x [3N] [m], aperture [J] out.
void joint_apertures(std::span<const int32_t> joint_nodes, std::span<const double> x,
                     std::span<double> aperture);

// Pressure on listed faces, 3-point rule (barycentric 2/3, 1/6, 1/6; weights 1/3). xq: [9 per
// listed face] quadrature points at x [m] (for the caller's pressure field); f: [9 per listed
// face] forces on the face's 3 nodes [N] from pressure p [3 per listed face] [Pa] as traction
// -p n on the current face.
void face_quadrature_points(const SurfaceFaces& s, std::span<const int32_t> faces,
                            std::span<const double> x, std::span<double> xq);
void face_pressure_forces(const SurfaceFaces& s, std::span<const int32_t> faces,
                          std::span<const double> x, std::span<const double> p,
                          std::span<double> f);

}  // namespace jetgroove::fdem
