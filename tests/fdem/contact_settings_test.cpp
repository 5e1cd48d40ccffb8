// The fdem.contact block: fdem.contact.candidates acts only with contact on, so with contact
// off it is refused at its place (file:line:col, the key and why) instead of being ignored.
#include <gtest/gtest.h>

#include <string>

#include "common/config.hpp"
#include "common/error.hpp"
#include "fdem/settings.hpp"

namespace jetgroove::fdem {
namespace {

// A valid jetted block; CONTACT is replaced by the test's lines (from line 7 on).
const char* kBase = R"(fdem:
  mesh: {source: box, domain: [-2e-3, -2e-3, -2e-3, 2e-3, 2e-3, 0], h_coarse: 1 mm}
  material: {density: 2630, youngs_modulus: 67.3 GPa, poisson_ratio: 0.27}
  joints: {tensile_strength: 8.9 MPa, cohesion: 22.9 MPa, tan_phi: 1.08, g_ic: 0.1, g_iic: 1}
  time: {end_time: 2e-7}
  loads: {constraints: [{faces: zmin}], jet: true}
CONTACT)";

FdemSettings parse(const std::string& contact) {
  std::string text = kBase;
  text.replace(text.find("CONTACT"), 7, contact);
  const common::KeySpec root = common::KeySpec::map("case", "test case", {fdem_schema()});
  return parse_fdem_settings(common::Config::parse(text, "case.yaml", root).root().map("fdem"));
}

// The message of the ConfigError parse(contact) throws ("" if it parses).
std::string error_of(const std::string& contact) {
  try {
    parse(contact);
  } catch (const common::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ContactSettings, CandidatesWithContactOffIsRefusedAtItsPlace) {
  // enabled defaults to false; the value of candidates is on line 8, column 17.
  const std::string e = error_of("  contact:\n    candidates: all\n");
  EXPECT_NE(e.find("case.yaml:8:17: fdem.contact.candidates: has no effect with contact off"), std::string::npos)
      << e;
  EXPECT_NE(e.find("fdem.contact.enabled is false"), std::string::npos) << e;
  // Explicitly off, and the default value given explicitly: the key still cannot act.
  EXPECT_NE(error_of("  contact: {enabled: false, candidates: all}\n").find("fdem.contact.candidates"),
            std::string::npos);
  EXPECT_NE(error_of("  contact: {enabled: false, candidates: free_faces}\n").find("has no effect"),
            std::string::npos);
}

TEST(ContactSettings, ContactOffWithoutCandidatesAndContactOnWithThemParse) {
  EXPECT_FALSE(parse("").contact);
  EXPECT_FALSE(parse("  contact: {enabled: false}\n").contact);
  const FdemSettings on = parse("  fracture: {removal_policy: isolated}\n  contact: {enabled: true, candidates: all}\n");
  EXPECT_TRUE(on.contact);
  EXPECT_TRUE(on.fracture.all_contact_candidates);
  EXPECT_FALSE(parse("  fracture: {removal_policy: isolated}\n  contact: {enabled: true}\n")
                   .fracture.all_contact_candidates);
}

}  // namespace
}  // namespace jetgroove::fdem
