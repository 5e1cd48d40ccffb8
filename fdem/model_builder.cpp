// Model construction from settings and the shared run driver (see model_builder.hpp).
#include "fdem/model_builder.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "common/log.hpp"
#include "fdem/node_kernel.hpp"
#include "fdem/output.hpp"

namespace jetgroove::fdem {

using common::cat;

std::vector<int32_t> named_face_set(const Topology& topo, const std::string& name) {
  const auto& names = face_set_names();
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) throw common::ConfigError(cat("fdem: unknown face set \"", name, "\""));
  const int idx = static_cast<int>(it - names.begin()), axis = idx / 2;
  double lo = 1e300, hi = -1e300;
  for (int32_t i = 0; i < topo.n_nodes; ++i) {
    lo = std::min(lo, topo.x0[3 * i + axis]);
    hi = std::max(hi, topo.x0[3 * i + axis]);
  }
  return faces_on_plane(topo, axis, idx % 2 ? hi : lo, 1e-9 * std::max(1.0, hi - lo));
}

TetMesh make_mesh(const MeshSettings& s) {
  TetMesh m;
  switch (s.source) {
    case MeshSource::Box: m = generate_box_mesh(s.box); break;
    case MeshSource::Disc: m = generate_disc_mesh(s.disc); break;
    case MeshSource::File: m = read_msh(s.file); break;
  }
  check_mesh_quality(m, s.min_quality, "fdem.mesh");
  return m;
}

namespace {

std::vector<uint8_t> zones(const FdemSettings& s, const TetMesh& mesh) {
  std::vector<uint8_t> z(mesh.tet_count(), static_cast<uint8_t>(Zone::Fracturable));
  for (int32_t t = 0; t < mesh.tet_count(); ++t) {
    double c[3] = {0, 0, 0};
    for (int a = 0; a < 4; ++a)
      for (int k = 0; k < 3; ++k) c[k] += 0.25 * mesh.x[3 * mesh.tets[4 * t + a] + k];
    const bool frac = s.jointed && (!s.mesh.has_fracturable_box || s.mesh.fracturable.contains(c));
    z[t] = static_cast<uint8_t>(frac ? Zone::Fracturable : Zone::Continuum);
  }
  return z;
}

PressureLoad uniform(const Topology& topo, const std::string& faces, double p, const char* name) {
  PressureLoad l;
  l.name = name;
  l.faces = named_face_set(topo, faces);
  l.pressure = p;
  return l;
}

void add_loads(const FdemSettings& s, const PressureField& jet, Model& m) {
  const LoadSettings& ls = s.loads;
  if (ls.has_confinement) {
    const char* sets[3][2] = {{"xmin", "xmax"}, {"ymin", "ymax"}, {"zmin", nullptr}};
    for (int k = 0; k < 3; ++k)
      for (const char* f : sets[k])
        if (f && ls.confinement[k] != 0.0)
          m.loads.push_back(uniform(m.topo, f, ls.confinement[k], "confinement"));
  }
  for (const auto& p : ls.pressures) {
    m.loads.push_back(uniform(m.topo, p.faces, p.pressure, "pressure"));
    m.loads.back().scale = TimeFunction{p.times, p.factors};
  }
  if (ls.jet) {
    if (!jet) throw common::InternalError("fdem: loads.jet set but no jet field given");
    PressureLoad l;
    l.name = "jet";
    l.faces = named_face_set(m.topo, "zmax");
    l.field = jet;
    m.loads.push_back(std::move(l));
  }
}

}  // namespace

Model build_model(const FdemSettings& s, const TetMesh& mesh, const PressureField& jet) {
  Model m;
  m.topo = build_topology(mesh, zones(s, mesh));
  const MaterialSettings& ms = s.material;
  m.laws = {make_tet_law(ms.density, ms.youngs_modulus, ms.poisson_ratio)};
  m.damping_ratio = {ms.damping_ratio};
  const JointSettings& js = s.joints;
  m.joint_props = {{js.tensile_strength, js.cohesion, js.tan_phi, js.g_ic, js.g_iic,
                    js.normal_penalty_factor * ms.youngs_modulus,
                    js.tangential_penalty_factor * ms.youngs_modulus}};
  if (s.jointed) validate_joint_props(m.joint_props[0], "fdem.joints");
  for (int d = 0; d < 3; ++d) m.gravity[d] = s.loads.gravity[d];
  add_loads(s, jet, m);
  finish_model(m);
  for (const auto& c : s.loads.constraints) {
    uint8_t mask = 0;
    for (char ch : c.components) mask |= static_cast<uint8_t>(1u << (ch - 'x'));
    for (int32_t n : nodes_of_faces(m.topo, named_face_set(m.topo, c.faces))) m.fixed[n] |= mask;
  }
  return m;
}

RunResult run_model(const FdemSettings& s, Model model, const std::filesystem::path& out_dir,
                    const std::function<void(const Simulation&)>& inspect) {
  const double w0 = omp_get_wtime();
  Simulation sim(std::move(model), s.solver);
  RunResult r;
  r.time_step = sim.time_step();
  r.equilibrium_steps = sim.equilibrate(s.equilibrium);
  std::unique_ptr<OutputSeries> out;
  if (!out_dir.empty()) {
    out = std::make_unique<OutputSeries>(out_dir, s.output.prefix);
    out->write(sim);
  }
  const int every = s.output.vtu_interval > 0.0
                        ? std::max(1, static_cast<int>(std::lround(s.output.vtu_interval / sim.dt())))
                        : 0;
  sim.run(s.end_time, [&](const Simulation& x) { if (out) out->write(x); }, out ? every : 0);
  if (out) {
    out->write(sim);
    write_energy_csv(out_dir / "energy.csv", sim.audits());
    r.outputs = out->files();
    r.outputs.push_back("energy.csv");
  }
  r.steps = sim.step_count();
  if (!sim.audits().empty()) r.final_audit = sim.audits().back();
  for (const auto& a : sim.audits()) r.max_relative_residual = std::max(r.max_relative_residual, a.relative);
  r.timing_table = sim.timing_table();
  common::log_info("fdem") << sim.thermo_line();
  common::log_info("fdem") << "timing per kernel:\n" << r.timing_table;
  if (inspect) inspect(sim);
  r.wall_s = omp_get_wtime() - w0;
  return r;
}

}  // namespace jetgroove::fdem
