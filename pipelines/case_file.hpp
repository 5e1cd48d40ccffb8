// The case file as a whole: its schema (every stage's block), locating and loading a case.
#pragma once
#include <filesystem>
#include <string>

#include "common/config.hpp"

namespace jetgroove::pipelines {

// Root declaration of a case file: `case`, `nozzle`, `fluid` and one block per stage.
common::KeySpec case_schema();

struct CaseFile {
  std::filesystem::path path;  // .../case.yaml
  std::string name;            // case name (directory name unless case.name is given)
  common::Config config;
};

// Accepts a case directory, a case.yaml path, or a bare name under cases/.
std::filesystem::path resolve_case_path(const std::string& arg);
// Loads and validates the whole case (schema, then each stage's own cross-field checks).
CaseFile load_case(const std::string& arg);

}  // namespace jetgroove::pipelines
