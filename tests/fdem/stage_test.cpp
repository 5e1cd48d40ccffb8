// The fdem case block and stage: schema validation and parsing, run_stage on a small case
// with a boundary table written through the coupling_table contract, and its outputs.
#include "fdem/stage.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <sstream>

#include "common/error.hpp"
#include "common/files.hpp"
#include "common/manifest.hpp"
#include "coupling/table/boundary_table.hpp"
#include "fdem/output.hpp"
#include "fdem/settings.hpp"

namespace jetgroove::fdem {
namespace {

const char* kCase = R"(fdem:
  mesh:
    source: box
    domain: [-2e-3, -2e-3, -2e-3, 2e-3, 2e-3, 0]
    h_coarse: 1 mm
  material:
    density: 2630
    youngs_modulus: 67.3 GPa
    poisson_ratio: 0.27
  joints:
    tensile_strength: 8.9 MPa
    cohesion: 22.9 MPa
    tan_phi: 1.08
    g_ic: 0.1
    g_iic: 1
  time:
    end_time: 2e-7
  equilibrium:
    max_time: 2e-5
  loads:
    constraints:
      - faces: zmin
    confinement: [20 MPa, 20 MPa, 20 MPa]
    jet: true
)";

common::KeySpec root() { return common::KeySpec::map("case", "test case", {fdem_schema()}); }

TEST(FdemSettings, ParsesTheBlockWithDefaultsAndUnits) {
  const auto cfg = common::Config::parse(kCase, "case.yaml", root());
  const FdemSettings s = parse_fdem_settings(cfg.root().map("fdem"));
  EXPECT_DOUBLE_EQ(s.material.youngs_modulus, 67.3e9);
  EXPECT_DOUBLE_EQ(s.mesh.box.h_coarse, 1e-3);
  EXPECT_DOUBLE_EQ(s.joints.normal_penalty_factor, 10.0);
  EXPECT_DOUBLE_EQ(s.solver.safety_factor, 1.0);
  EXPECT_TRUE(s.equilibrium.enabled);
  EXPECT_EQ(s.loads.constraints.at(0).components, "xyz");
  EXPECT_DOUBLE_EQ(s.loads.confinement[2], 20e6);
  EXPECT_DOUBLE_EQ(s.loads.gravity[2], -9.81);
}

TEST(FdemSettings, RejectsInconsistentJointStrengthAtItsLine) {
  std::string text = kCase;
  text.replace(text.find("cohesion: 22.9 MPa"), 18, "cohesion: 5 MPa");
  const auto cfg = common::Config::parse(text, "case.yaml", root());
  try {
    parse_fdem_settings(cfg.root().map("fdem"));
    ADD_FAILURE() << "c < T tan(phi) must be rejected";
  } catch (const common::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("case.yaml:12"), std::string::npos) << e.what();
  }
  std::string typo = kCase;
  typo.replace(typo.find("tan_phi"), 7, "tan_ph");
  EXPECT_THROW(common::Config::parse(typo, "case.yaml", root()), common::ConfigError);
}

// Runs the stage on case text in a fresh run folder; returns the folder.
std::filesystem::path run_case(const std::string& text, const char* name) {
  const auto dir = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(dir);
  coupling::BoundaryTable t;
  t.r = {0.0, 1e-3, 2e-3};
  t.s = {1e-3, 10e-3};
  t.dp = {200e6, 0.0, 0.0, 50e6, 0.0, 0.0};
  t.back_pressure = 20e6;
  t.nozzle_height = 3e-3;
  t.nozzle_diameter = 1e-3;
  t.fit.shape = "synthetic";
  coupling::write_boundary_table(dir / "coupling" / "boundary_table.h5", t);
  const auto cfg = common::Config::parse(text, "case.yaml", root());
  common::StageContext ctx;
  ctx.case_name = "test";
  ctx.run_dir = dir;
  ctx.config = &cfg;
  run_stage(ctx);
  return dir;
}

// crater.yaml is a flat map of metric -> number (the report and sweeps read it so).
void expect_flat_crater_yaml(const std::filesystem::path& file) {
  const std::string text = common::read_file(file);
  int keys = 0;
  for (size_t pos = 0; pos < text.size();) {
    const size_t end = text.find('\n', pos);
    const std::string line = text.substr(pos, end - pos);
    pos = end == std::string::npos ? text.size() : end + 1;
    if (line.empty() || line[0] == '#') continue;
    const size_t colon = line.find(": ");
    ASSERT_NE(colon, std::string::npos) << line;
    size_t used = 0;
    std::stod(line.substr(colon + 2), &used);
    EXPECT_EQ(colon + 2 + used, line.size()) << line;
    ++keys;
  }
  EXPECT_TRUE(text.find("\nmax_depth_m: ") != std::string::npos && text.find("\nend_time_s: ") != std::string::npos &&
              text.find("\nfragment_count: ") != std::string::npos &&
              text.find("\nbroken_tensile: ") != std::string::npos)
      << text;
  EXPECT_GT(keys, 15);
}

