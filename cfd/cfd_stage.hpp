// The cfd stage: nozzle + cfd blocks -> one OpenFOAM case per standoff (run concurrently)
// or an imported profile file -> runs/<case>/cfd/pressure_profiles.h5 + manifest.yaml.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "cfd/cfd_settings.hpp"
#include "cfd/profiles/pressure_profiles.hpp"
#include "common/config.hpp"
#include "common/nozzle.hpp"
#include "common/stage.hpp"

namespace jetgroove::cfd {

// Runs the stage for the case in ctx (reads the `nozzle`, `fluid` and `cfd` blocks). Always
// does the work: skipping unchanged inputs is the pipeline runner's input-hash cache.
void run_stage(const common::StageContext& ctx);

// The same with the settings already parsed (benchmarks, tests).
// defaults_used: dotted keys that took their defaults (recorded in the manifest).
void run_cfd(const common::NozzleSetting& nozzle, const CfdSettings& settings, const std::filesystem::path& stage_dir,
             int jobs, const std::vector<std::string>& defaults_used = {});

// `jetgroove cfd import FILE`: reads .csv / .raw / .vtp profiles into out_h5.
void import_profiles(const std::filesystem::path& in, const std::filesystem::path& out_h5,
                     const common::NozzleSetting& nozzle);

// Case directory name of a standoff: "s_3mm", "s_2.5mm".
std::string standoff_dir_name(double standoff);

// Nozzle setting as YAML text (manifest, cache key).
std::string nozzle_yaml(const common::NozzleSetting& n);

}  // namespace jetgroove::cfd
