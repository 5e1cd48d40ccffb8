// `jetgroove regress RUN REFERENCE [--update-golden]`: compares a run's profiles, fitted
// parameters, boundary table and pressure maps with a golden set under per-quantity
// tolerances (REFERENCE/reference.yaml), writes difference images, or rewrites the golden set.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "common/config.hpp"

namespace jetgroove::coupling {

inline constexpr const char* kRegressionSchema = "jetgroove.regression";
inline constexpr int kRegressionVersion = 1;

// A value passes when |run - golden| <= atol + rtol |golden|.
struct Tolerance {
  double atol = 0;  // [unit of the quantity]
  double rtol = 0;  // [-]
};

struct QuantityCheck {
  std::string name;            // e.g. "fit_p0", "map_t00_d00.pressure", "map_t00_d00.force"
  std::string unit;            // SI unit of the values
  Tolerance tol;
  std::size_t count = 0;       // values compared
  std::size_t failed = 0;      // values out of tolerance
  double max_abs_error = 0;    // [unit]
  double mean_abs_error = 0;   // [unit]
  double max_rel_error = 0;    // [-] |run - golden| / |golden| at its worst
  std::string worst_at;        // where the largest |error| is
  std::string problem;         // structural mismatch (missing file, shape), "" if none

  bool passed() const { return failed == 0 && problem.empty(); }
};

struct RegressReport {
  std::filesystem::path run_dir, reference_dir;
  bool updated = false;                      // --update-golden was given
  std::vector<QuantityCheck> checks;
  std::vector<std::filesystem::path> difference_files;  // .vti, one per map

  bool passed() const;
  std::string text() const;  // the table printed by `jetgroove regress`
};

// Declaration of reference.yaml (tolerances default to the values documented in
// tests/regression/README.md; `jetgroove schema` can print it).
common::KeySpec regression_schema();

// Compares RUN (runs/<case>: cfd/pressure_profiles.h5, coupling/boundary_table.h5,
// coupling/maps/*.vti) with REFERENCE/golden/ under REFERENCE/reference.yaml. Difference
// images go to RUN/regress/. With update_golden, copies the run's files into
// REFERENCE/golden/ and (re)writes reference.yaml keeping its tolerances (defaults if new);
// the report then lists what was written and passes. Throws IoError / ConfigError for
// unreadable inputs; a mismatch is not an exception but a failed report.
RegressReport regress(const std::filesystem::path& run_dir,
                      const std::filesystem::path& reference_dir, bool update_golden);

}  // namespace jetgroove::coupling
