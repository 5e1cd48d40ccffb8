// The pipeline's stages in order, filled in one place (stages.cpp): cfd -> coupling -> fdem -> report.
#pragma once
#include <string>
#include <vector>

#include "common/stage.hpp"

namespace jetgroove::pipelines {

struct Stage {
  std::string name;                                // directory name under runs/<case>/
  std::string summary;
  void (*run)(const common::StageContext&);        // nullptr: not available in this build
};

const std::vector<Stage>& stages();
const Stage& find_stage(const std::string& name);  // throws ConfigError listing valid names

}  // namespace jetgroove::pipelines
