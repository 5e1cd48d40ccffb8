// The config layer: declarations drive validation, defaults and the generated schema.
#include "common/config.hpp"

#include <gtest/gtest.h>

#include "common/error.hpp"
#include "common/units.hpp"

using namespace jetgroove::common;

namespace {

KeySpec demo_schema() {
  KeySpec root = KeySpec::map("", "test root");
  root.add(KeySpec::map("solid", "a solid",
                        {KeySpec::number("youngs_modulus", "Pa", "Young's modulus").positive(),
                         KeySpec::number("poisson", "", "Poisson ratio").min(-1, true).max(0.5, true),
                         KeySpec::number("safety", "", "time-step safety factor").positive().def("0.5"),
                         KeySpec::number_list("origin", "m", "a point").length(3),
                         KeySpec::choice("law", {"linear", "smoothstep"}, "ramp law").def("linear"),
                         KeySpec::integer("steps", "step count").min(1).optional()}));
  return root;
}

std::string errors_of(const std::string& yaml) {
  try {
    Config::parse(yaml, "t.yaml", demo_schema());
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Config, ReadsValuesWithUnitsAndFillsDefaults) {
  const Config c = Config::parse("solid:\n  youngs_modulus: 45.55 GPa\n  poisson: 0.2\n  origin: [0, 1 mm, 2 cm]\n",
                                 "t.yaml", demo_schema());
  const ConfigView s = c.root().map("solid");
  EXPECT_DOUBLE_EQ(s.number("youngs_modulus"), 45.55e9);
  EXPECT_DOUBLE_EQ(s.numbers("origin")[1], 1e-3);
  EXPECT_DOUBLE_EQ(s.numbers("origin")[2], 2e-2);
  EXPECT_DOUBLE_EQ(s.number("safety"), 0.5);
  EXPECT_EQ(s.string("law"), "linear");
  EXPECT_FALSE(s.has("steps"));
  const auto d = c.defaults_used();
  EXPECT_EQ(d, (std::vector<std::string>{"solid.law", "solid.safety"}));
  EXPECT_NE(c.resolved_yaml().find("safety: 0.5  # default"), std::string::npos) << c.resolved_yaml();
  EXPECT_EQ(s.loc("poisson").str(), "t.yaml:3:12");
}

TEST(Config, ReportsAllErrorsInOnePass) {
  const std::string e = errors_of("solid:\n  youngs_modulus: -3e9\n  poison: 0.2\n  origin: [0, 1]\n  law: smoothstp\n");
  EXPECT_NE(e.find("t.yaml:2:19: solid.youngs_modulus: expected a positive number [Pa], got \"-3e9\""),
            std::string::npos) << e;
  EXPECT_NE(e.find("t.yaml:3:3: solid.poison: unknown key; did you mean \"poisson\"?"), std::string::npos) << e;
  EXPECT_NE(e.find("solid.origin: expected a list of exactly 3 values, got 2"), std::string::npos) << e;
  EXPECT_NE(e.find("solid.law: unknown value \"smoothstp\" (expected one of: linear, smoothstep); did you mean "
                   "\"smoothstep\"?"), std::string::npos) << e;
  EXPECT_NE(e.find("solid.poisson: missing required key"), std::string::npos) << e;
  EXPECT_EQ(std::count(e.begin(), e.end(), '\n'), 4) << e;  // five errors, one per line
}

TEST(Config, SchemaIsGeneratedFromTheDeclarations) {
  KeySpec root = demo_schema();
  const std::string before = schema_markdown(root, "ref");
  EXPECT_NE(before.find("| `youngs_modulus` | number > 0 | Pa | required | Young's modulus |"), std::string::npos)
      << before;
  EXPECT_EQ(before.find("`brand_new_key`"), std::string::npos);
  root.children[0].add(KeySpec::number("brand_new_key", "s", "added for the test").def("1"));
  const std::string after = schema_markdown(root, "ref");
  EXPECT_NE(after.find("| `brand_new_key` | number | s | default `1` | added for the test |"), std::string::npos)
      << after;
  // ... and the parser accepts exactly what the schema lists.
  EXPECT_NO_THROW(Config::parse("solid:\n  youngs_modulus: 1\n  poisson: 0\n  origin: [0,0,0]\n  brand_new_key: 2\n",
                                "t.yaml", root));
}

TEST(Config, FailLocatesCrossFieldProblems) {
  const Config c = Config::parse("solid:\n  youngs_modulus: 1\n  poisson: 0\n  origin: [0,0,0]\n", "t.yaml",
                                 demo_schema());
  try {
    c.root().map("solid").fail("poisson", "too small for this rock");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "t.yaml:3:12: solid.poisson: too small for this rock");
  }
}

TEST(Config, UndeclaredKeyAccessIsAnInternalError) {
  const Config c = Config::parse("solid:\n  youngs_modulus: 1\n  poisson: 0\n  origin: [0,0,0]\n", "t.yaml",
                                 demo_schema());
  EXPECT_THROW(c.root().map("solid").number("density"), InternalError);
  EXPECT_THROW(c.root().map("solid").number("steps"), InternalError);  // optional and absent
}

TEST(Units, ConvertsToSiAndRejectsWrongDimensions) {
  std::string err;
  EXPECT_DOUBLE_EQ(*parse_quantity("240 MPa", "Pa", err), 240e6);
  EXPECT_DOUBLE_EQ(*parse_quantity("157 mm/s", "m/s", err), 0.157);
  EXPECT_DOUBLE_EQ(*parse_quantity("1e-4", "s", err), 1e-4);
  EXPECT_FALSE(parse_quantity("3 mm", "Pa", err));
  EXPECT_NE(err.find("not a unit of [Pa]"), std::string::npos);
  EXPECT_FALSE(parse_quantity("abc", "Pa", err));
  // A dimension without named units: the bare SI number is asked for (it said "dimensionless").
  EXPECT_FALSE(parse_quantity("5 MPa", "Pa s/m", err));
  EXPECT_NE(err.find("give a bare number in Pa s/m"), std::string::npos) << err;
}

TEST(ClosestMatch, SuggestsOnlyNearWords) {
  EXPECT_EQ(closest_match("diamter", {"diameter", "density"}), "diameter");
  EXPECT_EQ(closest_match("xyz", {"diameter", "density"}), "");
}

TEST(Config, DefaultedBlockMarksEachKeyOnce) {
  KeySpec root = KeySpec::map("", "root");
  root.add(KeySpec::map("solver", "numerics",
                        {KeySpec::number("safety", "", "factor").def("0.5"),
                         KeySpec::integer("window", "steps").def("100")})
               .def("{}"));
  const std::string y = Config::parse("{}\n", "t.yaml", root).resolved_yaml();
  EXPECT_NE(y.find("window: 100  # default\n"), std::string::npos) << y;
  EXPECT_EQ(y.find("# default  # default"), std::string::npos) << y;
}
