// The sweep's seed summary (comparison_by_seed.*): mean, sample standard deviation, min and max
// over the seeds of each metric, per point of the other axis, computed from crater.yaml files
// written by hand (values chosen so the statistics are exact in decimal).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "common/files.hpp"
#include "pipelines/sweep.hpp"

namespace fs = std::filesystem;
namespace jp = jetgroove::pipelines;

TEST(SweepSummary, SeedAxisGivesMeanStdMinMaxPerPoint) {
  const fs::path runs = fs::temp_directory_path() / "jetgroove_sweep_summary";
  fs::remove_all(runs);
  jp::Sweep s;
  s.name = "di";
  s.runs_dir = runs;
  s.metrics = {"max_depth_m"};
  s.parameters = {{"fdem.granite.defect_intensity", {"0.2", "0.3"}, {}}, {"fdem.granite.seed", {"1", "2", "3"}, {}}};
  // depth = DI x seed x 1 mm: at DI 0.2 the seeds give 0.2, 0.4, 0.6 mm (mean 0.4, std 0.2).
  for (const char* di : {"0.2", "0.3"})
    for (const char* seed : {"1", "2", "3"}) {
      jp::SweepVariant v;
      v.name = std::string("di-") + di + "_seed-" + seed;
      v.values = {{"fdem.granite.defect_intensity", di}, {"fdem.granite.seed", seed}};
      const double depth = std::stod(di) * std::stod(seed) * 1e-3;
      jetgroove::common::write_file_atomic(runs / "di" / v.name / "fdem" / "crater.yaml",
                                           "max_depth_m: " + std::to_string(depth) + "\n");
      s.variants.push_back(v);
    }
  jp::write_comparison(s);
  const std::string csv = jetgroove::common::read_file(runs / "di" / "comparison_by_seed.csv");
  EXPECT_NE(csv.find("\"0.2\",max_depth_m,0.0004,0.0002,0.0002,0.0006,3"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\"0.3\",max_depth_m,0.0006,0.0003,0.0003,0.0009,3"), std::string::npos) << csv;
  EXPECT_TRUE(fs::exists(runs / "di" / "comparison_by_seed.png"));
  fs::remove_all(runs);
}
