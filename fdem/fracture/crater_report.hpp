// Crater output: one CSV row per observation (crater.csv, read by the report: time_s,
// max_depth_m, width_m, ...), the final crater.yaml (flat scalars plus the depth profile and
// the largest fragments), and a crater surface as a ParaView .vtp of listed faces.
#pragma once
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

#include "fdem/fracture/crater_metrics.hpp"
#include "fdem/fracture/removal_policy.hpp"
#include "fdem/fracture/wetted_surface.hpp"

namespace jetgroove::fdem {

// Everything reported at one time.
struct CraterRecord {
  double time = 0.0;  // [s]
  CraterMetrics metrics;
  FragmentSizes fragments;
  BrokenJointCounts joints;
  RemovedBooks removed;
  int32_t wetted_faces = 0;  // active wetted faces
};

std::string crater_csv_header();                  // column names, comma separated, "\n"
std::string crater_csv_row(const CraterRecord& r);  // same columns, "\n"
// crater.yaml text: SI values, keys carry their unit (max_depth_m, ...). largest: how many
// detached fragment volumes to list.
std::string crater_yaml(const CraterRecord& r, int largest = 10);
void write_crater_yaml(const std::filesystem::path& path, const CraterRecord& r);

// ASCII VTK PolyData of the listed faces of s at positions x [3N] [m], with the cell arrays
// "face" (table id) and "wetted" (0/1 from wetted, may be empty). Atomic write; IoError.
void write_faces_vtp(const std::filesystem::path& path, const SurfaceFaces& s,
                     std::span<const int32_t> faces, std::span<const double> x,
                     std::span<const uint8_t> wetted);

}  // namespace jetgroove::fdem
