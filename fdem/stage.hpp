// The fdem pipeline stage: reads runs/<case>/coupling/boundary_table.h5 (when the case puts
// the jet on), runs the model of the case's `fdem:` block and writes runs/<case>/fdem/
// (.vtu/.pvd series, energy.csv, crater files, granite.yaml with fdem.granite, manifest.yaml).
#pragma once
#include "common/stage.hpp"

namespace jetgroove::fdem {

void run_stage(const common::StageContext& ctx);

}  // namespace jetgroove::fdem
