// `jetgroove bench`: fixed, committed benchmark inputs; each run writes
// bench/results/<date>-<host>.md and .json with machine, build and revision facts.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "fdem/settings.hpp"

namespace jetgroove::bench {

struct BenchOptions {
  std::vector<int> threads = {1, 2};  // thread counts to measure
  bool quick = false;                 // smaller sizes (for a smoke run)
  std::string filter;                 // run benchmarks whose name contains this
  std::string out_dir = "bench/results";
};

// One measured row; figure keys carry their unit, e.g. "tet_updates_per_s", "time_per_step_s".
struct BenchRow {
  std::string benchmark;
  std::map<std::string, std::string> params;  // e.g. {"threads", "2"}, {"tets", "100000"}
  std::map<std::string, double> figures;
};

struct Benchmark {
  std::string name;
  std::string description;
  std::vector<BenchRow> (*run)(const BenchOptions&);
};

// The closed set of benchmarks, filled in one place (bench.cpp).
const std::vector<Benchmark>& benchmarks();

// Runs the selected benchmarks and writes the .md and .json results; returns their base path.
std::string run_benchmarks(const BenchOptions& o);

// FDEM benchmarks (fdem_bench.cpp).
std::vector<BenchRow> fdem_benchmarks_step(const BenchOptions& o);
// The benchmarks' confined, fully jointed Macro granite block (10 x 10 x 10 mm, base fixed,
// 20 MPa all round): mesh size h [m] and the `fdem.time` block as a YAML flow map.
fdem::FdemSettings macro_block_settings(double h, const std::string& time_map);
std::vector<BenchRow> fdem_benchmarks_detection(const BenchOptions& o);
// The step of a granite crater run with active contact, split by kernel (fractured_bench.cpp).
std::vector<BenchRow> fdem_benchmarks_fractured(const BenchOptions& o);
// Run time against error tables (error_tables.cpp): (a) half-space, (d) safety factor.
std::vector<BenchRow> fdem_benchmarks_halfspace(const BenchOptions& o);
std::vector<BenchRow> fdem_benchmarks_safety(const BenchOptions& o);
// Table (b) (cfd_tables.cpp): cfd at s = 3 mm per mesh level (full bench only; the levels
// can be limited with JETGROOVE_BENCH_CFD_LEVELS=coarse,medium,fine).
std::vector<BenchRow> cfd_benchmarks_mesh_levels(const BenchOptions& o);

// Machine limits measured in the same run (machine_limits.cpp).
double stream_triad_bytes_per_s(int threads, bool quick);  // [B/s]
double peak_flops(int threads);                            // [flop/s], double-precision FMA
struct MachineLimits {
  double stream_bytes_per_s = 0.0;  // STREAM triad [B/s]
  double peak_flops_per_s = 0.0;    // [flop/s]
};
// Measured once per thread count and run, then reused (the roofline of every kernel row).
const MachineLimits& machine_limits(int threads, bool quick);
// Fraction of the roofline min(peak, flops / bytes x bandwidth) that `seconds` achieves [-].
double roofline_fraction(double flops, double bytes, double seconds, const MachineLimits& m);
// The 1-minute load average now (/proc/loadavg) [-].
double load_average();

}  // namespace jetgroove::bench
