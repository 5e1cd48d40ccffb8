// boundary_table.h5: round trip, and malformed files rejected with precise messages.
#include "coupling/table/boundary_table.hpp"

#include <H5Cpp.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <limits>

#include "common/error.hpp"
#include "common/h5.hpp"
#include "coupling/table/jet_load.hpp"

namespace jetgroove::coupling {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

BoundaryTable sample_table() {
  BoundaryTable t;
  t.r = {0.0, 0.25e-3, 0.5e-3, 1e-3, 2e-3};
  t.s = {1e-3, 3e-3, 8e-3};
  for (std::size_t i = 0; i < t.s.size(); ++i)
    for (double r : t.r) t.dp.push_back(2e8 * std::exp(-r / 1e-3) / (1.0 + i));
  t.back_pressure = 20e6;
  t.nozzle_height = 3e-3;
  t.nozzle_diameter = 1e-3;
  t.tail_exponent = 1.8;
  t.time.t_start = 1e-4;
  t.time.t_stop = 0.2;
  t.time.shape = RampShape::Smoothstep;
  t.time.spike_factor = 4.0;
  t.time.spike_duration = 3e-6;
  t.path.kind = PathKind::Arc;
  t.path.centre_y = -0.075;
  t.path.radius = 0.075;
  t.path.omega = 2.094;
  t.path.phase0 = M_PI / 2;
  t.fit.shape = "quadratic_force";
  t.fit.standoff = {3e-3, 4e-3};
  t.fit.p0 = {2.1e8, 2.0e8};
  t.fit.width = {0.9e-3, 1.0e-3};
  t.fit.exponent = {2, 2};
  t.fit.p_core = 2.1e8;
  t.fit.x_c = 6.2e-3;
  t.fit.n = 2;
  t.fit.decay_defaults = true;
  t.provenance["pressure_profiles.h5"] = "abc123";
  return t;
}

class BoundaryTableFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("jetgroove_bt_" + std::to_string(::getpid()) + "_" + std::string(::testing::UnitTest::GetInstance()
                                              ->current_test_info()->name()));
    fs::create_directories(dir_);
    file_ = dir_ / "boundary_table.h5";
    write_boundary_table(file_, sample_table());
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Opens the valid file read-write, lets `edit` break it.
  void corrupt(const std::function<void(H5::H5File&)>& edit) {
    H5::H5File f(file_.string(), H5F_ACC_RDWR);
    edit(f);
  }
  std::string read_error() {
    try {
      read_boundary_table(file_);
    } catch (const common::IoError& e) {
      return e.what();
    }
    return "(no error)";
  }

  fs::path dir_, file_;
};

TEST_F(BoundaryTableFile, RoundTripKeepsEverything) {
  const BoundaryTable a = sample_table();
  const BoundaryTable b = read_boundary_table(file_);
  EXPECT_EQ(a.r, b.r);
  EXPECT_EQ(a.s, b.s);
  EXPECT_EQ(a.dp, b.dp);
  EXPECT_EQ(a.back_pressure, b.back_pressure);
  EXPECT_EQ(a.nozzle_height, b.nozzle_height);
  EXPECT_EQ(a.tail_exponent, b.tail_exponent);
  EXPECT_EQ(a.time.t_stop, b.time.t_stop);
  EXPECT_EQ(b.time.shape, RampShape::Smoothstep);
  EXPECT_EQ(a.time.spike_factor, b.time.spike_factor);
  EXPECT_EQ(b.path.kind, PathKind::Arc);
  EXPECT_EQ(a.path.phase0, b.path.phase0);
  EXPECT_EQ(a.fit.shape, b.fit.shape);
  EXPECT_EQ(a.fit.p0, b.fit.p0);
  EXPECT_TRUE(b.fit.decay_defaults);
  EXPECT_EQ(b.provenance.at("pressure_profiles.h5"), "abc123");
  const JetLoad load = JetLoad::open(file_);
  EXPECT_EQ(load.increment(0.3e-3, 2e-3), JetLoad::from_table(a).increment(0.3e-3, 2e-3));
}

TEST_F(BoundaryTableFile, InfiniteStopTimeRoundTrips) {
  BoundaryTable t = sample_table();
  t.time.t_stop = std::numeric_limits<double>::infinity();
  write_boundary_table(file_, t);
  EXPECT_TRUE(std::isinf(read_boundary_table(file_).time.t_stop));
}

TEST_F(BoundaryTableFile, RejectsWrongRank) {
  corrupt([](H5::H5File& f) {
    H5::Group g = f.openGroup("/grid");
    g.unlink("dp");
    common::h5::write_doubles(g, "dp", std::vector<double>(15, 1.0), {15});
    H5::DataSet ds = g.openDataSet("dp");
    common::h5::set_attr(ds, "units", std::string("Pa"));
  });
  EXPECT_THAT(read_error(), HasSubstr("boundary_table.h5:/grid/dp: expected a rank-2 dataset, "
                                      "got rank 1"));
}

