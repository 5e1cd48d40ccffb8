// The stage driver without OpenFOAM: `source: import`, manifest hashes, outputs follow the inputs.
#include "cfd/cfd_stage.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cfd/profile_import.hpp"
#include "common/files.hpp"
#include "common/manifest.hpp"

namespace fs = std::filesystem;
using namespace jetgroove;

namespace {

common::NozzleSetting nozzle() { return {1e-3, 2e-3, 240e6, 20e6, 1007, 1.0e-3}; }

}  // namespace

// The stage itself always does the work (the pipeline runner decides what to skip); the
// manifest records what the runner's and a reader's provenance checks need.
TEST(CfdStage, ImportSourceRecordsItsHashAndFollowsTheInputs) {
  const fs::path dir = fs::temp_directory_path() / "jetgroove_cfd_stage";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path csv = dir / "profiles.csv";
  fs::copy_file("tests/data/cfd/import/good_mm.csv", csv);
  cfd::CfdSettings s;
  s.source = cfd::CfdSource::Import;
  s.import_file = csv;
  const fs::path stage = dir / "cfd";

  cfd::run_cfd(nozzle(), s, stage, 1);
  const fs::path h5 = stage / "pressure_profiles.h5";
  ASSERT_TRUE(fs::exists(h5));
  const auto m = common::Manifest::read(stage);
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(m->input_hashes.at("import_file"), common::sha256_file(csv));
  EXPECT_EQ(m->versions.count("git_revision"), 1u);
  EXPECT_EQ(cfd::read_profiles(h5).profiles.size(), 2u);

  std::ofstream(csv, std::ios::app) << "5,0,225\n5,1,20.1\n";  // new content: a third standoff
  cfd::run_cfd(nozzle(), s, stage, 1);
  EXPECT_EQ(cfd::read_profiles(h5).profiles.size(), 3u);
  EXPECT_EQ(common::Manifest::read(stage)->input_hashes.at("import_file"), common::sha256_file(csv));

  common::NozzleSetting other = nozzle();
  other.chamber_pressure = 200e6;  // another nozzle setting is another result
  cfd::run_cfd(other, s, stage, 1);
  EXPECT_EQ(cfd::read_profiles(h5).nozzle.chamber_pressure, 200e6);
}

TEST(CfdStage, StandoffDirectoryNames) {
  EXPECT_EQ(cfd::standoff_dir_name(3e-3), "s_3mm");
  EXPECT_EQ(cfd::standoff_dir_name(2.5e-3), "s_2.5mm");
  EXPECT_EQ(cfd::standoff_dir_name(12e-3), "s_12mm");
}
