// `jetgroove check` on deliberately broken case files: each gives its expected
// file:line:col: key.path: message, exit status 1, and no crash.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>

#include "common/error.hpp"
#include "tests/support/run_binary.hpp"
#include "pipelines/case_file.hpp"

namespace fs = std::filesystem;
using namespace jetgroove;
using jetgroove::test_support::Outcome;
using jetgroove::test_support::run_binary;

namespace {


const YAML::Node& expectations() {
  static const YAML::Node n = YAML::LoadFile("tests/config_errors/expected.yaml");
  return n;
}

}  // namespace

TEST(ConfigErrors, AtLeastTwelveBrokenFilesAreCatalogued) {
  int files = 0;
  for (const auto& e : fs::directory_iterator("tests/config_errors"))
    if (e.path().extension() == ".yaml" && e.path().filename() != "expected.yaml") {
      ++files;
      EXPECT_TRUE(expectations()[e.path().filename().string()])
          << e.path() << " has no entry in tests/config_errors/expected.yaml";
    }
  EXPECT_GE(files, 12);
}

TEST(ConfigErrors, LibraryReportsEveryExpectedMessage) {
  for (const auto& kv : expectations()) {
    const std::string file = "tests/config_errors/" + kv.first.as<std::string>();
    std::string message;
    try {
      pipelines::load_case(file);
    } catch (const common::ConfigError& e) {
      message = e.what();
    }
    ASSERT_FALSE(message.empty()) << file << " was accepted";
    for (const auto& expected : kv.second)
      EXPECT_NE(message.find(file + ":" + expected.as<std::string>()), std::string::npos)
          << "expected \"" << file << ":" << expected.as<std::string>() << "\"\ngot:\n" << message;
  }
}

TEST(ConfigErrors, CheckCommandExitsOneWithLocatedMessages) {
  for (const auto& kv : expectations()) {
    const std::string file = "tests/config_errors/" + kv.first.as<std::string>();
    const Outcome o = run_binary("check " + file);
    EXPECT_EQ(o.status, 1) << file << "\n" << o.output;
    EXPECT_NE(o.output.find(file + ":" + kv.second[0].as<std::string>()), std::string::npos) << o.output;
  }
}

TEST(CheckCommand, DemoCaseIsValid) {
  const Outcome o = run_binary("check cases/demo");
  EXPECT_EQ(o.status, 0) << o.output;
  EXPECT_NE(o.output.find("OK"), std::string::npos);
}

// `check --model` builds the benchmark's model without running it and prints its counts and
// granite summary; the flaw network is consistent with the defects block, and at DI 0.3 it
// spans the 3.5 mm microstructure region (docs/validation.md, "Flaw network").
TEST(CheckCommand, ModelOptionPrintsTheFlawNetwork) {
  const Outcome o = run_binary("--quiet check cases/sidobre-benchmark --model");
  ASSERT_EQ(o.status, 0) << o.output;
  std::string yaml;  // stdout's YAML, without the log lines on stderr
  for (size_t pos = o.output.find("model:"); pos != std::string::npos && pos < o.output.size();) {
    const size_t end = o.output.find('\n', pos);
    const std::string line = o.output.substr(pos, end - pos);
    if (line.rfind("[", 0) != 0) yaml += line + "\n";
    pos = end == std::string::npos ? end : end + 1;
  }
  const YAML::Node y = YAML::Load(yaml);
  EXPECT_GT(y["model"]["tets"].as<int>(), 1000) << yaml;
  const YAML::Node f = y["flaw_network"];
  ASSERT_TRUE(f.IsMap()) << yaml;
  EXPECT_EQ(f["flaws"].as<int>(), y["defects"]["flaws"].as<int>());
  EXPECT_GT(f["reachable"].as<int>(), 0.9 * f["flaws"].as<int>());
  EXPECT_LE(f["reachable"].as<int>(), f["flaws"].as<int>());
  EXPECT_NEAR(f["reachable_fraction"].as<double>(), f["reachable"].as<double>() / f["flaws"].as<double>(), 1e-8);
  EXPECT_DOUBLE_EQ(f["region_depth_m"].as<double>(), 3.5e-3);
  EXPECT_GE(f["depth_m"].as<double>(), f["region_depth_m"].as<double>());
}

TEST(CheckCommand, MissingCaseIsAUserError) {
  const Outcome o = run_binary("check cases/no-such-case");
  EXPECT_EQ(o.status, 1);
  EXPECT_NE(o.output.find("no such case"), std::string::npos) << o.output;
}

TEST(Cli, UnknownCommandSuggestsTheClosestOne) {
  const Outcome o = run_binary("chek");
  EXPECT_EQ(o.status, 1);
  EXPECT_NE(o.output.find("did you mean \"check\""), std::string::npos) << o.output;
}

TEST(Cli, EveryCommandHasHelp) {
  for (const char* c : {"run", "check", "schema", "cfd", "couple", "fdem", "report", "regress", "sweep", "bench"}) {
    const Outcome o = run_binary(std::string(c) + " --help");
    EXPECT_EQ(o.status, 0) << c;
    EXPECT_NE(o.output.find("usage: jetgroove"), std::string::npos) << c << ": " << o.output;
  }
}
