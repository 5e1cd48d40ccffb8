// The stage driver without OpenFOAM: `source: import`, caching by input hash, --force.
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

fs::file_time_type stamp(const fs::path& p) { return fs::last_write_time(p); }

}  // namespace

TEST(CfdStage, ImportSourceIsCachedByContentHash) {
  const fs::path dir = fs::temp_directory_path() / "jetgroove_cfd_stage";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path csv = dir / "profiles.csv";
  fs::copy_file("tests/data/cfd/import/good_mm.csv", csv);
  cfd::CfdSettings s;
  s.source = cfd::CfdSource::Import;
  s.import_file = csv;
  const fs::path stage = dir / "cfd";

  cfd::run_cfd(nozzle(), s, stage, 1, false);
  const fs::path h5 = stage / "pressure_profiles.h5";
  ASSERT_TRUE(fs::exists(h5));
  const auto m = common::Manifest::read(stage);
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(m->input_hashes.at("import_file"), common::sha256_file(csv));
  const auto first = stamp(h5);

  cfd::run_cfd(nozzle(), s, stage, 1, false);  // unchanged inputs: reused, not rewritten
  EXPECT_EQ(stamp(h5), first);

  cfd::run_cfd(nozzle(), s, stage, 1, true);  // --force
  const auto forced = stamp(h5);
  EXPECT_NE(forced, first);

  std::ofstream(csv, std::ios::app) << "5,0,225\n5,1,20.1\n";  // new content: a third standoff
  cfd::run_cfd(nozzle(), s, stage, 1, false);
  EXPECT_NE(stamp(h5), forced);
  EXPECT_EQ(cfd::read_profiles(h5).profiles.size(), 3u);

  common::NozzleSetting other = nozzle();
  other.chamber_pressure = 200e6;  // another nozzle setting is another result
  const auto before = stamp(h5);
  cfd::run_cfd(other, s, stage, 1, false);
  EXPECT_NE(stamp(h5), before);
  EXPECT_EQ(cfd::read_profiles(h5).nozzle.chamber_pressure, 200e6);
}

TEST(CfdStage, StandoffDirectoryNames) {
  EXPECT_EQ(cfd::standoff_dir_name(3e-3), "s_3mm");
  EXPECT_EQ(cfd::standoff_dir_name(2.5e-3), "s_2.5mm");
  EXPECT_EQ(cfd::standoff_dir_name(12e-3), "s_12mm");
}
