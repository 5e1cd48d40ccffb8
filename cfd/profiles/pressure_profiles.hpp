// Contract of pressure_profiles.h5 (cfd -> coupling): the in-memory profile set, its atomic
// writer and validating reader (docs/formats.md, schema jetgroove.pressure_profiles v1).
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "common/nozzle.hpp"

namespace jetgroove::cfd {

inline constexpr const char* kProfilesSchema = "jetgroove.pressure_profiles";
inline constexpr int kProfilesSchemaVersion = 1;

// One target-wall pressure profile at one standoff. Scalars that a source cannot supply
// (imported profiles) are NaN; provenance strings are "" then.
struct Profile {
  double standoff = 0;        // [m] nozzle exit to target distance
  std::vector<double> r;      // [m] radius from the jet axis, strictly increasing, >= 0
  std::vector<double> p;      // [Pa] absolute wall pressure at r
  std::string mesh_level;     // "coarse" | "medium" | "fine" | "" (imported)
  std::string turbulence_model;
  std::string openfoam_version;
  long long cell_count = 0;   // cells of the CFD mesh (0 if imported)
  bool converged = false;     // residual targets met (false if imported / unknown)
  double force = 0;           // [N] integral of (p - Pb) 2 pi r dr (force_integral)
  double exit_velocity = 0;   // [m/s] area-averaged velocity at the nozzle exit
  double mass_flow = 0;       // [kg/s] through the nozzle (full 2 pi)
  double momentum_flux = 0;   // [N] of the jet at the nozzle exit (full 2 pi)
  double cd = 0;              // [-] discharge coefficient mass_flow / (rho A v_ideal)
  double cv = 0;              // [-] velocity coefficient sqrt(mom / mdot) / v_ideal
};

struct ProfileSet {
  common::NozzleSetting nozzle;   // the setting the profiles belong to
  std::string source;             // "openfoam" or "import:<file>"
  std::vector<Profile> profiles;  // strictly increasing standoff
};

// Writes the file atomically (temporary + rename); validates first, throws IoError.
void write_profiles(const std::filesystem::path& path, const ProfileSet& set);

// Reads and validates (schema, version, attributes, r sorted and >= 0, finite p, increasing
// standoffs); every failure is an IoError naming the file and the HDF5 object.
ProfileSet read_profiles(const std::filesystem::path& path);

// Trapezoidal integral of (p - pb) 2 pi r dr over the profile [N]; r in m, p and pb in Pa.
double force_integral(const std::vector<double>& r, const std::vector<double>& p, double pb);

// Checks the in-memory invariants above; returns "" or a message naming the first problem
// ("profile 2 (standoff 0.004 m): r[5] = ... not greater than r[4] = ...").
std::string validate_profiles(const ProfileSet& set);

}  // namespace jetgroove::cfd
