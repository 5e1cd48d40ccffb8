// manifest.yaml writer/reader and the version record of the tools behind a result.
#include "common/manifest.hpp"

#include <H5public.h>
#include <yaml-cpp/yaml.h>

#include <array>
#include <cstdio>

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
std::string git_revision() {
  const std::string cmd = cat("git -C '", JETGROOVE_SOURCE_DIR, "' rev-parse --short HEAD 2>/dev/null");
  std::FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return "unknown";
  std::array<char, 64> buf{};
  std::string out;
  while (std::fgets(buf.data(), buf.size(), p)) out += buf.data();
  ::pclose(p);
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  return out.empty() ? "unknown" : out;
}
}  // namespace

std::map<std::string, std::string> base_versions() {
  static const std::string rev = git_revision();
  return {
      {"jetgroove", JETGROOVE_VERSION},
      {"git_revision", rev},
      {"compiler", cat("gcc ", __GNUC__, ".", __GNUC_MINOR__, ".", __GNUC_PATCHLEVEL__)},
      {"hdf5", cat(H5_VERS_MAJOR, ".", H5_VERS_MINOR, ".", H5_VERS_RELEASE)},
  };
}

}  // namespace jetgroove::common
