// The fdem.contact block: fdem.contact.candidates and skip_apart act only with contact on, so
// with contact off they are refused at their place (file:line:col, the key and why) instead of
// being ignored.
#include <gtest/gtest.h>

#include <string>

#include "common/config.hpp"
#include "common/error.hpp"
#include "fdem/settings.hpp"
#include "fdem_test_util.hpp"

namespace jetgroove::fdem {
namespace {

// A valid jetted block; `contact` is the test's lines (from line 7 on).
FdemSettings parse(const std::string& contact) {
  return testing::parse_small_block("  time: {end_time: 2e-7}\n  loads: {constraints: [{faces: zmin}], jet: true}\n" + contact);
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
  const FdemSettings d = parse("  fracture: {removal_policy: isolated}\n  contact: {enabled: true}\n");
  EXPECT_FALSE(d.fracture.all_contact_candidates);
  EXPECT_TRUE(d.fracture.skip_apart_contacts);  // the skip is the default
  EXPECT_FALSE(parse("  fracture: {removal_policy: isolated}\n  contact: {enabled: true, skip_apart: false}\n")
                   .fracture.skip_apart_contacts);
}

TEST(ContactSettings, SkipApartWithContactOffIsRefusedAtItsPlace) {
  const std::string e = error_of("  contact:\n    skip_apart: false\n");
  EXPECT_NE(e.find("case.yaml:8:17: fdem.contact.skip_apart: has no effect with contact off"), std::string::npos)
      << e;
}

}  // namespace
}  // namespace jetgroove::fdem
