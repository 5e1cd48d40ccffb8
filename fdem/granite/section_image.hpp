// PNG cross-sections of the microstructure coloured by mineral, grain boundaries dark: the top
// surface (the jetted face) and the vertical xz section through the jet axis. C++ samples the
// grains onto a pixel grid (CSV), fdem/granite/section_plot.py (matplotlib) draws it.
#pragma once
#include <filesystem>

#include "fdem/granite/jet_target.hpp"
#include "fdem/granite/material_library.hpp"
#include "fdem/granite/microstructure.hpp"

namespace jetgroove::fdem {

// Writes `png` and the pixel data beside it (same name, .csv). `jet` (may be null) marks the axis
// and picks the vertical section's y (the region centre otherwise). pixels: along the longer side.
// Throws common::ExternalToolError if python3/matplotlib fails, IoError if files cannot be written.
void write_section_png(const std::filesystem::path& png, const Microstructure& ms, const MaterialLibrary& lib,
                       const JetTarget* jet, int pixels = 400);

}  // namespace jetgroove::fdem
