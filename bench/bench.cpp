// Benchmark registry and the results writer (Markdown table + JSON).
#include "bench/bench.hpp"

#include <unistd.h>

#include <chrono>
#include <ctime>
#include <fstream>
#include <sstream>
#include <thread>

#include "common/files.hpp"
#include "common/log.hpp"
#include "common/manifest.hpp"

namespace jetgroove::bench {

using common::cat;

namespace {

std::vector<BenchRow> machine_bench(const BenchOptions& o) {
  std::vector<BenchRow> rows;
  for (int t : o.threads) {
    BenchRow r{"machine", {{"threads", std::to_string(t)}}, {}};
    const MachineLimits& m = machine_limits(t, o.quick);
    r.figures["stream_triad_bytes_per_s"] = m.stream_bytes_per_s;
    r.figures["peak_flops_per_s"] = m.peak_flops_per_s;
    r.figures["load_average_1min"] = load_average();
    common::log_info("bench") << "machine, " << t << " thread(s): STREAM triad "
                              << r.figures["stream_triad_bytes_per_s"] / 1e9 << " GB/s, peak "
                              << r.figures["peak_flops_per_s"] / 1e9 << " Gflop/s";
    rows.push_back(r);
  }
  return rows;
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown";
}

std::string host_name() {
  char buf[256] = {0};
  ::gethostname(buf, sizeof buf - 1);
  return buf[0] ? buf : "host";
}

std::string json_escape(const std::string& s) {
  std::string o;
  for (char c : s) o += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
  return o;
}

std::string to_json(const std::map<std::string, std::string>& facts, const std::vector<BenchRow>& rows) {
  std::ostringstream os;
  os.precision(6);
  os << "{\n  \"machine\": {";
  bool first = true;
  for (const auto& [k, v] : facts) os << (first ? "" : ",") << "\n    \"" << k << "\": \"" << json_escape(v) << "\"", first = false;
  os << "\n  },\n  \"results\": [";
  for (size_t i = 0; i < rows.size(); ++i) {
    os << (i ? "," : "") << "\n    {\"benchmark\": \"" << rows[i].benchmark << "\", \"params\": {";
    first = true;
    for (const auto& [k, v] : rows[i].params) os << (first ? "" : ", ") << "\"" << k << "\": \"" << v << "\"", first = false;
    os << "}, \"figures\": {";
    first = true;
    for (const auto& [k, v] : rows[i].figures) os << (first ? "" : ", ") << "\"" << k << "\": " << v, first = false;
    os << "}}";
  }
  os << "\n  ]\n}\n";
  return os.str();
}

std::string to_markdown(const std::map<std::string, std::string>& facts, const std::vector<BenchRow>& rows) {
  std::ostringstream os;
  os.precision(4);
  os << "# jetgroove benchmark results\n\n| fact | value |\n|---|---|\n";
  for (const auto& [k, v] : facts) os << "| " << k << " | " << v << " |\n";
  std::string current;
  for (const auto& r : rows) {
    if (r.benchmark != current) {
      current = r.benchmark;
      os << "\n## " << current << "\n\n";
    }
    os << "- ";
    for (const auto& [k, v] : r.params) os << k << "=" << v << " ";
    os << ":";
    for (const auto& [k, v] : r.figures) os << " `" << k << "` = " << v << ";";
    os << "\n";
  }
  return os.str();
}

}  // namespace

const std::vector<Benchmark>& benchmarks() {
  static const std::vector<Benchmark> b = {
      {"machine", "STREAM triad bandwidth and peak FMA throughput (the roofline)", machine_bench},
      {"fdem_intact_step", "intact-phase step of a confined, fully jointed Macro block", fdem_benchmarks_step},
      {"contact_detection", "binned contact detection: cost per detection vs element count",
       fdem_benchmarks_detection},
      {"fdem_fractured_step", "step of a granite crater run with active contact, split by kernel",
       fdem_benchmarks_fractured},
      {"fdem_halfspace_error", "table (a): half-space quadratic load, error vs element size vs time",
       fdem_benchmarks_halfspace},
      {"fdem_safety_factor", "table (d): time-step safety factor vs audit residual vs time",
       fdem_benchmarks_safety},
      {"cfd_mesh_levels", "table (b): CFD p0 and r_half at s = 3 mm vs mesh level vs time (full bench only)",
       cfd_benchmarks_mesh_levels},
  };
  return b;
}

std::string run_benchmarks(const BenchOptions& o) {
  std::map<std::string, std::string> facts = common::base_versions();
  facts["cpu_model"] = cpu_model();
  facts["cores"] = std::to_string(std::thread::hardware_concurrency());
  facts["host"] = host_name();
  facts["compiler_flags"] = JETGROOVE_CXX_FLAGS;
  std::vector<BenchRow> rows;
  for (const auto& b : benchmarks()) {
    if (!o.filter.empty() && b.name.find(o.filter) == std::string::npos) continue;
    common::log_info("bench") << "running " << b.name << ": " << b.description;
    for (auto& r : b.run(o)) rows.push_back(std::move(r));
  }
  const std::time_t now = std::time(nullptr);
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%dT%H%M", std::gmtime(&now));
  facts["date_utc"] = date;
  const std::string base = cat(o.out_dir, "/", date, "-", facts["host"], o.quick ? "-quick" : "");
  common::write_file_atomic(base + ".json", to_json(facts, rows));
  common::write_file_atomic(base + ".md", to_markdown(facts, rows));
  common::log_info("bench") << "results written to " << base << ".md and .json";
  return base;
}

}  // namespace jetgroove::bench
