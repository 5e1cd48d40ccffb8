// STREAM-triad bandwidth and peak double-precision FMA throughput: the roofline that kernel
// throughput is compared with.
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <map>
#include <memory>
#include <vector>

#include "bench/bench.hpp"

namespace jetgroove::bench {

double stream_triad_bytes_per_s(int threads, bool quick) {
  const std::size_t n = quick ? (std::size_t(1) << 22) : (std::size_t(1) << 25);  // 32 Mi doubles = 256 MiB
  std::unique_ptr<double[]> a(new double[n]), b(new double[n]), c(new double[n]);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (std::size_t i = 0; i < n; ++i) {  // first touch by the threads that use the pages
    a[i] = 0.0;
    b[i] = 1.0;
    c[i] = 2.0;
  }
  double best = 1e30;
  const double s = 3.0;
  for (int rep = 0; rep < 6; ++rep) {
    const auto t0 = std::chrono::steady_clock::now();
#pragma omp parallel for num_threads(threads) schedule(static)
    for (std::size_t i = 0; i < n; ++i) a[i] = b[i] + s * c[i];
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  volatile double sink = a[n / 2];
  (void)sink;
  return 3.0 * sizeof(double) * double(n) / best;  // STREAM convention: 2 reads + 1 write
}

double peak_flops(int threads) {
  constexpr int kLanes = 64;  // independent accumulators: enough to cover FMA latency x width
  const long iters = 20'000'000;
  double best = 1e30;
  std::vector<double> out(threads, 0.0);
  for (int rep = 0; rep < 3; ++rep) {
    const auto t0 = std::chrono::steady_clock::now();
#pragma omp parallel num_threads(threads)
    {
      alignas(64) double acc[kLanes];
      for (int k = 0; k < kLanes; ++k) acc[k] = 1.0 + 1e-3 * k;
      const double mul = 0.999999, add = 1e-7;
      for (long i = 0; i < iters / kLanes * 8; ++i) {
#pragma omp simd
        for (int k = 0; k < kLanes; ++k) acc[k] = acc[k] * mul + add;
      }
      double s = 0;
      for (int k = 0; k < kLanes; ++k) s += acc[k];
      out[omp_get_thread_num()] = s;
    }
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  volatile double sink = out[0];
  (void)sink;
  const double flops_per_thread = 2.0 * double(iters / kLanes * 8) * kLanes;
  return flops_per_thread * threads / best;
}

const MachineLimits& machine_limits(int threads, bool quick) {
  static std::map<int, MachineLimits> cache;
  auto it = cache.find(threads);
  if (it == cache.end())
    it = cache.emplace(threads, MachineLimits{stream_triad_bytes_per_s(threads, quick),
                                              peak_flops(threads)}).first;
  return it->second;
}

double roofline_fraction(double flops, double bytes, double seconds, const MachineLimits& m) {
  if (!(seconds > 0.0) || !(bytes > 0.0)) return 0.0;
  const double attainable = std::min(m.peak_flops_per_s, flops / bytes * m.stream_bytes_per_s);
  return flops / seconds / attainable;
}

double load_average() {
  std::ifstream in("/proc/loadavg");
  double l = 0.0;
  in >> l;
  return l;
}

}  // namespace jetgroove::bench
