// Tests of the pressure_profiles.h5 contract: round trip, force integral, precise rejections.
#include "cfd/profiles/pressure_profiles.hpp"

#include <gtest/gtest.h>

#include <H5Cpp.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "common/error.hpp"
#include "common/h5.hpp"

namespace fs = std::filesystem;
using namespace jetgroove;

namespace {

cfd::ProfileSet sample_set() {
  cfd::ProfileSet set;
  set.nozzle = {1e-3, 2e-3, 240e6, 20e6, 1007, 1.0e-3};
  set.source = "openfoam";
  for (double s : {3e-3, 4e-3}) {
    cfd::Profile pr;
    pr.standoff = s;
    for (int i = 0; i <= 50; ++i) {
      const double r = 1e-4 * i;
      pr.r.push_back(r);
      pr.p.push_back(20e6 + 2e8 * std::exp(-std::log(2.0) * std::pow(r / 6e-4, 2)));
    }
    pr.mesh_level = "medium";
    pr.turbulence_model = "kOmegaSST";
    pr.openfoam_version = "1912";
    pr.cell_count = 8000;
    pr.converged = true;
    pr.force = cfd::force_integral(pr.r, pr.p, 20e6);
    pr.exit_velocity = 640;
    pr.mass_flow = 0.5;
    pr.momentum_flux = 330;
    pr.cd = 0.9;
    pr.cv = std::nan("");
    set.profiles.push_back(pr);
  }
  return set;
}

fs::path tmp_file(const std::string& name) {
  fs::path dir = fs::temp_directory_path() / "jetgroove_cfd_tests";
  fs::create_directories(dir);
  return dir / name;
}

std::string read_error(const fs::path& p) {
  try {
    cfd::read_profiles(p);
  } catch (const common::IoError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(PressureProfiles, RoundTripKeepsEveryField) {
  const auto set = sample_set();
  const fs::path f = tmp_file("roundtrip.h5");
  cfd::write_profiles(f, set);
  const auto back = cfd::read_profiles(f);
  EXPECT_EQ(back.source, set.source);
  EXPECT_EQ(back.nozzle.chamber_pressure, set.nozzle.chamber_pressure);
  EXPECT_EQ(back.nozzle.viscosity, set.nozzle.viscosity);
  ASSERT_EQ(back.profiles.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const auto &a = set.profiles[i], &b = back.profiles[i];
    EXPECT_EQ(a.r, b.r);
    EXPECT_EQ(a.p, b.p);
    EXPECT_EQ(a.standoff, b.standoff);
    EXPECT_EQ(a.force, b.force);
    EXPECT_EQ(a.mesh_level, b.mesh_level);
    EXPECT_EQ(a.cell_count, b.cell_count);
    EXPECT_EQ(a.converged, b.converged);
    EXPECT_EQ(a.momentum_flux, b.momentum_flux);
    EXPECT_TRUE(std::isnan(b.cv));
  }
}

// A quadratic cap p0 (1 - (r/a)^2) carries F = pi p0 a^2 / 2 exactly; the trapezoid rule
// on n intervals errs by O(1/n^2): with 400 intervals the relative error is below 1e-5.
TEST(PressureProfiles, ForceIntegralMatchesAnalyticQuadratic) {
  const double p0 = 2e8, a = 1e-3, pb = 2e7;
  std::vector<double> r, p;
  for (int i = 0; i <= 400; ++i) {
    r.push_back(a * i / 400.0);
    p.push_back(pb + p0 * (1 - std::pow(r.back() / a, 2)));
  }
  const double exact = M_PI * p0 * a * a / 2;
  EXPECT_NEAR(cfd::force_integral(r, p, pb) / exact, 1.0, 1e-5);
}

TEST(PressureProfiles, WriterRejectsUnsortedRadius) {
  auto set = sample_set();
  std::swap(set.profiles[1].r[3], set.profiles[1].r[4]);
  try {
    cfd::write_profiles(tmp_file("bad.h5"), set);
    FAIL() << "expected IoError";
  } catch (const common::IoError& e) {
    EXPECT_NE(std::string(e.what()).find("profile 1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("r[4]"), std::string::npos) << e.what();
  }
}

TEST(PressureProfiles, ReaderNamesMissingAttributeAndWrongSchema) {
  const fs::path f = tmp_file("tampered.h5");
  cfd::write_profiles(f, sample_set());
  {
    H5::H5File h(f.string(), H5F_ACC_RDWR);
    h.openGroup("/profiles/s_001").removeAttr("standoff");
  }
  std::string msg = read_error(f);
  EXPECT_NE(msg.find("s_001"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'standoff'"), std::string::npos) << msg;

  cfd::write_profiles(f, sample_set());
  {
    H5::H5File h(f.string(), H5F_ACC_RDWR);
    H5::Group root = h.openGroup("/");
    root.removeAttr("schema");
    common::h5::set_attr(root, "schema", std::string("jetgroove.boundary_table"));
  }
  msg = read_error(f);
  EXPECT_NE(msg.find("jetgroove.boundary_table"), std::string::npos) << msg;
}

TEST(PressureProfiles, ReaderRejectsNonHdf5File) {
  const fs::path f = tmp_file("not.h5");
  { std::ofstream(f) << "r,p\n"; }
  EXPECT_NE(read_error(f).find(f.string()), std::string::npos);
}