TEST(FdemStage, RunsACaseAndWritesItsOutputs) {
  const auto dir = run_case(kCase, "jetgroove_fdem_stage_test");
  const auto out = dir / "fdem";
  for (const char* f : {"manifest.yaml", "energy.csv", "fdem.pvd", "fdem_00000.vtu",
                        "fdem_joints.pvd", "fdem_joints_00001.vtu", "crater.yaml"})
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
  expect_flat_crater_yaml(out / "crater.yaml");
  const auto man = common::Manifest::read(out);
  ASSERT_TRUE(man.has_value());
  EXPECT_EQ(man->input_hashes.at("boundary_table.h5"),
            common::sha256_file(dir / "coupling" / "boundary_table.h5"));
  EXPECT_NE(man->notes.at("time_step").find("limited by"), std::string::npos);
  std::filesystem::remove_all(dir);
}

// fdem.output.fields / joints: the frames carry only the requested arrays, no joint series.
TEST(FdemStage, OutputSelectionWritesOnlyTheRequestedArrays) {
  const std::string text = std::string(kCase) + "  output:\n    fields: [displacement, mineral]\n    joints: false\n";
  const auto dir = run_case(text, "jetgroove_fdem_stage_output_test");
  const auto out = dir / "fdem";
  const std::string vtu = common::read_file(out / "fdem_00000.vtu");
  for (const char* a : {"\"displacement\"", "\"mineral\""}) EXPECT_NE(vtu.find(a), std::string::npos) << a;
  for (const char* a : {"\"velocity\"", "\"stress\"", "\"von_mises\"", "\"damage\"", "\"grain\""})
    EXPECT_EQ(vtu.find(a), std::string::npos) << a;
  EXPECT_FALSE(std::filesystem::exists(out / "fdem_joints.pvd"));
  EXPECT_FALSE(std::filesystem::exists(out / "fdem_joints_00000.vtu"));
  EXPECT_TRUE(std::filesystem::exists(out / "fdem.pvd"));
  std::filesystem::remove_all(dir);
}

TEST(FdemStage, FractureBlockWritesCraterSeriesAndSurface) {
  const std::string text = std::string(kCase) + "  fracture:\n    removal_policy: isolated\n";
  const auto dir = run_case(text, "jetgroove_fdem_stage_fracture_test");
  const auto out = dir / "fdem";
  for (const char* f : {"crater.csv", "crater.yaml", "crater_profile.csv", "crater_surface.vtp"})
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
  expect_flat_crater_yaml(out / "crater.yaml");
  const std::string csv = common::read_file(out / "crater.csv");
  EXPECT_EQ(csv.rfind("time_s,max_depth_m,width_m,removed_volume_m3,removed_mass_kg", 0), 0u) << csv;
  std::filesystem::remove_all(dir);
}

// energy.csv carries every term of the audit's balance under its name: external minus the
// named energies (removed fragments and contact work included) gives the residual column, so a
// reader can close the balance from the file alone. Distinct values per term catch a swap.
TEST(EnergyCsv, NamedColumnsCloseTheAuditBalance) {
  EnergyAudit a;
  a.time = 8.2e-5;
  a.step = 40400;
  a.kinetic = 1.0, a.elastic = 2.0, a.joint_elastic = 4.0, a.fracture = 8.0, a.damping = 16.0;
  a.removed = 32.0, a.contact = 64.0;
  a.external = 127.5;  // residual 0.5
  a.residual = a.external - (a.kinetic + a.elastic + a.joint_elastic + a.fracture + a.damping + a.removed + a.contact);
  const auto file = std::filesystem::temp_directory_path() / "jetgroove_energy_csv_test.csv";
  write_energy_csv(file, {a});
  std::istringstream in(common::read_file(file));
  std::filesystem::remove(file);
  std::string header, row, name, value;
  std::getline(in, header);
  std::getline(in, row);
  std::map<std::string, double> col;
  std::istringstream hs(header), rs(row);
  while (std::getline(hs, name, ',') && std::getline(rs, value, ',')) col[name] = std::stod(value);
  double booked = 0.0;
  for (const char* k : {"kinetic_J", "elastic_J", "joint_elastic_J", "fracture_J", "damping_J", "removed_J", "contact_J"}) {
    ASSERT_TRUE(col.count(k)) << k << " missing in " << header;
    booked += col[k];
  }
  EXPECT_EQ(col["external_J"] - booked, col["residual_J"]);  // exact: small integers and a half
  EXPECT_EQ(col["residual_J"], 0.5);
  EXPECT_EQ(col["contact_J"], 64.0);
  EXPECT_EQ(col["removed_J"], 32.0);
}

TEST(FdemSettings, FractureNeedsTheJetAndANamedPolicy) {
  const std::string bad = std::string(kCase) + "  fracture:\n    removal_policy: loose\n";
  EXPECT_THROW(parse_fdem_settings(common::Config::parse(bad, "case.yaml", root()).root().map("fdem")),
               common::ConfigError);
  std::string nojet = std::string(kCase) + "  fracture:\n    removal_policy: exposed\n";
  nojet.replace(nojet.find("jet: true"), 9, "jet: false");
  EXPECT_THROW(parse_fdem_settings(common::Config::parse(nojet, "case.yaml", root()).root().map("fdem")),
               common::ConfigError);
  const std::string ok = std::string(kCase) + "  fracture:\n    removal_policy: exposed\n";
  const FdemSettings s = parse_fdem_settings(common::Config::parse(ok, "case.yaml", root()).root().map("fdem"));
  EXPECT_TRUE(s.fracture_enabled);
  EXPECT_EQ(s.fracture.removal.policy, RemovalPolicy::Exposed);
  EXPECT_EQ(s.fracture.removal_interval, 100);
}

}  // namespace
}  // namespace jetgroove::fdem
