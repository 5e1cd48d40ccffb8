// The pipeline's stages in order, filled in one place (stages.cpp): cfd -> coupling -> fdem -> report.
#pragma once
#include <string>
#include <vector>

#include "common/stage.hpp"

namespace jetgroove::pipelines {

struct Stage {
  std::string name;                          // directory name under runs/<case>/
  std::string summary;
  std::vector<std::string> blocks;           // case-file blocks whose values decide the result
  std::vector<std::string> inputs;           // upstream files, relative to runs/<case>/
  std::vector<std::string> file_keys;        // dotted keys naming further input files
  std::string output;                        // the stage's main output, relative to its directory
  bool shared_cache = false;                 // reuse results across cases (runs/.cache/<stage>/<key>/)
  void (*run)(const common::StageContext&);  // nullptr: not available in this build
  // Source modules whose code makes the result (common::code_fingerprint; "cmake" = build
  // files and flags): part of the cache key, so a change elsewhere keeps the cached result.
  std::vector<std::string> code;
};

const std::vector<Stage>& stages();
const Stage& find_stage(const std::string& name);  // throws ConfigError listing valid names

}  // namespace jetgroove::pipelines