TEST_F(BoundaryTableFile, RejectsWrongShape) {
  corrupt([](H5::H5File& f) {
    H5::Group g = f.openGroup("/grid");
    g.unlink("dp");
    common::h5::write_doubles(g, "dp", std::vector<double>(15, 1.0), {5, 3});
    H5::DataSet ds = g.openDataSet("dp");
    common::h5::set_attr(ds, "units", std::string("Pa"));
  });
  EXPECT_THAT(read_error(), HasSubstr(":/grid/dp: expected shape [3, 5]"));
}

TEST_F(BoundaryTableFile, RejectsUnsortedGrid) {
  corrupt([](H5::H5File& f) {
    H5::Group g = f.openGroup("/grid");
    g.unlink("r");
    common::h5::write_doubles(g, "r", {0.0, 0.5e-3, 0.25e-3, 1e-3, 2e-3}, {5});
    H5::DataSet ds = g.openDataSet("r");
    common::h5::set_attr(ds, "units", std::string("m"));
  });
  EXPECT_THAT(read_error(), HasSubstr(":/grid/r: expected strictly increasing values, but "
                                      "r[1] = 0.0005 >= r[2] = 0.00025"));
}

TEST_F(BoundaryTableFile, RejectsMissingUnits) {
  corrupt([](H5::H5File& f) { f.openDataSet("/grid/s").removeAttr("units"); });
  EXPECT_THAT(read_error(), HasSubstr(":/grid/s: missing attribute 'units' (expected \"m\")"));
}

TEST_F(BoundaryTableFile, RejectsWrongUnits) {
  corrupt([](H5::H5File& f) {
    H5::DataSet ds = f.openDataSet("/grid/dp");
    ds.removeAttr("units");
    common::h5::set_attr(ds, "units", std::string("MPa"));
  });
  EXPECT_THAT(read_error(),
              HasSubstr(":/grid/dp: attribute 'units' is \"MPa\", expected \"Pa\""));
}

TEST_F(BoundaryTableFile, RejectsNaN) {
  corrupt([](H5::H5File& f) {
    H5::Group g = f.openGroup("/grid");
    std::vector<double> dp = sample_table().dp;
    dp[1 * 5 + 3] = std::nan("");
    g.unlink("dp");
    common::h5::write_doubles(g, "dp", dp, {3, 5});
    H5::DataSet ds = g.openDataSet("dp");
    common::h5::set_attr(ds, "units", std::string("Pa"));
  });
  EXPECT_THAT(read_error(), HasSubstr(":/grid/dp: non-finite value nan at [s index 1, r index 3] "
                                      "(s = 0.003 m, r = 0.001 m)"));
}

TEST_F(BoundaryTableFile, RejectsWrongSchemaVersion) {
  corrupt([](H5::H5File& f) {
    f.removeAttr("schema_version");
    common::h5::set_attr(f, "schema_version", 2LL);
  });
  EXPECT_THAT(read_error(), HasSubstr("boundary_table.h5:/: schema_version 2 is not supported "
                                      "(this reader reads version 1)"));
}

TEST_F(BoundaryTableFile, RejectsWrongSchemaName) {
  corrupt([](H5::H5File& f) {
    f.removeAttr("schema");
    common::h5::set_attr(f, "schema", std::string("jetgroove.pressure_profiles"));
  });
  EXPECT_THAT(read_error(), HasSubstr(":/: attribute 'schema' is \"jetgroove.pressure_profiles\", "
                                      "expected \"jetgroove.boundary_table\""));
}

TEST_F(BoundaryTableFile, RejectsMissingGroupAndAttribute) {
  corrupt([](H5::H5File& f) { f.openGroup("/path").removeAttr("omega"); });
  EXPECT_THAT(read_error(), HasSubstr(":/path: missing attribute 'omega'"));
  write_boundary_table(file_, sample_table());
  corrupt([](H5::H5File& f) { f.unlink("/time"); });
  EXPECT_THAT(read_error(), HasSubstr(":/time: missing group"));
}

TEST_F(BoundaryTableFile, RejectsObjectOfTheWrongKind) {
  corrupt([](H5::H5File& f) {
    f.unlink("/path");
    H5::Group root = f.openGroup("/");
    common::h5::write_doubles(root, "path", {1.0, 2.0}, {2});
  });
  EXPECT_THAT(read_error(), HasSubstr(":/path: expected a group, found another kind of object"));
}

TEST_F(BoundaryTableFile, RejectsNonHdf5File) {
  fs::remove(file_);
  { std::ofstream(file_) << "not hdf5"; }
  EXPECT_THROW(read_boundary_table(file_), common::IoError);
}

TEST(BoundaryTable, WriterValidatesFirst) {
  BoundaryTable t = sample_table();
  t.s = {1e-3, 1e-3, 8e-3};
  const fs::path file = fs::temp_directory_path() / ("jetgroove_bt_invalid_" + std::to_string(::getpid()) + ".h5");
  try {
    write_boundary_table(file, t);
    FAIL() << "expected IoError";
  } catch (const common::IoError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/grid/s: expected strictly increasing values"));
  }
  EXPECT_FALSE(fs::exists(file));
}

}  // namespace
}  // namespace jetgroove::coupling
