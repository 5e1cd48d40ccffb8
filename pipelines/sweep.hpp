// `jetgroove sweep`: a parameter grid over a base case, run by a local worker pool or emitted
// as a Snakemake workflow; a comparison table (CSV, Markdown) and plot of the final metrics.
#pragma once
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "common/config.hpp"

namespace jetgroove::pipelines {

struct SweepParameter {
  std::string key;                  // dotted case-file key path, e.g. "fdem.granite.defect_intensity"
  std::vector<std::string> values;  // YAML values substituted verbatim
  // Keys set together with this one, value by value (same count): one grid axis, e.g. the
  // back pressure and the confinement of a hydrostatic cell. Not part of the variant name.
  std::vector<std::pair<std::string, std::vector<std::string>>> linked;
};

struct SweepVariant {
  std::string name;                                        // e.g. "di-0.2_seed-1"
  std::vector<std::pair<std::string, std::string>> values; // key -> value, one per axis
  std::vector<std::pair<std::string, std::string>> linked; // the axes' linked keys -> value
  std::filesystem::path case_file;                         // generated case.yaml
};

struct Sweep {
  std::string name;
  std::filesystem::path file, base_case;
  std::vector<SweepParameter> parameters;
  std::vector<std::string> metrics;  // crater.yaml keys to tabulate (empty = all)
  std::filesystem::path runs_dir = "runs";
  std::string last_stage;  // run the pipeline up to this stage ("" = all, with the report)
  std::vector<SweepVariant> variants;  // filled by expand_sweep
};

common::KeySpec sweep_schema();
Sweep load_sweep(const std::filesystem::path& file, const std::filesystem::path& runs_dir);
// Writes one case file per grid point under runs/<sweep>/cases/<variant>/case.yaml, each
// validated against the case schema (a bad key path or value is reported against the sweep file).
void expand_sweep(Sweep& s);
// jetgroove sweep --only: the indices (in grid order) of the variants whose names match one of
// the comma-separated shell globs in `only`, e.g. "seed-3_*feldspar*"; every variant when it is
// empty. A glob that matches no variant is a ConfigError naming it.
std::vector<size_t> select_variants(const Sweep& s, const std::string& only);
// Runs the variants `only` picks (select_variants; all when empty) with `jetgroove run` in at most `jobs` concurrent
// processes, then writes the comparison of the whole grid (write_comparison); if runs failed,
// after the table of the others, throws common::NumericsError naming how many. A SIGINT /
// SIGTERM / SIGHUP is passed on to the running runs, no further run starts, and it throws
// common::InterruptedError (no comparison).
void run_sweep_local(const Sweep& s, int jobs, const std::string& jetgroove_binary, const std::string& only = "");
// Emits DIR/Snakefile whose rules call the stage commands; `snakemake --cores N` runs it.
void emit_snakemake(const Sweep& s, const std::filesystem::path& dir, const std::string& jetgroove_binary);
// Reads each variant's crater.yaml and writes runs/<sweep>/comparison.{csv,md} and a plot.
void write_comparison(const Sweep& s);
// jetgroove sweep --status: where each variant stands, read from its run directory (no run is
// started): done (every stage up to its last complete), started (the first stage not complete,
// e.g. one rerunning after a rebuild while the later ones still hold old results; for fdem the
// simulated time and depth of crater.csv's last row and the newest checkpoint's step), or
// pending. A started run may be running or cut: the next `jetgroove sweep` resumes it. With
// `only`, just the variants it picks (select_variants).
void print_status(const Sweep& s, std::ostream& os, const std::string& only = "");

}  // namespace jetgroove::pipelines
