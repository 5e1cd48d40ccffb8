// Assembles the case schema from the stages' declarations and loads case files.
#include "pipelines/case_file.hpp"

#include "common/error.hpp"
#include "common/log.hpp"
#include "cfd/cfd_settings.hpp"
#include "common/nozzle.hpp"
#include "coupling/coupling_settings.hpp"
#include "fdem/settings.hpp"

namespace jetgroove::pipelines {

namespace fs = std::filesystem;
using common::KeySpec;

common::KeySpec case_schema() {
  KeySpec root = KeySpec::map("", "A jetgroove case: one nozzle setting, one rock, one run");
  root.add(KeySpec::map("case", "What this case is",
                        {KeySpec::string("name", "run name (runs/<name>/)").optional(),
                         KeySpec::string("description", "one line saying what the case is for")}));
  root.add(common::nozzle_schema());
  root.add(common::fluid_schema());
  root.add(cfd::cfd_schema());
  root.add(coupling::coupling_schema());
  root.add(fdem::fdem_schema());
  return root;
}

fs::path resolve_case_path(const std::string& arg) {
  const fs::path p(arg);
  if (fs::is_regular_file(p)) return p;
  if (fs::is_directory(p) && fs::exists(p / "case.yaml")) return p / "case.yaml";
  if (fs::exists(fs::path("cases") / arg / "case.yaml")) return fs::path("cases") / arg / "case.yaml";
  throw common::ConfigError(common::cat(arg, ": no such case (expected a case directory holding case.yaml, "
                                             "a case.yaml file, or a name under cases/)"));
}

CaseFile load_case(const std::string& arg) {
  const fs::path path = resolve_case_path(arg);
  CaseFile c{path, "", common::Config::load(path, case_schema())};
  const auto root = c.config.root();
  const auto block = root.map("case");
  c.name = block.has("name") ? block.string("name") : fs::absolute(c.path).parent_path().filename().string();
  // Each stage's own cross-field checks, so `check` finds what a run would.
  const common::NozzleSetting nozzle = common::parse_nozzle(root);
  cfd::parse_cfd_settings(root.map("cfd"));
  coupling::parse_coupling_settings(root.map("coupling"), nozzle);
  fdem::parse_fdem_settings(root.map("fdem"));
  return c;
}

}  // namespace jetgroove::pipelines
