// Per-stage manifest.yaml: resolved configuration, input hashes, tool versions, timings.
// The runner compares cache_key() of a finished stage with the new inputs to skip work.
#pragma once
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace jetgroove::common {

struct Manifest {
  int schema_version = 1;
  std::string stage;                               // "cfd", "coupling", "fdem", "report"
  std::string status = "complete";                 // only complete manifests are written
  std::string config_yaml;                         // resolved stage configuration (YAML)
  std::vector<std::string> defaults_used;          // dotted key paths that took defaults
  std::map<std::string, std::string> input_hashes; // input name -> sha256
  std::map<std::string, std::string> versions;     // tool -> version string
  std::map<std::string, double> timings_s;         // phase -> wall seconds
  std::map<std::string, std::string> outputs;      // output name -> path relative to the stage dir
  std::map<std::string, std::string> notes;        // free-form facts (e.g. "decay: defaults used")

  // Hash of what determines the stage's result: configuration and input hashes.
  std::string cache_key() const;
  std::string to_yaml() const;
  void write(const std::filesystem::path& stage_dir) const;  // atomic
  // Reads stage_dir/manifest.yaml; nullopt if absent. Throws IoError if unreadable.
  static std::optional<Manifest> read(const std::filesystem::path& stage_dir);
};

// jetgroove version, git revision, compiler, HDF5, yaml-cpp (stages add their own tools).
std::map<std::string, std::string> base_versions();

}  // namespace jetgroove::common
