// The Sidobre material file holds the calibrated table exactly, and the loader rejects
// missing pairs, non-physical values and flaw rows stronger than their parents with located
// messages.
#include "fdem/granite/material_library.hpp"

#include <gmock/gmock.h>
#include <algorithm>
#include <gtest/gtest.h>

#include "common/error.hpp"
#include "common/files.hpp"
#include "common/log.hpp"

namespace jetgroove::fdem {
namespace {

using ::testing::HasSubstr;

const char* kFile = "cases/materials/sidobre.yaml";

std::string sidobre_text() { return common::read_file(kFile); }

// Replaces the first occurrence of `from` (which must exist) by `to`.
std::string edit(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

std::string load_error(const std::string& text) {
  try {
    parse_material_library(text, "edited.yaml");
  } catch (const common::ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

// Reference: PHYSICS.md section 4 (tan(phi), C MPa, T MPa, G_IC N/m, G_IIC N/m).
void expect_row(const JointRow& r, double tp, double c_mpa, double t_mpa, double g1, double g2) {
  EXPECT_DOUBLE_EQ(r.tan_phi, tp);
  EXPECT_NEAR(r.cohesion, c_mpa * 1e6, 1e-9 * c_mpa * 1e6);
  EXPECT_NEAR(r.tensile_strength, t_mpa * 1e6, 1e-9 * t_mpa * 1e6);
  EXPECT_DOUBLE_EQ(r.g_ic, g1);
  EXPECT_DOUBLE_EQ(r.g_iic, g2);
}

void expect_solid(const SolidRow& s, double rho, double e_gpa, double nu) {
  EXPECT_DOUBLE_EQ(s.density, rho);
  EXPECT_NEAR(s.youngs_modulus, e_gpa * 1e9, 1e-9 * e_gpa * 1e9);
  EXPECT_DOUBLE_EQ(s.poisson_ratio, nu);
}

TEST(MaterialLibrary, SidobreHoldsTheCalibratedTable) {
  const MaterialLibrary lib = load_material_library(kFile);
  ASSERT_EQ(lib.minerals.size(), 3u);
  const int q = lib.mineral_index("quartz"), f = lib.mineral_index("feldspar"), b = lib.mineral_index("biotite");
  ASSERT_GE(q, 0);
  ASSERT_GE(f, 0);
  ASSERT_GE(b, 0);
  expect_solid(lib.minerals[q].solid, 2650, 48.19, 0.17);
  expect_row(lib.minerals[q].joint, 1.746, 126.98, 18.70, 11.60, 34.80);
  expect_row(lib.minerals[q].microcrack, 1.746, 1.2698, 0.1870, 0.116, 0.348);
  expect_solid(lib.minerals[f].solid, 2560, 45.55, 0.20);
  expect_row(lib.minerals[f].joint, 1.1066, 94.45, 16.88, 5.80, 17.50);
  expect_row(lib.minerals[f].microcrack, 1.1066, 0.9445, 0.1688, 0.058, 0.175);
  expect_solid(lib.minerals[b].solid, 3050, 23.62, 0.29);
  expect_row(lib.minerals[b].joint, 0.85769, 50.30, 17.56, 2.10, 6.30);
  expect_row(lib.minerals[b].microcrack, 0.85769, 0.5030, 0.1756, 0.021, 0.063);
  ASSERT_EQ(lib.pairs.size(), 3u);
  expect_row(lib.pair(q, f)->joint, 0.343, 77.50, 6.225, 3.05, 18.30);
  expect_row(lib.pair(f, q)->microcrack, 0.343, 0.7750, 0.1245, 0.0305, 0.183);
  expect_row(lib.pair(q, b)->joint, 0.318, 62.05, 12.69, 2.4, 14.40);
  expect_row(lib.pair(b, q)->microcrack, 0.318, 0.6205, 0.1269, 0.024, 0.144);
  expect_row(lib.pair(f, b)->joint, 0.277, 50.66, 6.025, 2.40, 8.30);
  expect_row(lib.pair(b, f)->microcrack, 0.277, 0.5066, 0.06025, 0.024, 0.083);
  expect_solid(lib.macro_solid, 2630, 67.3, 0.27);
  expect_row(lib.macro_joint, 1.08, 22.9, 8.9, 0.1, 1);
  EXPECT_EQ(lib.same_mineral, SameMineralBoundary::MineralRow);
  EXPECT_EQ(lib.pair(f, f), nullptr);
}

TEST(MaterialLibrary, DefaultCompositionIsSidobre) {
  const MaterialLibrary lib = load_material_library(kFile);
  ASSERT_EQ(lib.composition.size(), 3u);
  double sum = 0.0;
  for (const auto& c : lib.composition) sum += c.fraction;
  EXPECT_NEAR(sum, 1.0, 1e-12);
  EXPECT_EQ(lib.composition[0].mineral, lib.mineral_index("feldspar"));
  EXPECT_DOUBLE_EQ(lib.composition[0].fraction, 0.60);
  EXPECT_DOUBLE_EQ(lib.composition[0].min_size, 2e-3);  // feldspar crystals 2-10 mm (PHYSICS.md)
  EXPECT_DOUBLE_EQ(lib.composition[0].max_size, 10e-3);
}

TEST(MaterialLibrary, RejectsAMissingPair) {
  const std::string text = edit(sidobre_text(), "  - minerals: [feldspar, biotite]", "  - minerals: [feldspar, quartz]");
  // Now quartz-feldspar is given twice and feldspar-biotite is missing: the duplicate is found first.
  EXPECT_THAT(load_error(text), HasSubstr("is given twice"));
  std::string t2 = sidobre_text();
  const auto at = t2.find("  - minerals: [feldspar, biotite]");
  const auto end = t2.find("\nmacro:");
  t2.erase(at, end - at);
  const std::string msg = load_error(t2);
  EXPECT_THAT(msg, HasSubstr("edited.yaml:"));
  EXPECT_THAT(msg, HasSubstr("pairs: missing grain-boundary row for the pair [feldspar, biotite]"));
}

TEST(MaterialLibrary, AcceptsPairsInEitherOrder) {
  const MaterialLibrary lib =
      parse_material_library(edit(sidobre_text(), "[quartz, feldspar]", "[feldspar, quartz]"), "edited.yaml");
  EXPECT_NEAR(lib.pair(lib.mineral_index("quartz"), lib.mineral_index("feldspar"))->joint.cohesion, 77.5e6, 1.0);
}

TEST(MaterialLibrary, RejectsUnknownMineralInPair) {
  EXPECT_THAT(load_error(edit(sidobre_text(), "[quartz, biotite]", "[quartz, biotit]")),
              HasSubstr("unknown mineral \"biotit\" (minerals of this file: quartz, feldspar, biotite); did you mean \"biotite\"?"));
}

TEST(MaterialLibrary, RejectsNonPhysicalValuesWithTheirLocation) {
  const std::string text = sidobre_text();
  // Line of the quartz Young's modulus in the file (1-based), for the expected location.
  const auto at = text.find("youngs_modulus: 48.19 GPa");
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
  EXPECT_THAT(load_error(edit(text, "48.19 GPa", "-48.19 GPa")),
              HasSubstr(common::cat("edited.yaml:", line, ":21: minerals[0].youngs_modulus: expected a positive number [Pa]")));
  EXPECT_THAT(load_error(edit(text, "poisson_ratio: 0.17", "poisson_ratio: 0.6")),
              HasSubstr("minerals[0].poisson_ratio: expected a number in [0, 0.5)"));
  EXPECT_THAT(load_error(edit(text, "g_ic: 11.60 N/m", "g_ic: 0 N/m")), HasSubstr("minerals[0].joint.g_ic"));
  EXPECT_THAT(load_error(edit(text, "cohesion: 126.98 MPa", "cohesion: 126.98 GPa/m")), HasSubstr("is not a unit of [Pa]"));
  // c <= T tan(phi): the Mohr-Coulomb strength at the tension cut-off would be negative.
  EXPECT_THAT(load_error(edit(text, "cohesion: 126.98 MPa", "cohesion: 30 MPa")),
              HasSubstr("minerals[0].joint.cohesion: cohesion 30000000 Pa must exceed tensile_strength x tan_phi"));
}

TEST(MaterialLibrary, RejectsAFlawStrongerThanItsParent) {
  const std::string msg = load_error(edit(sidobre_text(), "cohesion: 0.7750 MPa", "cohesion: 80 MPa"));
  EXPECT_THAT(msg, HasSubstr("pairs[0].microcrack.cohesion: a microcrack (flaw) row must not be stronger than its "
                             "parent row: 80000000 > parent 77500000"));
  EXPECT_THAT(load_error(edit(sidobre_text(), "g_iic: 0.348 N/m", "g_iic: 40 N/m")),
              HasSubstr("minerals[0].microcrack.g_iic: a microcrack (flaw) row must not be stronger"));
}

TEST(MaterialLibrary, SameMineralPairRowIsExplicit) {
  // pair_row without [m, m] entries is incomplete ...
  const std::string pair_row = edit(sidobre_text(), "same_mineral_boundary: mineral_row", "same_mineral_boundary: pair_row");
  EXPECT_THAT(load_error(pair_row), HasSubstr("missing grain-boundary row for the pair [quartz, quartz]"));
  // ... and mineral_row refuses a same-mineral entry.
  const std::string extra = edit(sidobre_text(), "[quartz, feldspar]", "[quartz, quartz]");
  EXPECT_THAT(load_error(extra), HasSubstr("same_mineral_boundary is mineral_row"));
  EXPECT_THAT(load_error(edit(sidobre_text(), "mineral_row", "mineral_rows")), HasSubstr("did you mean \"mineral_row\""));
}

TEST(MaterialLibrary, CompositionMustSumToOne) {
  EXPECT_THAT(load_error(edit(sidobre_text(), "fraction: 0.10", "fraction: 0.20")),
              HasSubstr("composition: volume fractions must sum to 1, they sum to 1.1"));
  EXPECT_THAT(load_error(edit(sidobre_text(), "mean_size: 5 mm", "mean_size: 12 mm")),
              HasSubstr("composition[0].mean_size: expected min_size < mean_size < max_size"));
}

TEST(MaterialLibrary, JointPropsTakePenaltiesFromTheModulus) {
  const MaterialLibrary lib = load_material_library(kFile);
  const auto& q = lib.minerals[lib.mineral_index("quartz")];
  const JointProps p = to_joint_props(q.joint, q.solid.youngs_modulus);
  EXPECT_DOUBLE_EQ(p.tensile_strength, q.joint.tensile_strength);
  EXPECT_DOUBLE_EQ(p.cohesion, q.joint.cohesion);
  EXPECT_DOUBLE_EQ(p.tan_phi, q.joint.tan_phi);
  EXPECT_DOUBLE_EQ(p.g_ic, q.joint.g_ic);
  EXPECT_DOUBLE_EQ(p.g_iic, q.joint.g_iic);
  EXPECT_DOUBLE_EQ(p.normal_penalty, kDefaultNormalPenaltyFactor * q.solid.youngs_modulus);
  EXPECT_DOUBLE_EQ(p.tangential_penalty, kDefaultTangentialPenaltyFactor * q.solid.youngs_modulus);
}

TEST(MaterialLibrary, MissingFileIsAConfigError) {
  EXPECT_THROW(load_material_library("cases/materials/no_such_rock.yaml"), common::ConfigError);
}

}  // namespace
}  // namespace jetgroove::fdem
