// Stage registry. A stage without an implementation says so instead of pretending.
#include "pipelines/stages.hpp"

#include "cfd/cfd_stage.hpp"
#include "common/error.hpp"
#include "coupling/coupling_stage.hpp"
#include "fdem/stage.hpp"
#include "pipelines/report_stage.hpp"
#include "common/log.hpp"

namespace jetgroove::pipelines {

const std::vector<Stage>& stages() {
  static const std::vector<Stage> s = {
      {"cfd", "OpenFOAM jet runs (or an imported profile) -> pressure_profiles.h5",
       {"nozzle", "fluid", "cfd"}, {}, {"cfd.import_file"}, "pressure_profiles.h5", true, cfd::run_stage,
       {"common", "cmake", "cfd"}},
      {"coupling", "profile fits, standoff decay, time/path -> boundary_table.h5",
       {"nozzle", "fluid", "coupling"}, {"cfd/pressure_profiles.h5"}, {}, "boundary_table.h5", true, coupling::run_stage,
       {"common", "cmake", "cfd", "coupling"}},
      {"fdem", "FDEM granite model under the jet -> crater metrics",
       {"fdem"}, {"coupling/boundary_table.h5"}, {"fdem.mesh.file", "fdem.granite.material_file"}, "crater.yaml",
       false, fdem::run_stage, {"common", "cmake", "coupling", "fdem"}},
      {"report", "report.md / report.html with plots",
       {"case"}, {"cfd/manifest.yaml", "coupling/manifest.yaml", "fdem/manifest.yaml"}, {}, "report.html", false,
       run_report, {"common", "cmake", "cfd", "coupling", "fdem", "pipelines"}},
  };
  return s;
}

const Stage& find_stage(const std::string& name) {
  std::string valid;
  for (const auto& s : stages()) {
    if (s.name == name) return s;
    valid += (valid.empty() ? "" : ", ") + s.name;
  }
  throw common::ConfigError(common::cat("unknown stage \"", name, "\" (valid stages: ", valid, ")"));
}

}  // namespace jetgroove::pipelines
