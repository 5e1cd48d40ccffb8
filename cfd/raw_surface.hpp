// Reader of OpenFOAM `surfaceFormat raw` files: "# <field>  FACE_DATA <n>", a column header
// "# x  y  z  <components>", then one row per face centre.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace jetgroove::cfd {

struct RawSurface {
  std::string field;                 // e.g. "p", "U"
  std::vector<std::string> columns;  // e.g. {"x","y","z","p"} or {"x","y","z","U_x","U_y","U_z"}
  std::vector<std::vector<double>> rows;  // one per face; x, y, z in m, values in solver units
  int column(const std::string& name) const;  // index or -1
};

// Throws IoError "<file>:<line>:<col>: ..." on a malformed file (bad header, wrong number of
// values, non-numeric or non-finite value, count disagreeing with FACE_DATA, no rows).
RawSurface read_raw_surface(const std::filesystem::path& file);

// The newest time directory below dir (by numeric name), e.g. postProcessing/targetPressure/2130.
std::filesystem::path latest_time_dir(const std::filesystem::path& dir);

// The time of an OpenFOAM time directory ("0", "300", "1.5e-3"), -1 if the entry is not one.
double time_of_dir(const std::filesystem::directory_entry& e);

}  // namespace jetgroove::cfd
