// `jetgroove-bench`: the benchmarks without the rest of the CLI (same as `jetgroove bench`;
// handy while another module does not link). Usage: jetgroove-bench [--quick] [--filter NAME]
// [--out DIR].
#include <cstring>
#include <iostream>
#include <string>

#include "bench/bench.hpp"
#include "common/error.hpp"

int main(int argc, char** argv) {
  jetgroove::bench::BenchOptions o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--quick") {
      o.quick = true;
    } else if ((a == "--filter" || a == "--out") && i + 1 < argc) {
      (a == "--filter" ? o.filter : o.out_dir) = argv[++i];
    } else {
      std::cerr << "jetgroove-bench: unknown argument '" << a
                << "' (expected --quick, --filter NAME, --out DIR)\n";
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
