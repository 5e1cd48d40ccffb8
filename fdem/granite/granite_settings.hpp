// The `granite:` block of a case file: material library, microstructure region, seed,
// composition, Defect Intensity and jet target; schema and parser.
#pragma once
#include <cstdint>
#include <filesystem>

#include "common/config.hpp"
#include "fdem/granite/jet_target.hpp"
#include "fdem/granite/material_library.hpp"
#include "fdem/granite/microstructure.hpp"

namespace jetgroove::fdem {

struct GraniteSettings {
  std::filesystem::path material_file;  // resolved path of the material library
  MaterialLibrary library;              // loaded and validated
  MicrostructureSpec microstructure;    // region [m], seed, composition, tuning numerics
  double defect_intensity = 0.0;        // DI: fraction of microstructure joints made flaws [-]
  uint64_t defect_seed = 0;             // seed of the flaw choice (default: the microstructure seed)
  JetTargetSpec jet;                    // where the jet axis goes
};

// Declaration of the block (key `granite`).
common::KeySpec granite_schema();

// Converts a validated `granite` view. A relative material_file is taken relative to the
// directory of `case_file`. Loads the library and checks the composition against it; throws
// common::ConfigError located at the offending key.
GraniteSettings parse_granite(const common::ConfigView& view, const std::filesystem::path& case_file);

}  // namespace jetgroove::fdem
