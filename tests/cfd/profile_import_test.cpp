// Profile import: CSV / raw / .vtp round trips, unit conversion, and precise errors for
// malformed files (tests/data/cfd/import/).
#include "cfd/profile_import.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "cfd/cfd_stage.hpp"
#include "common/error.hpp"

namespace fs = std::filesystem;
using namespace jetgroove;

namespace {

const fs::path kData = "tests/data/cfd/import";

common::NozzleSetting nozzle() { return {1e-3, 2e-3, 240e6, 20e6, 1007, 1.0e-3}; }

cfd::ProfileSet sample() {
  cfd::ProfileSet set{nozzle(), "openfoam", {}};
  for (double s : {3e-3, 4e-3}) {
    cfd::Profile pr;
    pr.standoff = s;
    for (int i = 0; i <= 40; ++i) {
      pr.r.push_back(1.3e-4 * i * (1 + 0.01 * i));  // uneven spacing, like a graded mesh
      pr.p.push_back(20e6 + 2.1e8 * std::exp(-std::log(2.0) * std::pow(pr.r.back() / (6e-4 * s / 3e-3), 2)));
    }
    set.profiles.push_back(pr);
  }
  return set;
}

fs::path tmp(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / "jetgroove_cfd_import";
  fs::create_directories(d);
  return d / name;
}

std::string error_of(const fs::path& f) {
  try {
    cfd::read_profile_file(f, nozzle());
  } catch (const common::IoError& e) {
    return e.what();
  }
  return "(no error)";
}

// Round trips through text: 17 significant digits are exact for CSV and VTP; raw stores the
// kinematic gauge (p - Pb)/rho, so p comes back within a few ulp (relative 1e-14).
void expect_same(const cfd::ProfileSet& a, const cfd::ProfileSet& b, double rel) {
  ASSERT_EQ(a.profiles.size(), b.profiles.size());
  for (std::size_t k = 0; k < a.profiles.size(); ++k) {
    const auto &x = a.profiles[k], &y = b.profiles[k];
    EXPECT_DOUBLE_EQ(x.standoff, y.standoff);
    ASSERT_EQ(x.r.size(), y.r.size());
    for (std::size_t i = 0; i < x.r.size(); ++i) {
      EXPECT_DOUBLE_EQ(x.r[i], y.r[i]);
      EXPECT_NEAR(x.p[i], y.p[i], rel * std::abs(x.p[i]));
    }
    EXPECT_NEAR(y.force, cfd::force_integral(x.r, x.p, 20e6), 1e-12 * std::abs(y.force));
  }
}

}  // namespace

TEST(ProfileImport, CsvRoundTripIsExact) {
  const auto set = sample();
  cfd::write_profile_csv(tmp("rt.csv"), set);
  expect_same(set, cfd::read_profile_file(tmp("rt.csv"), nozzle()), 0.0);
}

TEST(ProfileImport, VtpRoundTripIsExact) {
  const auto set = sample();
  cfd::write_profile_vtp(tmp("rt.vtp"), set);
  expect_same(set, cfd::read_profile_file(tmp("rt.vtp"), nozzle()), 0.0);
}

TEST(ProfileImport, RawRoundTripWithinRoundOff) {
  const auto set = sample();
  cfd::write_profile_raw(tmp("rt.raw"), set.profiles[0], nozzle());
  cfd::ProfileSet one{nozzle(), "", {set.profiles[0]}};
  expect_same(one, cfd::read_profile_file(tmp("rt.raw"), nozzle()), 1e-14);
}

TEST(ProfileImport, ImportWritesTheH5Contract) {
  const fs::path out = tmp("imported.h5");
  cfd::import_profiles(kData / "good_mm.csv", out, nozzle());
  const auto set = cfd::read_profiles(out);
  ASSERT_EQ(set.profiles.size(), 2u);
  EXPECT_DOUBLE_EQ(set.profiles[1].standoff, 4e-3);
  EXPECT_DOUBLE_EQ(set.profiles[0].r[1], 0.5e-3);
  EXPECT_DOUBLE_EQ(set.profiles[0].p[0], 230e6);
  EXPECT_TRUE(std::isnan(set.profiles[0].cd));
  EXPECT_NE(set.source.find("good_mm.csv"), std::string::npos);
}

TEST(ProfileImport, UnitsAndStandoffComment) {
  const auto set = cfd::read_profile_file(kData / "ok_bar.csv", nozzle());
  EXPECT_DOUBLE_EQ(set.profiles[0].standoff, 3e-3);
  EXPECT_DOUBLE_EQ(set.profiles[0].p[0], 2300e5);
}

struct BadFile {
  const char* file;
  std::vector<const char*> expect;  // substrings of the message
};

class MalformedImport : public ::testing::TestWithParam<BadFile> {};

TEST_P(MalformedImport, GivesPreciseError) {
  const std::string msg = error_of(kData / GetParam().file);
  for (const char* s : GetParam().expect) EXPECT_NE(msg.find(s), std::string::npos) << "missing \"" << s << "\" in: " << msg;
}

INSTANTIATE_TEST_SUITE_P(
    Files, MalformedImport,
    ::testing::Values(BadFile{"missing_column.csv", {"missing_column.csv:2:", "missing column 'p'"}},
                      BadFile{"missing_standoff.csv", {"missing_standoff.csv:1:", "no 'standoff' column"}},
                      BadFile{"unit_missing.csv", {"unit_missing.csv:2:7:", "column 'p': unit missing"}},
                      BadFile{"bad_unit.csv", {"bad_unit.csv:2:7:", "unit 'kg'", "MPa"}},
                      BadFile{"non_numeric.csv", {"non_numeric.csv:4:8:", "column 'p'", "\"abc\""}},
                      BadFile{"unsorted.csv", {"unsorted.csv:5:", "smaller than", "line 4", "strictly increasing"}},
                      BadFile{"duplicate.csv", {"duplicate.csv:5:", "duplicate", "line 4"}},
                      BadFile{"negative.csv", {"negative.csv:3:1:", "negative"}},
                      BadFile{"nan.csv", {"nan.csv:4:8:", "not finite"}},
                      BadFile{"empty.csv", {"empty.csv:", "empty file"}},
                      BadFile{"truncated.csv", {"truncated.csv:5:", "expected 2 fields, got 1", "truncated"}},
                      BadFile{"nan.raw", {"nan.raw:4:", "not finite"}},
                      BadFile{"truncated.raw", {"truncated.raw:", "declares 4 faces", "3 rows"}},
                      BadFile{"binary.vtp", {"binary.vtp:5:", "format=\"binary\"", "ascii"}},
                      BadFile{"no_such_file.csv", {"no_such_file.csv", "not found"}}));

TEST(ProfileImport, UnknownExtensionListsFormats) {
  const fs::path f = tmp("profile.txt");
  cfd::write_profile_csv(f, sample());
  const std::string msg = error_of(f);
  EXPECT_NE(msg.find(".csv"), std::string::npos) << msg;
  EXPECT_NE(msg.find(".vtp"), std::string::npos) << msg;
}
