// Atomic writes, SHA-256 against FIPS 180-4 test vectors, manifest round trip.
#include <gtest/gtest.h>

#include <filesystem>

#include "common/error.hpp"
#include "common/files.hpp"
#include "common/manifest.hpp"

namespace fs = std::filesystem;
using namespace jetgroove::common;

TEST(Sha256, MatchesPublishedVectors) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256_hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(AtomicWrite, LeavesNoTemporaryAndReplacesWhole) {
  const fs::path dir = fs::temp_directory_path() / "jetgroove_files_test";
  fs::remove_all(dir);
  write_file_atomic(dir / "a" / "out.txt", "first");
  write_file_atomic(dir / "a" / "out.txt", "second");
  EXPECT_EQ(read_file(dir / "a" / "out.txt"), "second");
  int entries = 0;
  for (const auto& e : fs::directory_iterator(dir / "a")) entries += e.is_regular_file();
  EXPECT_EQ(entries, 1);
  fs::remove_all(dir);
}

TEST(AtomicWrite, UnwritableDirectoryIsAnIoError) {
  EXPECT_THROW(write_file_atomic("/proc/jetgroove_cannot_write_here/x.txt", "x"), IoError);
}

TEST(AtomicPath, UncommittedTemporaryIsRemoved) {
  const fs::path dir = fs::temp_directory_path() / "jetgroove_atomic_path_test";
  fs::remove_all(dir);
  {
    AtomicPath p(dir / "table.h5");
    write_file_atomic(p.tmp(), "partial");
  }
  EXPECT_FALSE(fs::exists(dir / "table.h5"));
  EXPECT_TRUE(fs::is_empty(dir));
  fs::remove_all(dir);
}

TEST(Manifest, RoundTripsAndKeysOnConfigAndInputs) {
  const fs::path dir = fs::temp_directory_path() / "jetgroove_manifest_test";
  fs::remove_all(dir);
  Manifest m;
  m.stage = "coupling";
  m.config_yaml = "shape: quadratic\n";
  m.input_hashes["pressure_profiles.h5"] = sha256_hex("x");
  m.timings_s["fit"] = 0.25;
  m.defaults_used = {"coupling.ramp.law"};
  m.versions = base_versions();
  m.write(dir);
  const auto r = Manifest::read(dir);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->cache_key(), m.cache_key());
  EXPECT_EQ(r->config_yaml, m.config_yaml);
  EXPECT_EQ(r->timings_s.at("fit"), 0.25);
  Manifest changed = m;
  changed.input_hashes["pressure_profiles.h5"] = sha256_hex("y");
  EXPECT_NE(changed.cache_key(), m.cache_key());
  EXPECT_FALSE(Manifest::read(dir / "none"));
  fs::remove_all(dir);
}

// Cache keys take the code of a stage's modules: stable for an unchanged tree, different per
// module set, the build-time values when registered, and an unknown module is a bug.
TEST(CodeFingerprint, PerModuleStableAndTakenFromTheBuildWhenRegistered) {
  const std::string cfd = code_fingerprint({"common", "cfd"});
  EXPECT_EQ(cfd, code_fingerprint({"common", "cfd"}));
  EXPECT_NE(cfd, code_fingerprint({"common", "fdem"}));
  EXPECT_EQ(cfd.size(), 16u);
  EXPECT_THROW(code_fingerprint({"nonsense"}), InternalError);
  set_build_info("abc1234", {{"common", "1111"}, {"cfd", "2222"}, {"fdem", "3333"}});
  const std::string built = code_fingerprint({"common", "cfd"});
  EXPECT_NE(built, cfd);
  set_build_info("abc1234", {{"common", "1111"}, {"cfd", "2222"}, {"fdem", "4444"}});
  EXPECT_EQ(code_fingerprint({"common", "cfd"}), built);  // fdem changed: the cfd key does not
  EXPECT_NE(code_fingerprint({"common", "fdem"}), built);
  EXPECT_EQ(base_versions().at("git_revision"), "abc1234");
}
