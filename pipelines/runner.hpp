// `jetgroove run`: sequences the stages of one case; no physics here.
#pragma once
#include <string>

#include "pipelines/case_file.hpp"

namespace jetgroove::pipelines {

struct RunOptions {
  std::string from, to, only;   // stage names, "" = all (to: last stage run)
  bool force = false, resume = false;
  int jobs = 2;
  std::string runs_dir = "runs";
};

int run_case(const CaseFile& c, const RunOptions& o);

}  // namespace jetgroove::pipelines
