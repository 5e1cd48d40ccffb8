// Rock material library for the granite microstructure: mineral, mineral-pair, flaw
// (microcrack) and Macro property rows read from a YAML file (cases/materials/sidobre.yaml),
// validated, and converted to the joint element's JointProps.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "common/config.hpp"
#include "fdem/joints/joint_element.hpp"

namespace jetgroove::fdem {

// Strength and fracture-energy part of a property row: what a joint needs.
struct JointRow {
  double tan_phi = 0.0;           // friction coefficient tan(phi) [-]
  double cohesion = 0.0;          // c [Pa]
  double tensile_strength = 0.0;  // T [Pa]
  double g_ic = 0.0;              // mode-I fracture energy [N/m]
  double g_iic = 0.0;             // mode-II fracture energy [N/m]
};

// Elastic part of a row: what a tetrahedron needs.
struct SolidRow {
  double density = 0.0;         // rho [kg/m3]
  double youngs_modulus = 0.0;  // E [Pa]
  double poisson_ratio = 0.0;   // nu [-]
};

struct MineralRow {
  std::string name;  // e.g. "quartz"
  SolidRow solid;
  JointRow joint;       // joints inside one crystal
  JointRow microcrack;  // the same joints made flaws by the defect algorithm
};

struct PairRow {
  int a = -1, b = -1;  // mineral indices into MaterialLibrary::minerals (a <= b)
  JointRow joint;       // grain boundary between a and b
  JointRow microcrack;  // that boundary made a flaw
};

// Which row a boundary between two grains of the same mineral takes (the calibrated table has
// none): the mineral's own intra-grain row, or an explicit [m, m] entry under `pairs`.
enum class SameMineralBoundary { MineralRow, PairRow };

// One requested mineral of a composition (also the per-mineral input of the microstructure).
struct MineralShare {
  int mineral = -1;        // index into MaterialLibrary::minerals
  double fraction = 0.0;   // volume fraction [-]
  double mean_size = 0.0;  // mean equivalent-sphere grain diameter [m]
  double min_size = 0.0;   // smallest grain diameter drawn [m]
  double max_size = 0.0;   // largest grain diameter drawn [m]
};

struct MaterialLibrary {
  std::string file;  // where it was read from (for messages)
  std::string rock;
  SameMineralBoundary same_mineral = SameMineralBoundary::MineralRow;
  std::vector<MineralRow> minerals;
  std::vector<PairRow> pairs;  // every unordered pair of distinct minerals (+ [m, m] if PairRow)
  SolidRow macro_solid;
  JointRow macro_joint;
  std::vector<MineralShare> composition;  // the rock's default composition, fractions sum to 1

  // Index of a mineral by name, or -1.
  int mineral_index(const std::string& name) const;
  // Pair row for minerals a, b in either order; nullptr if none.
  const PairRow* pair(int a, int b) const;
};

// KeySpec of a material file (root map) and of a composition list (shared with the case block).
common::KeySpec material_library_schema();
common::KeySpec composition_schema(const std::string& key, const std::string& doc);

// Loads and validates a material file; throws common::ConfigError with file:line:col on a
// missing/duplicate pair, unknown mineral, non-physical value (negative, nu outside [0, 0.5),
// c <= T tan(phi)), a microcrack row stronger than its parent, or fractions not summing to 1.
MaterialLibrary load_material_library(const std::filesystem::path& file);
// The same from text (tests); file_name is used in messages.
MaterialLibrary parse_material_library(const std::string& text, const std::string& file_name);

// Converts a validated composition list (items of composition_schema) against `lib`.
std::vector<MineralShare> parse_composition(const std::vector<common::ConfigView>& items,
                                            const common::ConfigView& parent, const std::string& key,
                                            const MaterialLibrary& lib);

// JointProps of a row for joints between tetrahedra of Young's modulus `youngs_modulus` [Pa]:
// penalties p = factor * E (joint_element.hpp defaults). Validated by validate_joint_props.
JointProps to_joint_props(const JointRow& row, double youngs_modulus,
                          double normal_penalty_factor = kDefaultNormalPenaltyFactor,
                          double tangential_penalty_factor = kDefaultTangentialPenaltyFactor);

}  // namespace jetgroove::fdem
