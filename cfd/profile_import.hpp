// Profile files exchanged with other tools: readers (CSV with named columns and units,
// OpenFOAM raw surface, VTK XML PolyData .vtp) and the matching writers. The reader is
// chosen by the file extension from one small table (profile_formats()).
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "cfd/profiles/pressure_profiles.hpp"
#include "common/nozzle.hpp"

namespace jetgroove::cfd {

// Reads a profile file into a ProfileSet for `nozzle` (source "import:<file>"). Scalars the
// file cannot supply are NaN, provenance strings "". Every problem is an IoError
// "<file>:<line>:<col>: column 'p': expected a number, got "x"" or the like.
ProfileSet read_profile_file(const std::filesystem::path& file, const common::NozzleSetting& nozzle);

// CSV: header "standoff [m],r [m],p [Pa]"; columns r, p (absolute) or dp (p - Pb),
// optional standoff (else a "# standoff: 3 mm" comment line). Units from common/units.
ProfileSet read_profile_csv(const std::filesystem::path& file, const common::NozzleSetting& nozzle);
// OpenFOAM raw surface of kinematic gauge pressure on the plane x = standoff.
ProfileSet read_profile_raw(const std::filesystem::path& file, const common::NozzleSetting& nozzle);
// .vtp (ASCII DataArrays): one Piece per standoff, points on x = standoff, PointData "p" [Pa] absolute.
ProfileSet read_profile_vtp(const std::filesystem::path& file, const common::NozzleSetting& nozzle);

void write_profile_csv(const std::filesystem::path& file, const ProfileSet& set);
// One profile: x = standoff, y = r, z = 0, p = (p - Pb) / rho (what OpenFOAM would write).
void write_profile_raw(const std::filesystem::path& file, const Profile& profile, const common::NozzleSetting& nozzle);
void write_profile_vtp(const std::filesystem::path& file, const ProfileSet& set);

struct ProfileFormat {
  std::string extension;  // ".csv"
  std::string description;
  ProfileSet (*read)(const std::filesystem::path&, const common::NozzleSetting&);
};
const std::vector<ProfileFormat>& profile_formats();

}  // namespace jetgroove::cfd
