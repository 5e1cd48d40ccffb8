// The fdem pipeline stage: reads runs/<case>/coupling/boundary_table.h5 (when the case puts
// the jet on), runs the model of the case's `fdem:` block and writes runs/<case>/fdem/
// (.vtu/.pvd series, energy.csv, crater files, granite.yaml with fdem.granite, manifest.yaml).
#pragma once
#include <string>

#include "common/config.hpp"
#include "common/stage.hpp"

namespace jetgroove::fdem {

void run_stage(const common::StageContext& ctx);

// Builds the model of a case's `fdem:` block (mesh, zones, microstructure, flaws; without the
// jet, which needs the coupling stage's table) and describes it as YAML: the counts, and with
// fdem.granite the microstructure summary of granite.yaml (`jetgroove check CASE --model`).
std::string describe_model(const common::ConfigView& fdem);

}  // namespace jetgroove::fdem
