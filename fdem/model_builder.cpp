// Model construction from settings and the shared run driver (see model_builder.hpp).
#include "fdem/model_builder.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "common/files.hpp"
#include "common/log.hpp"
#include "fdem/crater.hpp"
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
  sort_tets_spatially(m);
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

// The joint law dissipates exactly G only below a critical joint length (docs/fdem.md, Joint
// law); say how many joints exceed it at the most compressive confinement.
void log_brittle_joints(const Model& m, const FdemSettings& s) {
  double sn_min = 0.0;
  if (s.loads.has_confinement)
    for (double c : s.loads.confinement) sn_min = std::min(sn_min, -c);
  const double crit = joint_critical_length(m.joint_props[0], sn_min);
  int32_t over = 0;
  double hmax = 0.0;
  for (double h : m.joint_h) {
    over += h > crit;
    hmax = std::max(hmax, h);
  }
  auto line = over > 0 ? common::log_warn("fdem") : common::log_info("fdem");
  line << "joint critical length " << crit << " m (exact fracture energy below it, at sigma_n >= "
       << sn_min << " Pa); " << over << " of " << m.joint_h.size()
       << " joints are longer (largest h " << hmax << " m) and behave brittle";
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
  if (s.jointed) log_brittle_joints(m, s);
  for (const auto& c : s.loads.constraints) {
    uint8_t mask = 0;
    for (char ch : c.components) mask |= static_cast<uint8_t>(1u << (ch - 'x'));
    for (int32_t n : nodes_of_faces(m.topo, named_face_set(m.topo, c.faces))) m.fixed[n] |= mask;
  }
  return m;
}

namespace {

// Surface height and profile range from the mesh when the settings leave them open.
CraterSettings resolve_crater(CraterSettings c, const Topology& topo) {
  double zmax = -1e300, lo = 1e300, hi = -1e300;
  const double dx = c.path_direction[0], dy = c.path_direction[1];
  const double len = std::hypot(dx, dy);
  for (int32_t i = 0; i < topo.n_nodes; ++i) {
    const double* p = &topo.x0[3 * i];
    zmax = std::max(zmax, p[2]);
    const double s = len > 0 ? ((p[0] - c.path_origin[0]) * dx + (p[1] - c.path_origin[1]) * dy) / len : 0.0;
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
  c.surface_z = zmax;
  if (!(c.profile_end > c.profile_start)) {
    c.profile_start = lo;
    c.profile_end = hi;
  }
  return c;
}

// crater.csv rows (rewritten whole at each row, so an aborted run keeps its history).
struct CraterLog {
  std::filesystem::path file;
  std::string text = crater_csv_header();
  void add(const CraterRecord& r) {
    text += crater_csv_row(r);
    if (!file.empty()) common::write_file_atomic(file, text);
  }
};

}  // namespace

RunResult run_model(const FdemSettings& s, Model model, const std::filesystem::path& out_dir,
                    const std::function<void(const Simulation&)>& inspect) {
  const double w0 = omp_get_wtime();
  const CraterSettings crater_settings = resolve_crater(s.crater, model.topo);
  Simulation sim(std::move(model), s.solver);
  if (s.fracture_enabled) sim.enable_fracture(s.fracture, crater_settings, "jet", s.contact);
  RunResult r;
  r.time_step = sim.time_step();
  r.equilibrium_steps = sim.equilibrate(s.equilibrium);
  std::unique_ptr<OutputSeries> out;
  if (!out_dir.empty()) {
    out = std::make_unique<OutputSeries>(out_dir, s.output.prefix);
    out->write(sim);
  }
  auto write = [&](Simulation& x) {
    const double t0 = omp_get_wtime();
    out->write(x);
    x.add_output_time(omp_get_wtime() - t0);
  };
  auto steps_of = [&](double interval) {
    return interval > 0.0 ? std::max<int64_t>(1, std::lround(interval / sim.dt())) : 0;
  };
  const int64_t every = steps_of(s.output.vtu_interval), crater_every = steps_of(s.output.crater_interval);
  CraterLog clog;
  if (out) clog.file = out_dir / "crater.csv";
  int32_t events = 0;
  auto crater_row = [&]() {
    if (Crater* c = sim.crater()) clog.add(c->record(sim.model(), sim.x(), sim.joint_state(), sim.time()));
  };
  crater_row();
  sim.run(s.end_time, [&](const Simulation&) {
    if (out && every > 0 && sim.step_count() % every == 0) write(sim);
    if (Crater* c = sim.crater()) {
      const bool removal = crater_every == 0 && c->removal_events() != events;
      if (removal || (crater_every > 0 && sim.step_count() % crater_every == 0)) crater_row();
      events = c->removal_events();
    }
  }, (out && every > 0) || sim.crater() ? 1 : 0);
  crater_row();
  if (out) {
    write(sim);
    write_energy_csv(out_dir / "energy.csv", sim.audits());
    r.outputs = out->files();
    r.outputs.push_back("energy.csv");
    Crater* c = sim.crater();
    const CraterRecord last = c ? c->record(sim.model(), sim.x(), sim.joint_state(), sim.time())
                                : joint_record(sim.joint_state(), sim.time());
    write_crater_outputs(out_dir, last, c ? c->removed_energy() : 0.0);
    r.outputs.push_back("crater.yaml");
    r.outputs.push_back("crater_profile.csv");
    if (c) {
      write_faces_vtp(out_dir / "crater_surface.vtp", c->wetted().faces(), c->active_faces(), sim.x(),
                      c->wetted().wetted());
      r.outputs.push_back("crater.csv");
      r.outputs.push_back("crater_surface.vtp");
    }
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
