// Registers the executable's build-time provenance (generated jetgroove/build_info.hpp) with
// common: the git revision in every manifest and the module fingerprints in the cache keys.
#include "pipelines/build_info.hpp"

#include <map>
#include <string>

#include "common/manifest.hpp"
#include "jetgroove/build_info.hpp"

namespace jetgroove::pipelines {

void register_build_info() {
  std::map<std::string, std::string> modules;
  for (const auto& m : build_info::kModules) modules[m[0]] = m[1];
  common::set_build_info(build_info::kGitRevision, std::move(modules));
}

}  // namespace jetgroove::pipelines
