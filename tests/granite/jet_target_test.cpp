// Jet targeting (issue 7, point 6): for each location option the axis lands on the requested
// mineral of the top surface (for the boundary: biotite on one side, quartz on the other).
#include "fdem/granite/jet_target.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "common/error.hpp"

namespace jetgroove::fdem {
namespace {

class JetTargetTest : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    lib_ = std::make_unique<MaterialLibrary>(load_material_library("cases/materials/sidobre.yaml"));
    MicrostructureSpec spec;
    spec.region.lo = {-0.006, -0.006, -0.012};
    spec.region.hi = {0.006, 0.006, 0.0};
    spec.seed = 21;
    spec.minerals = lib_->composition;
    ms_ = std::make_unique<Microstructure>(generate_microstructure(spec));
  }
  static void TearDownTestSuite() {
    ms_.reset();
    lib_.reset();
  }
  // Mineral at (x, y) just below the top surface z = 0.
  static int mineral_at(double x, double y) {
    const double p[3] = {x, y, -1e-9};
    return ms_->grain_mineral[ms_->locate(p)];
  }
  static std::unique_ptr<MaterialLibrary> lib_;
  static std::unique_ptr<Microstructure> ms_;
};
std::unique_ptr<MaterialLibrary> JetTargetTest::lib_;
std::unique_ptr<Microstructure> JetTargetTest::ms_;

TEST_F(JetTargetTest, FeldsparAndQuartzCentres) {
  for (const auto& [mode, name] : {std::pair{JetTargetMode::FeldsparCenter, "feldspar"},
                                   std::pair{JetTargetMode::QuartzCenter, "quartz"}}) {
    JetTargetSpec spec;
    spec.mode = mode;
    const JetTarget t = place_jet(*ms_, *lib_, spec);
    EXPECT_EQ(mineral_at(t.x, t.y), lib_->mineral_index(name)) << name;
    const double p[3] = {t.x, t.y, -1e-9};
    EXPECT_EQ(ms_->locate(p), t.grain) << name;
    // Within the search disc (a quarter of the 12 mm side) around the centre.
    EXPECT_LE(std::hypot(t.x, t.y), 3e-3) << name;
    // The section is a real crystal, not a sliver: at least a (0.3 mm)^2 patch.
    EXPECT_GT(t.section_area, 0.09e-6) << name;
    // The centre of the section is well inside: a 4 x 50 um cross around it is the same mineral.
    for (const auto& d : {std::pair{5e-5, 0.0}, std::pair{-5e-5, 0.0}, std::pair{0.0, 5e-5}, std::pair{0.0, -5e-5}})
      EXPECT_EQ(mineral_at(t.x + d.first, t.y + d.second), lib_->mineral_index(name)) << name;
  }
}

TEST_F(JetTargetTest, BiotiteQuartzBoundary) {
  JetTargetSpec spec;
  spec.mode = JetTargetMode::BiotiteQuartzBoundary;
  const JetTarget t = place_jet(*ms_, *lib_, spec);
  ASSERT_GE(t.grain, 0);
  ASSERT_GE(t.other_grain, 0);
  EXPECT_EQ(ms_->grain_mineral[t.grain], lib_->mineral_index("biotite"));
  EXPECT_EQ(ms_->grain_mineral[t.other_grain], lib_->mineral_index("quartz"));
  // Both minerals within 2 um of the axis: it sits on their boundary.
  bool biotite = false, quartz = false;
  for (int k = 0; k < 64; ++k) {
    const double a = 2.0 * M_PI * k / 64;
    const int m = mineral_at(t.x + 2e-6 * std::cos(a), t.y + 2e-6 * std::sin(a));
    biotite |= m == lib_->mineral_index("biotite");
    quartz |= m == lib_->mineral_index("quartz");
  }
  EXPECT_TRUE(biotite);
  EXPECT_TRUE(quartz);
}

TEST_F(JetTargetTest, SearchDiscWidensUntilItFindsTheMineral) {
  // A 10 um disc holds at most one grain: the search widens until the requested mineral appears.
  for (const auto& [mode, name] : {std::pair{JetTargetMode::FeldsparCenter, "feldspar"},
                                   std::pair{JetTargetMode::QuartzCenter, "quartz"},
                                   std::pair{JetTargetMode::BiotiteQuartzBoundary, "biotite"}}) {
    JetTargetSpec spec;
    spec.mode = mode;
    spec.search_radius = 1e-5;
    spec.resolution = 2e-6;
    const JetTarget t = place_jet(*ms_, *lib_, spec);
    ASSERT_GE(t.grain, 0) << name;
    EXPECT_EQ(ms_->grain_mineral[t.grain], lib_->mineral_index(name)) << name;
    EXPECT_TRUE(std::abs(t.x) <= 6e-3 && std::abs(t.y) <= 6e-3) << name << ": on the top face";
  }
}

// boundary_distance against a brute-force reference: the nearest sample in another grain of a
// square grid (spacing 4 um) over a disc 1.5 times wider. The rings step by the target's
// resolution (5 um), so the two agree to one step plus half a grid diagonal.
TEST_F(JetTargetTest, BoundaryDistanceIsTheNearestOtherGrainOnTheSurface) {
  for (const JetTargetMode mode : {JetTargetMode::FeldsparCenter, JetTargetMode::QuartzCenter}) {
    JetTargetSpec spec;
    spec.mode = mode;
    spec.resolution = 5e-6;
    const JetTarget t = place_jet(*ms_, *lib_, spec);
    ASSERT_GT(t.boundary_distance, 0.0) << jet_target_mode_name(mode);
    const double grid = 4e-6, reach = 1.5 * t.boundary_distance;
    double nearest = 1e300;
    for (double dx = -reach; dx <= reach; dx += grid)
      for (double dy = -reach; dy <= reach; dy += grid) {
        const double p[3] = {t.x + dx, t.y + dy, -1e-9};
        if (std::abs(p[0]) < 6e-3 && std::abs(p[1]) < 6e-3 && ms_->locate(p) != t.grain)
          nearest = std::min(nearest, std::hypot(dx, dy));
      }
    EXPECT_NEAR(t.boundary_distance, nearest, spec.resolution + 0.71 * grid) << jet_target_mode_name(mode);
  }
  // On the biotite-quartz boundary the other grain is at the first ring.
  JetTargetSpec spec;
  spec.mode = JetTargetMode::BiotiteQuartzBoundary;
  spec.resolution = 5e-6;
  EXPECT_LE(place_jet(*ms_, *lib_, spec).boundary_distance, 5e-6);
}

TEST_F(JetTargetTest, ExplicitAxis) {
  JetTargetSpec spec;
  spec.mode = JetTargetMode::Explicit;
  spec.x = 1.25e-3;
  spec.y = -0.5e-3;
  const JetTarget t = place_jet(*ms_, *lib_, spec);
  EXPECT_EQ(t.x, 1.25e-3);
  EXPECT_EQ(t.y, -0.5e-3);
  const double p[3] = {t.x, t.y, -1e-9};
  EXPECT_EQ(t.grain, ms_->locate(p));
}

TEST_F(JetTargetTest, MissingMineralIsAConfigError) {
  MaterialLibrary renamed = *lib_;
  renamed.minerals[renamed.mineral_index("biotite")].name = "mica";
  JetTargetSpec spec;
  spec.mode = JetTargetMode::BiotiteQuartzBoundary;
  EXPECT_THROW(place_jet(*ms_, renamed, spec), common::ConfigError);
}

}  // namespace
}  // namespace jetgroove::fdem
