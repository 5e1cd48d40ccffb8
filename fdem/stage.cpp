// The fdem stage (see stage.hpp).
#include "fdem/stage.hpp"

#include <gmsh.h>
#include <vtkVersion.h>

#include <cmath>
#include <memory>
#include <sstream>
#include <string>

#include "common/error.hpp"
#include "common/files.hpp"
#include "common/log.hpp"
#include "common/manifest.hpp"
#include "coupling/table/jet_load.hpp"
#include "fdem/model_builder.hpp"
#include "fdem/run_model.hpp"
#include "fdem/settings.hpp"

namespace jetgroove::fdem {

namespace {

common::Manifest make_manifest(const common::StageContext& ctx, const FdemSettings& s,
                               const std::filesystem::path& table) {
  common::Manifest man;
  man.stage = "fdem";
  man.config_yaml = ctx.config->resolved_yaml();
  for (const auto& d : ctx.config->defaults_used())
    if (d.rfind("fdem.", 0) == 0) man.defaults_used.push_back(d);
  if (s.loads.jet) man.input_hashes["boundary_table.h5"] = common::sha256_file(table);
  if (s.mesh.source == MeshSource::File)
    man.input_hashes[s.mesh.file.filename().string()] = common::sha256_file(s.mesh.file);
  man.versions = common::base_versions();
  man.versions["vtk"] = vtkVersion::GetVTKVersion();
  man.versions["gmsh"] = GMSH_API_VERSION;
  return man;
}

// What fdem.mesh.surround made of the mesh (the counts the build log prints), so that a run
// directory tells the surround's size without its log.
void add_model_counts(common::Manifest& man, const SurroundCounts& c) {
  man.notes["model_tets"] = std::to_string(c.model_tets);
  man.notes["model_nodes"] = std::to_string(c.model_nodes);
  man.notes["model_joints"] = std::to_string(c.model_joints);
  man.notes["surround"] = c.kind;
  if (c.kind == "none") return;
  man.notes["surround_tets"] = std::to_string(c.tets);
  man.notes["surround_nodes"] = std::to_string(c.nodes);
  man.notes["surround_joints"] = std::to_string(c.joints);
  man.notes["surround_interface_joints"] = std::to_string(c.interface_joints);
}

}  // namespace

void run_stage(const common::StageContext& ctx) {
  if (!ctx.config) throw common::InternalError("fdem stage: no configuration");
  FdemSettings s = parse_fdem_settings(ctx.config->root().map("fdem"));
  const std::filesystem::path out = ctx.stage_dir("fdem");
  const std::filesystem::path table = ctx.stage_dir("coupling") / "boundary_table.h5";
  std::unique_ptr<coupling::JetLoad> jet;
  if (s.loads.jet) jet = std::make_unique<coupling::JetLoad>(coupling::JetLoad::open(table));
  common::Manifest man = make_manifest(ctx, s, table);
  // Checkpoints of the loading phase; a rerun after an interruption continues from the newest
  // (the runner keeps the stage directory when the inputs are the same and sets ctx.resume).
  CheckpointOptions ck;
  ck.dir = out / "checkpoints";
  ck.settings = s.checkpoint;
  ck.identity.config_sha256 = common::sha256_hex(ctx.config->resolved_yaml("fdem"));
  if (s.loads.jet) ck.identity.table_sha256 = man.input_hashes.at("boundary_table.h5");
  ck.resume = ctx.force ? ResumeMode::Never : ctx.resume ? ResumeMode::Required : ResumeMode::Auto;
  PressureField field;
  if (jet) {
    // Crater path: the jet axis at t = 0 and its direction over the run (x for a fixed jet).
    const auto a0 = jet->axis(0.0), a1 = jet->axis(s.end_time);
    s.crater.path_origin = {a0[0], a0[1], 0.0};
    if (std::hypot(a1[0] - a0[0], a1[1] - a0[1]) > 0.0)
      s.crater.path_direction = {a1[0] - a0[0], a1[1] - a0[1], 0.0};
    s.fracture.still_pressure = jet->back_pressure();
    const auto steady = jet->steady_interval();
    s.load_steady_from = steady[0];
    s.load_steady_until = steady[1];
    const coupling::JetLoad* jl = jet.get();
    field = [jl](const double* xyz, std::size_t n, double t, double* p) {
      jl->pressure_batch(xyz, n, t, p);
    };
  }
  // A run that fails (bad mesh or microstructure, energy audit, interruption) leaves
  // manifest.failed.yaml beside its partial outputs: the configuration it ran with, the defaults
  // it took, the model it built and the error. manifest.yaml stays the mark of a complete stage.
  const std::filesystem::path failed = out / "manifest.failed.yaml";
  std::string granite_yaml;
  GraniteBuild granite;
  RunResult r;
  try {
    const TetMesh mesh = make_mesh(s.mesh);
    // fdem.granite: the jet field is shifted onto the targeted axis; the crater path follows.
    Model model = build_model(s, mesh, field, &granite);
    add_model_counts(man, count_surround(s, model));
    shift_crater_path(s, granite);
    granite_yaml = write_granite_yaml(out, granite);
    r = run_model(s, std::move(model), out, {}, ck);
  } catch (const std::exception& e) {
    man.status = "failed";
    man.notes["error"] = e.what();
    common::write_file_atomic(failed, man.to_yaml());
    throw;
  }
  std::filesystem::remove(failed);
  man.timings_s["total"] = r.wall_earlier_s + r.wall_s;  // a resumed run: all its invocations
  if (r.resumed_from_step >= 0) man.timings_s["this_invocation"] = r.wall_s;
  for (const auto& f : r.outputs) man.outputs[f] = f;
  if (!granite_yaml.empty()) {
    man.outputs[granite_yaml] = granite_yaml;
    man.notes["jet_axis_m"] = common::cat(granite.jet_axis[0], ", ", granite.jet_axis[1]);
  }
  man.notes["time_step"] = r.time_step.describe();
  man.notes["steps"] = std::to_string(r.steps);
  man.notes["equilibrium_steps"] = std::to_string(r.equilibrium_steps);
  if (r.early_stop_time >= 0) man.notes["early_stop_time_s"] = common::cat(r.early_stop_time);
  if (s.fast_forward.enabled) {
    man.notes["fast_forward_jumps"] = std::to_string(r.fast_forward_jumps);
    man.notes["fast_forward_skipped_s"] = common::cat(r.fast_forward_skipped);
  }
  man.notes["max_relative_energy_residual"] = common::cat(r.max_relative_residual);
  man.notes["broken_joints"] = std::to_string(r.final_audit.broken_joints);
  if (r.resumed_from_step >= 0) man.notes["resumed_from_step"] = std::to_string(r.resumed_from_step);
  man.write(out);
  // The run is complete: its checkpoints are no longer needed (and are large).
  std::filesystem::remove_all(ck.dir);
}

std::string describe_model(const common::ConfigView& fdem) {
  FdemSettings s = parse_fdem_settings(fdem);
  s.loads.jet = false;
  GraniteBuild granite;
  const Model model = build_model(s, make_mesh(s.mesh), {}, &granite);
  const SurroundCounts c = count_surround(s, model);
  std::ostringstream os;
  os << "model:  # fdem block as built (no jet, nothing run)\n  tets: " << c.model_tets << "\n  nodes: " << c.model_nodes
     << "\n  joints: " << c.model_joints << "\n  surround: " << c.kind << "\n";
  if (granite.enabled) os << granite.summary;
  return os.str();
}

}  // namespace jetgroove::fdem
