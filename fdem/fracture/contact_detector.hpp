// Contact detection between tetrahedra with a free face: a linear-cost binned search in the
// spirit of Munjiza's No Binary Search (cells of the largest box size, a dense cell grid or a
// spatial hash when the grid would be sparse, counting-sort bucketing) with a Verlet buffer,
// so detection reruns only when nodes moved.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

namespace jetgroove::fdem {

// Candidate pairs (a, b), a < b, are all pairs of participating tets whose axis-aligned
// boxes, each inflated by buffer/2 on every side, overlap (box separation <= buffer), that
// share no node and are not joined by an intact (bonded) joint; with set_groups, also not
// vertex neighbours of the same group joined by no joint (see set_groups). The list stays complete until some
// node has moved more than buffer/2 from its position at the last detection.
class ContactDetector {
public:
  // tet_nodes: [4T] node ids; n_nodes: N; joint_tets: [2J] tets A, B of each joint (may be
  // empty); buffer: Verlet buffer b [m], > 0.
  ContactDetector(std::span<const int32_t> tet_nodes, int32_t n_nodes,
                  std::span<const int32_t> joint_tets, double buffer);

  // x: [3N] current positions [m]; participant: [T] 1 = tet takes part (has a free face and
  // is not removed); joint_intact: [J] 1 = joint still unbroken (empty = all broken).
  // Detects if forced, never done, or max |x - x_last| > buffer/2. Returns true if it ran.
  bool update(std::span<const double> x, std::span<const uint8_t> participant,
              std::span<const uint8_t> joint_intact);
  // Unconditional detection (same arguments).
  void detect(std::span<const double> x, std::span<const uint8_t> participant,
              std::span<const uint8_t> joint_intact);
  // Call when the participant flags or joint states changed (a joint broke, tets removed).
  void request_detection() { forced_ = true; }
  // Excludes the pairs that share a mesh vertex and the same group label without a joint
  // between them: tets around a vertex held together by bonded joints overlap only by the
  // joints' penalty compliance, and that compression belongs to the joints (counting it in
  // contact too stiffens the rock). A pair joined by a joint follows the joint's flag.
  // tet_vertex: [4T] mesh vertex of each corner (Topology::node_origin of its node); group:
  // [T] label (-1 = none, e.g. removed), e.g. components over bonded joints. Empty = off.
  void set_groups(std::span<const int32_t> tet_vertex, std::span<const int32_t> group);

  // What the detector keeps between detections (checkpoints, fdem/crater_state.cpp): with it
  // and the same set_groups input, a restored detector detects at the same steps and finds
  // the same pairs as the uninterrupted one. Everything else is detection-time scratch.
  struct State {
    std::vector<int32_t> pairs;   // [2P] pairs() of the last detection
    std::vector<double> x_last;   // [3N] positions at the last detection [m] (empty: none yet)
    bool forced = true;           // a detection was requested
    int64_t detections = 0;
    double max_disp = 0.0, cell = 0.0;  // [m] diagnostics of the last update/detection
    bool dense = false;
  };
  State state() const;
  // Call after set_groups (which forces a detection). InternalError on inconsistent sizes.
  void restore(const State& s);

  // [2P] sorted by (a, b), a < b: deterministic and independent of the thread count.
  const std::vector<int32_t>& pairs() const { return pairs_; }
  int32_t pair_count() const { return static_cast<int32_t>(pairs_.size() / 2); }
  int64_t detection_count() const { return detections_; }
  double buffer() const { return buffer_; }
  double cell_size() const { return cell_; }  // [m] of the last detection
  bool dense_grid() const { return dense_; }  // last detection used the dense grid (else the hash)
  // Largest nodal displacement since the last detection [m] (as of the last update()).
  double max_displacement() const { return max_disp_; }

private:
  void check_sizes(std::span<const double> x, std::span<const uint8_t> participant,
                   std::span<const uint8_t> joint_intact) const;
  void build_boxes(std::span<const double> x);
  void bucket();
  void sort_into_buckets(uint32_t n_buckets);
  uint32_t bucket_index(int32_t ix, int32_t iy, int32_t iz) const;
  int32_t scan(int32_t i, std::span<const uint8_t> joint_intact, int32_t* out) const;
  bool excluded(int32_t a, int32_t b, std::span<const uint8_t> joint_intact) const;
  double displacement(std::span<const double> x) const;

  std::vector<int32_t> tet_nodes_;  // [4T] copy of the connectivity
  std::vector<int32_t> tet_vertex_, group_;  // [4T], [T] (set_groups; empty = off)
  int32_t n_nodes_ = 0, n_tets_ = 0;
  double buffer_ = 0.0;
  // tet -> joints (CSR, built once)
  std::vector<int32_t> joint_off_, joint_of_, joint_other_;
  // detection scratch, grown only at detection time
  std::vector<int32_t> part_;          // participating tet ids, increasing
  std::vector<double> box_;            // [6P] min xyz, max xyz, inflated [m]
  std::vector<int32_t> cell_xyz_;      // [3P] integer cell of the box centre
  std::vector<uint32_t> bucket_of_;    // [P]
  std::vector<int32_t> bucket_off_;    // [M+1]
  std::vector<int32_t> bucket_item_;   // [P] participant indices, increasing within a bucket
  // Copies in bucket order, so scanning a bucket reads contiguous memory.
  std::vector<double> sbox_;           // [6P]
  std::vector<int32_t> scell_;         // [3P]
  std::vector<int32_t> count_;         // [P+1] pairs found per participant, then offsets
  std::vector<int32_t> pairs_;         // [2P]
  std::vector<int32_t> bucket_of_reuse_;  // [P] partner ids before interleaving
  std::vector<double> x_last_;         // [3N] positions at the last detection [m]
  double origin_[3] = {0, 0, 0};       // [m]
  double cell_ = 0.0;                  // [m]
  uint32_t mask_ = 0;                  // hash mode: table size - 1
  bool dense_ = false;                 // dense grid of n_cell_ cells instead of the hash
  int32_t n_cell_[3] = {0, 0, 0};
  bool forced_ = true;
  int64_t detections_ = 0;
  double max_disp_ = 0.0;
};

// Participant flags [T] from the free faces: tets owning an external boundary face (face_tet
// [F]) or a face of a broken joint (joint_tets [2J], joint_intact [J]) or of a joint whose
// partner was removed; tets flagged in
// removed [T] (may be empty) never take part. Writes into participant (resized to T).
void free_face_participants(int32_t n_tets, std::span<const int32_t> face_tet,
                            std::span<const int32_t> joint_tets,
                            std::span<const uint8_t> joint_intact,
                            std::span<const uint8_t> removed, std::vector<uint8_t>& participant);

// fdem.contact.candidates: all (issue 9 point 5, to measure the free-face skip). Adds to
// participant [T] every tet whose tet_zone [T] equals zone and that is not flagged in removed
// [T] (may be empty). Candidate pairs keep their exclusions (intact joint, shared node, group).
void add_zone_participants(std::span<const uint8_t> tet_zone, uint8_t zone,
                           std::span<const uint8_t> removed, std::vector<uint8_t>& participant);

}  // namespace jetgroove::fdem
