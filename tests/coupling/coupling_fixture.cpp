// Synthetic benchmark profiles and a coupling-stage runner for tests and the golden tool.
#include "coupling_fixture.hpp"

#include <cmath>
#include <limits>

#include "common/files.hpp"
#include "common/nozzle.hpp"
#include "common/stage.hpp"
#include "coupling/coupling_settings.hpp"
#include "coupling/coupling_stage.hpp"

namespace jetgroove::coupling::testing {

namespace fs = std::filesystem;

cfd::ProfileSet benchmark_profiles() {
  cfd::ProfileSet set;
  common::NozzleSetting& n = set.nozzle;
  n.diameter = 1e-3;
  n.bore_length = 2e-3;
  n.chamber_pressure = 240e6;
  n.back_pressure = 20e6;
  n.density = 1007;
  n.viscosity = 1e-3;
  set.source = "import:synthetic PHYSICS.md shape (tests/coupling/coupling_fixture.cpp)";
  const double cv = 0.97, dP = n.driving_pressure();
  const double u = cv * n.ideal_velocity();
  const double force = 1.05 * n.density * u * u * n.exit_area();  // [N] momentum flux
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double ln2 = std::log(2.0);
  const double standoffs[] = {3e-3, 4e-3}, exponents[] = {2.4, 2.25}, core[] = {1.0, 0.99};
  for (int k = 0; k < 2; ++k) {
    cfd::Profile p;
    p.standoff = standoffs[k];
    const double p0 = core[k] * cv * cv * dP, e = exponents[k];
    // force = 2 pi p0 rh^2 Gamma(2/e) / (e ln2^(2/e))  ->  rh
    const double rh = std::sqrt(force * e * std::pow(ln2, 2.0 / e) / (2 * M_PI * p0 * std::tgamma(2.0 / e)));
    for (int i = 0; i < 160; ++i) {
      const double r = 12.5e-6 + 25e-6 * i;
      p.r.push_back(r);
      p.p.push_back(n.back_pressure + p0 * std::exp(-ln2 * std::pow(r / rh, e)));
    }
    p.force = cfd::force_integral(p.r, p.p, n.back_pressure);
    p.cell_count = 0;
    p.converged = false;
    p.exit_velocity = p.mass_flow = p.momentum_flux = p.cd = p.cv = nan;
    set.profiles.push_back(p);
  }
  return set;
}

common::KeySpec coupling_case_schema() {
  return common::KeySpec::map("case", "coupling-only case",
                              {common::nozzle_schema(), common::fluid_schema(), coupling_schema()});
}

void run_coupling_case(const fs::path& case_yaml, const fs::path& profiles_h5, const fs::path& run_dir) {
  const common::Config cfg = common::Config::load(case_yaml, coupling_case_schema());
  fs::create_directories(run_dir / "cfd");
  common::write_file_atomic(run_dir / "cfd/pressure_profiles.h5", common::read_file(profiles_h5));
  common::StageContext ctx;
  ctx.case_name = case_yaml.parent_path().filename().string();
  ctx.case_file = case_yaml;
  ctx.run_dir = run_dir;
  ctx.config = &cfg;
  ctx.force = true;
  run_stage(ctx);
}

}  // namespace jetgroove::coupling::testing
