// The `granite:` case block: schema, parsing, defaults from the material file, and located
// errors for inconsistent input.
#include "fdem/granite/granite_settings.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/error.hpp"

namespace jetgroove::fdem {
namespace {

using ::testing::HasSubstr;

common::KeySpec root() { return common::KeySpec::map("", "test case", {granite_schema()}); }

// A case file in cases/demo: material paths are relative to its folder.
GraniteSettings parse(const std::string& block) {
  const auto cfg = common::Config::parse(block, "cases/demo/case.yaml", root());
  return parse_granite(cfg.root().map("granite"), "cases/demo/case.yaml");
}

std::string error_of(const std::string& block) {
  try {
    parse(block);
  } catch (const common::ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

const std::string kBlock = R"(granite:
  material_file: ../materials/sidobre.yaml
  region: {center: [0, 0, -10 mm], size: [20 mm, 20 mm, 20 mm]}
  seed: 7
  defect_intensity: 0.3
  jet_target: {location: quartz_center}
)";

TEST(GraniteSettings, ParsesTheBlockWithTheRockComposition) {
  const GraniteSettings g = parse(kBlock);
  EXPECT_EQ(g.library.rock, "Sidobre granite");
  EXPECT_DOUBLE_EQ(g.microstructure.region.lo[2], -0.020);
  EXPECT_DOUBLE_EQ(g.microstructure.region.hi[0], 0.010);
  EXPECT_EQ(g.microstructure.seed, 7u);
  EXPECT_EQ(g.defect_seed, 7u);  // absent: the microstructure seed
  EXPECT_DOUBLE_EQ(g.defect_intensity, 0.3);
  EXPECT_EQ(g.jet.mode, JetTargetMode::QuartzCenter);
  ASSERT_EQ(g.microstructure.minerals.size(), 3u);
  EXPECT_DOUBLE_EQ(g.microstructure.minerals[0].fraction, 0.60);  // from sidobre.yaml `composition`
  EXPECT_DOUBLE_EQ(g.microstructure.fraction_tolerance, MicrostructureSpec{}.fraction_tolerance);
}

TEST(GraniteSettings, MineralsOverrideTheComposition) {
  const GraniteSettings g = parse(kBlock + R"(  defect_seed: 99
  minerals:
    - {mineral: feldspar, fraction: 0.5, mean_size: 6 mm, min_size: 3 mm, max_size: 10 mm}
    - {mineral: quartz, fraction: 0.4, mean_size: 2 mm, min_size: 1 mm, max_size: 4 mm}
    - {mineral: biotite, fraction: 0.1, mean_size: 1 mm, min_size: 0.5 mm, max_size: 2 mm}
  sampling: {spacing: 0.3 mm, max_iterations: 20}
)");
  EXPECT_EQ(g.defect_seed, 99u);
  EXPECT_DOUBLE_EQ(g.microstructure.minerals[1].fraction, 0.4);
  EXPECT_DOUBLE_EQ(g.microstructure.minerals[0].mean_size, 6e-3);
  EXPECT_DOUBLE_EQ(g.microstructure.sample_spacing, 0.3e-3);
  EXPECT_EQ(g.microstructure.max_iterations, 20);
}

TEST(GraniteSettings, LocatedErrors) {
  EXPECT_THAT(error_of(kBlock + "  minerals:\n    - {mineral: feldspar, fraction: 0.5, mean_size: 6 mm, min_size: 3 mm, "
                                "max_size: 10 mm}\n"),
              HasSubstr("cases/demo/case.yaml:8:5: granite.minerals: volume fractions must sum to 1, they sum to 0.5"));
  std::string bad = kBlock;
  bad.replace(bad.find("../materials"), 12, "../material");
  EXPECT_THAT(error_of(bad), HasSubstr("granite.material_file: material library not found"));
  bad = kBlock;
  bad.replace(bad.find("quartz_center"), 13, "explicit, x: 1 mm");
  EXPECT_THAT(error_of(bad), HasSubstr("granite.jet_target.location: location: explicit needs both x and y"));
  bad = kBlock;
  bad.replace(bad.find("quartz_center"), 13, "quartz_centre");
  EXPECT_THAT(error_of(bad), HasSubstr("did you mean \"quartz_center\""));
  bad = kBlock;
  bad.replace(bad.find("0.3"), 3, "1.3");
  EXPECT_THAT(error_of(bad), HasSubstr("granite.defect_intensity: expected a number in [0, 1]"));
  bad = kBlock;
  bad.replace(bad.find("size: [20 mm"), 12, "size: [-20 mm");
  EXPECT_THAT(error_of(bad), HasSubstr("granite.region.size: expected positive edge lengths"));
}

TEST(GraniteSettings, SchemaDocumentsEveryKey) {
  const std::string md = common::schema_markdown(root(), "granite");
  for (const char* key : {"material_file", "region", "seed", "minerals", "defect_intensity", "jet_target", "sampling"})
    EXPECT_THAT(md, HasSubstr(std::string("`") + key + "`"));
}

}  // namespace
}  // namespace jetgroove::fdem
