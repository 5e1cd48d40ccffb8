// Builds a Model from FdemSettings (mesh generation or reading, zones, homogeneous material or
// the granite microstructure, constraints, confinement, pressures, the jet); run_model.hpp runs it.
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "fdem/loads.hpp"
#include "fdem/model.hpp"
#include "fdem/settings.hpp"
#include "fdem/simulation.hpp"

namespace jetgroove::fdem {

// Face ids of a named bounding-box plane set ("xmin" ... "zmax") of the reference mesh.
std::vector<int32_t> named_face_set(const Topology& topo, const std::string& name);

TetMesh make_mesh(const MeshSettings& s);

// What build_model made of `fdem.granite`, for the caller's outputs (granite.yaml, manifest).
struct GraniteBuild {
  bool enabled = false;
  double jet_axis[2] = {0, 0};    // [m] realised (targeted) jet axis on the top surface
  double jet_offset[2] = {0, 0};  // [m] shift applied to the jet field: jet_axis - table axis
  std::string summary;            // YAML: fractions, grain sizes, DI by role, jet, legends
};

// The surround (tets whose centroid lies outside fdem.mesh.fracturable) and the whole model,
// for the fdem stage's manifest: what `fdem.mesh.surround` made of the mesh.
struct SurroundCounts {
  std::string kind;                // "jointed", "continuum", or "none" (no fracturable box or no joints)
  int64_t tets = 0;                // surround tets [-]
  int64_t nodes = 0;               // distinct FDEM nodes of the surround tets [-]
  int64_t joints = 0;              // joints with both tets in the surround (unbreakable) [-]
  int64_t interface_joints = 0;    // joints with one tet in the surround [-]
  int64_t model_tets = 0, model_nodes = 0, model_joints = 0;  // the whole model [-]
};
SurroundCounts count_surround(const FdemSettings& s, const Model& m);

// jet: absolute pressure field for zmax when s.loads.jet (e.g. JetLoad::pressure_batch), in
// the boundary table's frame whose axis at t = 0 is s.crater.path_origin (set by the stage).
// With s.granite_enabled the tets and joints take the microstructure's properties and the jet
// field is shifted so its axis lies on the targeted location (granite->jet_offset); the
// caller moves its crater path by the same offset (shift_crater_path).
// Granite tables: laws row 0 = Macro, row 1 + m = mineral m of the library; joint_props rows
// come in pairs, 2k sound and 2k + 1 its flaw (microcrack) variant (output.cpp reads the flaw
// flag from that parity; a homogeneous model has the single row 0).
Model build_model(const FdemSettings& s, const TetMesh& mesh, const PressureField& jet = {},
                  GraniteBuild* granite = nullptr);

// Labels derived from a Model alone (for outputs and crater statistics). Tet zone: 0 in the
// microstructure (grain >= 0), 1 Macro with joints, 2 continuum. Tet mineral: material - 1 in
// the microstructure, -1 Macro. Joint role (granite JointRole): 0 intra-grain (one grain), 1
// grain boundary (two grains, two materials), 2 same-mineral boundary, 3 interface (one Macro
// tet), 4 macro. Joint flaw: 1 if a microstructure joint uses an odd (flaw) joint_props row.
std::vector<int32_t> tet_zone_labels(const Model& m);
std::vector<int32_t> tet_mineral_labels(const Model& m);
std::vector<uint8_t> joint_role_labels(const Model& m);
std::vector<uint8_t> joint_flaw_labels(const Model& m, const std::vector<uint8_t>& roles);

// Moves the crater path origin by the granite jet offset (no-op without granite).
void shift_crater_path(FdemSettings& s, const GraniteBuild& g);
// Writes out_dir/granite.yaml (g.summary); returns its name relative to out_dir, "" if none.
std::string write_granite_yaml(const std::filesystem::path& out_dir, const GraniteBuild& g);

}  // namespace jetgroove::fdem
