// PNG plots of the coupling stage: each profile with every shape fit, p0(s) with the decay
// law, and the width law (through common/plot.hpp).
#pragma once
#include <filesystem>
#include <map>
#include <string>

namespace jetgroove::coupling {

struct CouplingResult;
struct CouplingSettings;

// Writes plots/profile_sNNN.png, plots/decay.png, plots/width.png under out_dir; returns
// output name -> path relative to out_dir. Throws ExternalToolError if plotting fails.
std::map<std::string, std::string> write_coupling_plots(const CouplingResult& result,
                                                        const CouplingSettings& s,
                                                        const std::filesystem::path& out_dir);

}  // namespace jetgroove::coupling
