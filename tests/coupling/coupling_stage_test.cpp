// The coupling stage on the benchmark profiles (3 and 4 mm): force conservation of the
// force-matched quadratic and of the table, RMS per shape, outputs, manifest and caching.
#include "coupling/coupling_stage.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/plot.hpp"
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "common/error.hpp"
#include "common/files.hpp"
#include "common/manifest.hpp"
#include "coupling/table/jet_load.hpp"
#include "coupling_fixture.hpp"

namespace jetgroove::coupling {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const fs::path kProfiles = "tests/data/coupling/benchmark_profiles.h5";
const fs::path kCase = "tests/regression/benchmark_nozzle/case.yaml";
const fs::path kOpenFoamProfiles = "tests/regression/benchmark_nozzle/input/pressure_profiles.h5";

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("jetgroove_stage_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  return d;
}

CouplingSettings benchmark_settings(const std::string& shape) {
  CouplingSettings s;
  s.standoff = 3e-3;
  s.shape = shape;
  s.x_c_default = 6.2e-3;
  s.maps.times = {1e-3};
  s.maps.depths = {0.0};
  return s;
}

// Acceptance 2: the force-matched quadratic keeps the force integral of each benchmark
// profile to 1 % (analytic force of the fit vs trapezoid of the data), and so does the
// sampled boundary table at the fitted standoffs (trapezoid over 4000 r panels of the
// bilinear table). The RMS misfit of every shape is reported (printed and in fits.csv).
// Run on the OpenFOAM profiles at 3 and 4 mm (golden input) and on the synthetic ones.
void check_benchmark(const fs::path& profiles) {
  const cfd::ProfileSet set = cfd::read_profiles(profiles);
  ASSERT_EQ(set.profiles.size(), 2u);
  std::printf("%s (%s)\n", profiles.string().c_str(), set.source.c_str());
  const CouplingResult res = compute_coupling(set, benchmark_settings("quadratic_force"));
  for (const StandoffResult& sr : res.standoffs) {
    EXPECT_LT(std::abs(sr.quality.force_error), 0.01) << sr.profile.standoff;
    EXPECT_LT(std::abs(sr.table_force_error), 0.01) << sr.profile.standoff;
    for (std::size_t k = 0; k < sr.all_fits.size(); ++k) {
      const FitQuality& q = sr.all_quality[k];
      std::printf("standoff %.1f mm  %-16s p0 %7.2f MPa  width %.4f mm  k %.3f  RMS %6.3f %%  "
                  "force %+7.3f %%  peak %+7.3f %%\n",
                  sr.profile.standoff * 1e3, sr.all_fits[k].shape.c_str(), sr.all_fits[k].p0 / 1e6,
                  sr.all_fits[k].width * 1e3, sr.all_fits[k].exponent, q.rms * 100,
                  q.force_error * 100, q.peak_error * 100);
      EXPECT_TRUE(std::isfinite(q.rms));
    }
    std::printf("standoff %.1f mm  table force error %+.4f %%\n", sr.profile.standoff * 1e3,
                sr.table_force_error * 100);
  }
}

TEST(CouplingStage, OpenFoamBenchmarkProfilesForceMatchedQuadraticConservesForce) {
  check_benchmark(kOpenFoamProfiles);
}

TEST(CouplingStage, SyntheticBenchmarkProfilesForceMatchedQuadraticConservesForce) {
  check_benchmark(kProfiles);
}

// Acceptance 3 end to end: Gaussian profiles from a known decay (x_c 6.2 mm, n 2, width
// growing so that the force is constant beyond the core) at nine standoffs; the Gaussian
// fits are exact to ~1e-9, so x_c and n come back to far better than the 1 % criterion.
TEST(CouplingStage, RecoversKnownDecayFromASyntheticStandoffSeries) {
  cfd::ProfileSet set = testing::benchmark_profiles();
  set.profiles.clear();
  const double x_c = 6.2e-3, n = 2.0, p_core = 207e6, rh_core = 0.6e-3;
  for (double s : {2e-3, 3e-3, 4e-3, 5e-3, 7e-3, 9e-3, 12e-3, 16e-3, 20e-3}) {
    cfd::Profile p;
    p.standoff = s;
    const double p0 = s <= x_c ? p_core : p_core * std::pow(x_c / s, n);
    const double rh = rh_core * std::sqrt(p_core / p0);
    for (int i = 0; i < 400; ++i) {
      p.r.push_back(10e-6 + 20e-6 * i);
      p.p.push_back(20e6 + p0 * std::exp(-std::log(2.0) * std::pow(p.r.back() / rh, 2)));
    }
    set.profiles.push_back(p);
  }
  const CouplingResult res = compute_coupling(set, benchmark_settings("gaussian"));
  const DecayFit& d = res.model.decay;
  EXPECT_TRUE(d.x_c_fitted);
  EXPECT_TRUE(d.n_fitted);
  EXPECT_NEAR(d.x_c / x_c, 1.0, 0.01);
  EXPECT_NEAR(d.n / n, 1.0, 0.01);
  EXPECT_NEAR(d.p_core / p_core, 1.0, 0.01);
  std::printf("recovered x_c %.6f mm (error %.2e), n %.6f (error %.2e), p_core error %.2e\n",
              d.x_c * 1e3, d.x_c / x_c - 1, d.n, d.n / n - 1, d.p_core / p_core - 1);
}

// The OpenFOAM series 2-12 mm: the fitted core length and decay exponent fall in the range
// PHYSICS.md gives for a submerged jet (core 6-7 d, RANS SST ~6.2 d; p0 ~ s^-2 beyond it;
// bounds widened to 5.5-7.5 d and n 1.8-2.5 for one RANS mesh), and the force-matched
// quadratic table keeps each profile's force to 1 % at every standoff, inside and beyond the
// core (the width law grows as s^m with m ~ n/2).
TEST(CouplingStage, OpenFoamSeriesDecayAndForceAlongTheTable) {
  const cfd::ProfileSet set = cfd::read_profiles("tests/data/coupling/openfoam_series_2_12mm.h5");
  ASSERT_EQ(set.profiles.size(), 8u);
  const CouplingResult res = compute_coupling(set, benchmark_settings("quadratic_force"));
  const DecayFit& d = res.model.decay;
  std::printf("OpenFOAM series: p_core %.2f MPa, x_c %.3f mm, n %.3f, width m %.3f\n",
              d.p_core / 1e6, d.x_c * 1e3, d.n, res.model.width.m);
  EXPECT_TRUE(d.x_c_fitted && d.n_fitted && res.model.width.m_fitted);
  EXPECT_GT(d.x_c, 5.5e-3);
  EXPECT_LT(d.x_c, 7.5e-3);
  EXPECT_GT(d.n, 1.8);
  EXPECT_LT(d.n, 2.5);
  for (const StandoffResult& sr : res.standoffs) {
    std::printf("  s %4.1f mm  table force error %+.3f %%\n", sr.profile.standoff * 1e3,
                sr.table_force_error * 100);
    EXPECT_LT(std::abs(sr.table_force_error), 0.01) << sr.profile.standoff;
  }
}

TEST(CouplingStage, WritesTableMapsAndManifest) {
  const fs::path run = fresh_dir("outputs");
  testing::run_coupling_case(kCase, kProfiles, run);
  const fs::path out = run / "coupling";
  for (const char* f : {"boundary_table.h5", "manifest.yaml", "fits.csv", "maps/map_t00_d00.vti",
                        "maps/map_t01_d01.vti"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const JetLoad load = JetLoad::open(out / "boundary_table.h5");
  EXPECT_EQ(load.back_pressure(), 20e6);
  EXPECT_EQ(load.nozzle_height(), 3e-3);
  // At the surface under the axis, full ramp: Pb + p_core (both standoffs in the core).
  EXPECT_DOUBLE_EQ(load.pressure(0, 0, 0, 1e-3), 20e6 + load.table().fit.p_core);
  EXPECT_DOUBLE_EQ(load.pressure(0, 0, 0, 0.5e-4), 20e6 + 0.5 * load.table().fit.p_core);
  EXPECT_TRUE(load.table().fit.decay_defaults);
  EXPECT_EQ(load.table().provenance.at("cfd/pressure_profiles.h5"), common::sha256_file(kProfiles));
  const auto m = common::Manifest::read(out);
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(m->stage, "coupling");
  EXPECT_THAT(m->notes.at("decay"), HasSubstr("defaults"));
  EXPECT_EQ(m->input_hashes.at("cfd/pressure_profiles.h5"), common::sha256_file(kProfiles));
  EXPECT_THAT(m->config_yaml, HasSubstr("shape: quadratic_force"));
  EXPECT_FALSE(m->defaults_used.empty());
  // fits.csv: one row per shape and standoff.
  std::ifstream csv(out / "fits.csv");
  int rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_EQ(rows, 1 + 2 * 4);
  fs::remove_all(run);
}

TEST(CouplingStage, RejectsProfilesOfAnotherNozzle) {
  const fs::path run = fresh_dir("mismatch");
  cfd::ProfileSet set = testing::benchmark_profiles();
  set.nozzle.back_pressure = 50e6;
  for (auto& p : set.profiles)
    for (double& v : p.p) v += 30e6;
  fs::create_directories(run);
  cfd::write_profiles(run / "other.h5", set);
  try {
    testing::run_coupling_case(kCase, run / "other.h5", run);
    FAIL() << "expected ConfigError";
  } catch (const common::ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("pressure_profiles.h5: profiles were made for"));
    EXPECT_THAT(e.what(), HasSubstr("rerun the cfd stage"));
  }
  fs::remove_all(run);
}

TEST(CouplingStage, MissingProfilesNameTheFile) {
  const fs::path run = fresh_dir("missing");
  fs::create_directories(run);
  const common::Config cfg = common::Config::load(kCase, testing::coupling_case_schema());
  common::StageContext ctx;
  ctx.run_dir = run;
  ctx.config = &cfg;
  try {
    run_stage(ctx);
    FAIL() << "expected IoError";
  } catch (const common::IoError& e) {
    EXPECT_THAT(e.what(), HasSubstr("cfd/pressure_profiles.h5: missing; run the cfd stage first"));
  }
  fs::remove_all(run);
}

TEST(CouplingStage, PlotsAreWritten) {
  // common::plot_png runs common::python3() (Debian's interpreter when present); without
  // matplotlib (Debian: python3-matplotlib, installed by ./jetgroove) it cannot draw, which is not this test's
  // subject.
  if (std::system((common::python3() + " -c 'import matplotlib' >/dev/null 2>&1").c_str()) != 0)
    GTEST_SKIP() << common::python3() << " has no matplotlib (Debian: python3-matplotlib)";
  const fs::path run = fresh_dir("plots");
  cfd::ProfileSet set = cfd::read_profiles(kProfiles);
  set.profiles.resize(1);  // each PNG costs a python start (~2 s): one profile is enough
  CouplingSettings s = benchmark_settings("gaussian");
  s.plots = true;
  const CouplingResult res = compute_coupling(set, s);
  const auto outputs = write_coupling_outputs(res, s, run);
  for (const char* f : {"plots/profile_s000.png", "plots/decay.png", "plots/width.png"}) {
    EXPECT_TRUE(outputs.count(f)) << f;
    EXPECT_GT(fs::file_size(run / f), 1000u) << f;
  }
  fs::remove_all(run);
}

}  // namespace
}  // namespace jetgroove::coupling
