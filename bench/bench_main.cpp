// `jetgroove-bench`: the benchmarks without the rest of the CLI (same as `jetgroove bench`;
// handy while another module does not link). Usage: jetgroove-bench [--quick] [--filter NAME]
// [--out DIR] [--threads 1,2].
#include <cstring>
#include <iostream>
#include <sstream>
#include <string>

#include "bench/bench.hpp"
#include "common/error.hpp"
#include "pipelines/build_info.hpp"

// "1,2" -> {1, 2}; false unless every entry is a positive integer.
bool parse_threads(const std::string& list, std::vector<int>& out) {
  std::vector<int> t;
  std::stringstream in(list);
  for (std::string item; std::getline(in, item, ',');) {
    if (item.empty() || item.find_first_not_of("0123456789") != std::string::npos) return false;
    t.push_back(std::stoi(item));
    if (t.back() < 1) return false;
  }
  if (t.empty()) return false;
  out = t;
  return true;
}

int main(int argc, char** argv) {
  jetgroove::pipelines::register_build_info();  // the revision the binary was built from
  jetgroove::bench::BenchOptions o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::cout << "usage: jetgroove-bench [--quick] [--filter NAME] [--out DIR] [--threads 1,2]\n"
                   "Runs the benchmarks (the same as `jetgroove bench`) and writes\n"
                   "DIR/<date>-<host>.md and .json (default bench/results).\n"
                   "  --quick          smaller sizes, for a smoke run\n"
                   "  --filter NAME    only benchmarks whose name contains NAME\n"
                   "  --out DIR        results directory\n"
                   "  --threads LIST   thread counts to measure (default 1,2)\n";
      return 0;
    } else if (a == "--quick") {
      o.quick = true;
    } else if ((a == "--filter" || a == "--out") && i + 1 < argc) {
      (a == "--filter" ? o.filter : o.out_dir) = argv[++i];
    } else if (a == "--threads" && i + 1 < argc && parse_threads(argv[++i], o.threads)) {
    } else {
      std::cerr << "jetgroove-bench: unknown argument '" << a
                << "' (expected --quick, --filter NAME, --out DIR, --threads 1,2; see --help)\n";
      return 2;
    }
  }
  try {
    jetgroove::bench::run_benchmarks(o);
  } catch (const std::exception& e) {
    std::cerr << "jetgroove-bench: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
