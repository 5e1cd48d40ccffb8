// manifest.yaml writer/reader and the version record of the tools behind a result.
#include "common/manifest.hpp"

#include <H5public.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <vector>

#include "common/error.hpp"
#include "common/files.hpp"
#include "common/log.hpp"

namespace jetgroove::common {

std::string Manifest::cache_key() const {
  std::string s = stage + "\n" + config_yaml + "\n";
  for (const auto& [k, v] : input_hashes) s += k + "=" + v + "\n";
  return sha256_hex(s);
}

std::string Manifest::to_yaml() const {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "schema_version" << YAML::Value << schema_version;
  out << YAML::Key << "stage" << YAML::Value << stage;
  out << YAML::Key << "status" << YAML::Value << status;
  out << YAML::Key << "cache_key" << YAML::Value << cache_key();
  out << YAML::Key << "inputs" << YAML::Value << input_hashes;
  out << YAML::Key << "outputs" << YAML::Value << outputs;
  out << YAML::Key << "versions" << YAML::Value << versions;
  out << YAML::Key << "timings_s" << YAML::Value << timings_s;
  out << YAML::Key << "notes" << YAML::Value << notes;
  out << YAML::Key << "defaults_used" << YAML::Value << defaults_used;
  out << YAML::Key << "config" << YAML::Value << YAML::Literal << config_yaml;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

void Manifest::write(const std::filesystem::path& stage_dir) const {
  write_file_atomic(stage_dir / "manifest.yaml", to_yaml());
}

std::optional<Manifest> Manifest::read(const std::filesystem::path& stage_dir) {
  const auto path = stage_dir / "manifest.yaml";
  if (!std::filesystem::exists(path)) return std::nullopt;
  try {
    const YAML::Node n = YAML::LoadFile(path.string());
    Manifest m;
    m.schema_version = n["schema_version"].as<int>();
    m.stage = n["stage"].as<std::string>();
    m.status = n["status"].as<std::string>();
    m.config_yaml = n["config"].as<std::string>();
    m.input_hashes = n["inputs"].as<std::map<std::string, std::string>>();
    m.outputs = n["outputs"].as<std::map<std::string, std::string>>();
    m.versions = n["versions"].as<std::map<std::string, std::string>>();
    m.timings_s = n["timings_s"].as<std::map<std::string, double>>();
    m.notes = n["notes"].as<std::map<std::string, std::string>>();
    m.defaults_used = n["defaults_used"].as<std::vector<std::string>>();
    return m;
  } catch (const YAML::Exception& e) {
    throw IoError(cat(path.string(), ":", e.mark.line + 1, ":", e.mark.column + 1,
                      ": not a valid jetgroove manifest: ", e.msg));
  }
}

namespace {
// Output of `git -C <source dir> <args>` without trailing blanks ("" if git fails).
std::string git_output(const std::string& args) {
  const std::string cmd = cat("git -C '", JETGROOVE_SOURCE_DIR, "' ", args, " 2>/dev/null");
  std::FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return "";
  std::array<char, 64> buf{};
  std::string out;
  while (std::fgets(buf.data(), buf.size(), p)) out += buf.data();
  ::pclose(p);
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  return out;
}

// The source tree's revision at run time, "-dirty" with uncommitted changes to tracked files
// (as cmake/build_info.cmake at build time): the fallback of programs without build info.
std::string git_revision() {
  const std::string rev = git_output("rev-parse --short HEAD");
  if (rev.empty()) return "unknown";
  return git_output("status --porcelain --untracked-files=no").empty() ? rev : rev + "-dirty";
}

struct BuildInfo {
  bool set = false;
  std::string rev;
  std::map<std::string, std::string> modules;
};
BuildInfo& build_info() {
  static BuildInfo b;
  return b;
}

// Run-time stand-in for the build-time fingerprint (cmake/build_info.cmake hashes the same
// files the same way; the two need not agree, only each be stable for an unchanged tree).
std::string tree_fingerprint(const std::string& module) {
  const std::filesystem::path root = std::filesystem::path(JETGROOVE_SOURCE_DIR) / module;
  std::vector<std::string> files;
  if (std::filesystem::is_directory(root))
    for (const auto& e : std::filesystem::recursive_directory_iterator(root)) {
      const std::string rel = std::filesystem::relative(e.path(), JETGROOVE_SOURCE_DIR).string();
      if (e.is_regular_file() && rel.find("__pycache__") == std::string::npos) files.push_back(rel);
    }
  std::sort(files.begin(), files.end());
  std::string acc;
  for (const auto& f : files) acc += cat(f, " ", sha256_file(std::filesystem::path(JETGROOVE_SOURCE_DIR) / f), "\n");
  return sha256_hex(acc).substr(0, 16);
}
}  // namespace

void set_build_info(std::string git_revision, std::map<std::string, std::string> module_fingerprints) {
  build_info() = {true, std::move(git_revision), std::move(module_fingerprints)};
}

std::string code_fingerprint(const std::vector<std::string>& modules) {
  static const std::vector<std::string> known = {"common", "cfd", "coupling", "fdem", "pipelines", "cmake"};
  std::string acc;
  for (const auto& m : modules) {
    if (std::find(known.begin(), known.end(), m) == known.end())
      throw InternalError(cat("code_fingerprint: unknown module \"", m, "\""));
    const BuildInfo& b = build_info();
    const auto it = b.modules.find(m);
    acc += cat(m, " ", b.set && it != b.modules.end() ? it->second : tree_fingerprint(m), "\n");
  }
  return sha256_hex(acc).substr(0, 16);
}

namespace {
std::string revision() {
  if (build_info().set) return build_info().rev;
  static const std::string runtime = git_revision();
  return runtime;
}
}  // namespace

std::map<std::string, std::string> base_versions() {
  return {
      {"jetgroove", JETGROOVE_VERSION},
      {"git_revision", revision()},
      {"compiler", cat("gcc ", __GNUC__, ".", __GNUC_MINOR__, ".", __GNUC_PATCHLEVEL__)},
      {"hdf5", cat(H5_VERS_MAJOR, ".", H5_VERS_MINOR, ".", H5_VERS_RELEASE)},
  };
}

}  // namespace jetgroove::common
