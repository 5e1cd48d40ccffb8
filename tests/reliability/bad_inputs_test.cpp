// The bad-input catalogue (tests/bad_inputs/expected.yaml): every malformed file goes through
// its real reader, which must throw the expected typed error with a message naming the file,
// the place and the problem, must not crash, and must leave no output file behind. The case
// files also go through `jetgroove check` (exit status 1).
#include <H5Cpp.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <yaml-cpp/yaml.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "tests/support/run_binary.hpp"
#include "cfd/cfd_stage.hpp"
#include "cfd/profiles/pressure_profiles.hpp"
#include "common/error.hpp"
#include "coupling/table/jet_load.hpp"
#include "fdem/granite/material_library.hpp"
#include "fdem/mesh.hpp"
#include "pipelines/case_file.hpp"
#include "tests/reliability/tiny_simulation.hpp"

namespace fs = std::filesystem;
using namespace jetgroove;

namespace {

const fs::path kDir = fs::path(JETGROOVE_SOURCE_DIR) / "tests" / "bad_inputs";

// The readers turn HDF5 failures into IoError; HDF5's own error-stack print would only flood stderr.
[[maybe_unused]] const bool kHdf5Quiet = [] {
  H5::Exception::dontPrint();
  return true;
}();

struct Entry {
  std::string file;    // relative to tests/bad_inputs/
  std::string reader;  // case | material | profile_import | profiles_h5 | boundary_table | mesh | checkpoint
  std::string error;   // ConfigError | IoError
  std::string at;      // place, right after "<path>:" ("12:14", "/grid/dp", "" = the whole file)
  std::vector<std::string> expect;  // problem fragments
  std::string known_defect;         // non-empty: reader defect reported to its owner (skip)
  bool crashes = false;             // the known defect is a crash: do not even run it
};

// gtest prints parameters in failure lines; the file name says which entry.
void PrintTo(const Entry& e, std::ostream* os) { *os << e.file; }

std::vector<Entry> load_manifest() {
  std::vector<Entry> out;
  const YAML::Node root = YAML::LoadFile((kDir / "expected.yaml").string());
  for (const auto& kv : root) {
    Entry e;
    e.file = kv.first.as<std::string>();
    const YAML::Node& n = kv.second;
    e.reader = n["reader"].as<std::string>();
    e.error = n["error"].as<std::string>();
    e.at = n["at"].as<std::string>();
    for (const auto& f : n["expect"]) e.expect.push_back(f.as<std::string>());
    if (n["known_defect"]) e.known_defect = n["known_defect"].as<std::string>();
    if (n["crashes"]) e.crashes = n["crashes"].as<bool>();
    out.push_back(e);
  }
  return out;
}

const std::vector<Entry>& manifest() {
  static const std::vector<Entry> m = load_manifest();
  return m;
}

// The benchmark nozzle (cases/demo): the setting an import is made for.
common::NozzleSetting demo_nozzle() { return {1e-3, 2e-3, 240e6, 20e6, 1007.0, 1e-3}; }

const std::map<std::string, std::function<void(const fs::path& in, const fs::path& out_dir)>>& readers() {
  static const std::map<std::string, std::function<void(const fs::path&, const fs::path&)>> r = {
      {"case", [](const fs::path& in, const fs::path&) { pipelines::load_case(in.string()); }},
      {"material", [](const fs::path& in, const fs::path&) { fdem::load_material_library(in); }},
      {"profile_import",
       [](const fs::path& in, const fs::path& out) { cfd::import_profiles(in, out / "pressure_profiles.h5", demo_nozzle()); }},
      {"profiles_h5", [](const fs::path& in, const fs::path&) { cfd::read_profiles(in); }},
      {"boundary_table", [](const fs::path& in, const fs::path&) { coupling::JetLoad::open(in); }},
      {"mesh", [](const fs::path& in, const fs::path&) { fdem::read_msh(in); }},
      {"checkpoint", [](const fs::path& in, const fs::path&) {
         fdem::Simulation sim = fdem::testing::tiny_simulation();
         fdem::read_checkpoint(in, fdem::testing::kTinyIdentity, sim);
       }},
  };
  return r;
}

struct Outcome {
  std::string kind = "no error";  // ConfigError | IoError | <other type> | no error
  std::string message;
};

Outcome run_reader(const Entry& e, const fs::path& out_dir) {
  Outcome o;
  try {
    readers().at(e.reader)(kDir / e.file, out_dir);
  } catch (const common::ConfigError& x) {
    o = {"ConfigError", x.what()};
  } catch (const common::IoError& x) {
    o = {"IoError", x.what()};
  } catch (const common::Error& x) {
    o = {x.kind(), x.what()};
  } catch (const H5::Exception& x) {
    o = {"H5::Exception", x.getDetailMsg()};
  } catch (const std::exception& x) {
    o = {"std::exception", x.what()};
  } catch (...) {
    o = {"unknown exception", ""};
  }
  return o;
}

// Every mismatch with the manifest, "" if none.
std::string mismatch(const Entry& e, const Outcome& o) {
  std::string bad;
  if (o.kind != e.error) bad += "\n  expected a " + e.error + ", got " + o.kind;
  const std::string place = (kDir / e.file).string() + ":" + e.at;
  if (o.message.find(place) == std::string::npos) bad += "\n  message does not name the place \"" + place + "\"";
  for (const auto& f : e.expect)
    if (o.message.find(f) == std::string::npos) bad += "\n  message lacks \"" + f + "\"";
  return bad;
}

std::string test_name(const Entry& e) {
  std::string n;
  for (char c : e.file) n += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return n;
}

class BadInput : public ::testing::TestWithParam<Entry> {};

TEST_P(BadInput, ReaderThrowsTheExpectedLocatedError) {
  const Entry& e = GetParam();
  ASSERT_TRUE(fs::exists(kDir / e.file)) << e.file << " is in expected.yaml but not on disk";
  ASSERT_TRUE(readers().count(e.reader)) << e.file << ": unknown reader " << e.reader;
  if (e.crashes) GTEST_SKIP() << "known crash, reported: " << e.known_defect;
  const fs::path out_dir = fs::temp_directory_path() / ("jetgroove_bad_inputs_" + test_name(e));
  fs::remove_all(out_dir);
  fs::create_directories(out_dir);
  const Outcome o = run_reader(e, out_dir);
  // A failed reader leaves nothing behind: no output file, no stray temporary.
  std::vector<std::string> left;
  for (const auto& f : fs::directory_iterator(out_dir)) left.push_back(f.path().filename().string());
  fs::remove_all(out_dir);
  const std::string bad = mismatch(e, o);
  std::cout << "  " << e.file << " -> " << o.kind << ": " << o.message << "\n";  // the catalogue's messages, for review
  if (!e.known_defect.empty()) {
    // Still compared against the full expectation: once the reader is fixed this fails and the
    // known_defect note must go.
    ASSERT_FALSE(bad.empty()) << e.file << ": the known defect is fixed, remove known_defect from expected.yaml";
    GTEST_SKIP() << "known reader defect, reported: " << e.known_defect << "\n  got " << o.kind << ": " << o.message;
  }
  EXPECT_TRUE(bad.empty()) << e.file << " (" << e.reader << "):" << bad << "\n  got " << o.kind << ": " << o.message;
  EXPECT_TRUE(left.empty()) << e.file << ": the failed reader left " << left.front() << " in the output directory";
}

INSTANTIATE_TEST_SUITE_P(Catalogue, BadInput, ::testing::ValuesIn(manifest()),
                         [](const ::testing::TestParamInfo<Entry>& i) { return test_name(i.param); });

TEST(BadInputCatalogue, AtLeastFortyFilesAllCatalogued) {
  std::set<std::string> listed;
  for (const auto& e : manifest()) listed.insert(e.file);
  int files = 0;
  std::set<std::string> reader_dirs;
  for (const auto& f : fs::recursive_directory_iterator(kDir)) {
    if (!f.is_regular_file() || f.path().filename() == "expected.yaml") continue;
    const std::string rel = fs::relative(f.path(), kDir).string();
    ++files;
    reader_dirs.insert(rel.substr(0, rel.find('/')));
    EXPECT_TRUE(listed.count(rel)) << rel << " has no entry in tests/bad_inputs/expected.yaml";
  }
  EXPECT_GE(files, 40);
  // One folder per reader that exists (docs/reliability.md): none may be empty.
  for (const char* d : {"case", "material", "profile_csv", "profile_raw", "profile_vtp", "profiles_h5", "boundary_table", "mesh",
                        "checkpoint"})
    EXPECT_TRUE(reader_dirs.count(d)) << "no bad inputs for " << d;
}

using test_support::run_binary;

// The binary maps the same errors to exit status 1 (README "Exit codes") and prints the message.
TEST(BadInputCatalogue, JetgrooveCheckExitsWithStatusOneOnEveryBadCase) {
  int n = 0;
  for (const auto& e : manifest()) {
    if (e.reader != "case" || !e.known_defect.empty()) continue;
    ++n;
    const test_support::Outcome r = run_binary("check " + (kDir / e.file).string());
    EXPECT_EQ(r.status, 1) << e.file << ":\n" << r.output;
    for (const auto& f : e.expect) EXPECT_NE(r.output.find(f), std::string::npos) << e.file << " lacks \"" << f << "\":\n" << r.output;
  }
  EXPECT_GE(n, 10);
}

}  // namespace

