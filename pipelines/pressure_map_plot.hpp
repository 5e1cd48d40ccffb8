// Report figure: the boundary table's jet increment dp(r, s) as a colour map (matplotlib).
#pragma once
#include <filesystem>

namespace jetgroove::pipelines {

// Reads table_h5 (boundary_table.h5) and writes png atomically: r up to 3 nozzle diameters
// (where the jet is), every s row. Throws IoError (table) or ExternalToolError (python).
void plot_pressure_map(const std::filesystem::path& table_h5, const std::filesystem::path& png);

}  // namespace jetgroove::pipelines
