// What the runner hands a stage: the validated case, where its outputs go, run options.
#pragma once
#include <filesystem>
#include <string>

#include "common/config.hpp"

namespace jetgroove::common {

struct StageContext {
  std::string case_name;              // e.g. "demo"
  std::filesystem::path case_file;    // cases/demo/case.yaml
  std::filesystem::path run_dir;      // runs/demo (stage dirs live below it)
  const Config* config = nullptr;     // the whole validated case
  int jobs = 1;                       // concurrent workers for the stage (--jobs)
  bool force = false;                 // rerun even if the cache says up to date (--force)
  bool resume = false;                // continue from the last checkpoint (--resume)

  std::filesystem::path stage_dir(const std::string& stage) const { return run_dir / stage; }
  // File paths in a case file are relative to the case file's directory.
  std::filesystem::path input_path(const std::string& value) const {
    const std::filesystem::path p(value);
    return p.is_absolute() ? p : case_file.parent_path() / p;
  }
};

}  // namespace jetgroove::common
