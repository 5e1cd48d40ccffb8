// Shared by the coupling stage/regression tests and coupling_golden_tool: the synthetic
// benchmark profiles (PHYSICS.md shapes) and running the coupling stage on a case file.
#pragma once
#include <filesystem>

#include "cfd/profiles/pressure_profiles.hpp"
#include "common/config.hpp"

namespace jetgroove::coupling::testing {

// Benchmark nozzle (d 1 mm, bore 2 mm, Pc 240 MPa, Pb 20 MPa, water 1007 kg/m3) at 3 and
// 4 mm: super-Gaussian increments (k 2.4 / 2.25, flatter near the nozzle) with p0 = Cv^2 dP
// (Cv 0.97) inside the core and r_half set so that the force is 1.05 rho U^2 A (PHYSICS.md
// section 2), sampled at 160 face centres 25 um apart like a CFD target patch.
cfd::ProfileSet benchmark_profiles();

// Root declaration of a coupling-only case file: nozzle, fluid, coupling.
common::KeySpec coupling_case_schema();

// Copies `profiles_h5` to run_dir/cfd/pressure_profiles.h5 and runs the coupling stage of
// `case_yaml` (force = true) into run_dir/coupling.
void run_coupling_case(const std::filesystem::path& case_yaml,
                       const std::filesystem::path& profiles_h5,
                       const std::filesystem::path& run_dir);

}  // namespace jetgroove::coupling::testing
