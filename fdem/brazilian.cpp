// Brazilian disc: model, cushioned platens, the loading run and its outputs (see brazilian.hpp).
#include "fdem/brazilian.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

#include "common/error.hpp"
#include "common/files.hpp"
#include "common/log.hpp"
#include "common/plot.hpp"
#include "fdem/model_builder.hpp"
#include "fdem/node_kernel.hpp"
#include "fdem/output.hpp"
#include "fdem/simulation.hpp"
#include "fdem/topology.hpp"

namespace jetgroove::fdem {

using common::cat;

namespace {

double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// The fdem settings of the disc: Macro rock and joints from the library, roller on z = 0.
FdemSettings disc_settings(const BrazilianRun& run, double model_t) {
  const BrazilianSpec& b = run.spec;
  FdemSettings s;
  s.mesh.source = MeshSource::Disc;
  s.mesh.disc = {0.5 * b.diameter, model_t, b.mesh_size, b.contact_mesh_size, b.contact_width};
  const SolidRow& ms = run.library.macro_solid;
  const JointRow& mj = run.library.macro_joint;
  s.material = {ms.density, ms.youngs_modulus, ms.poisson_ratio, 0.0};
  s.joints = {mj.tensile_strength, mj.cohesion, mj.tan_phi, mj.g_ic, mj.g_iic, kDefaultNormalPenaltyFactor,
              kDefaultTangentialPenaltyFactor};
  if (b.joint_free_cap > 0.0) {
    const double r = 0.5 * b.diameter, y = r - b.joint_free_cap;
    s.mesh.has_fracturable_box = true;
    s.mesh.fracturable.lo = {-r, -y, -1.0};
    s.mesh.fracturable.hi = {r, y, 1.0};
  }
  s.loads.gravity = {0, 0, 0};
  s.loads.constraints = {{"zmin", "z"}};
  s.solver.safety_factor = b.safety_factor;
  s.solver.audit_interval = 200;
  if (b.microstructure) {
    s.granite_enabled = true;
    s.granite = run.granite;
    s.granite.material_file = run.material_file;
    s.granite.library = run.library;
    const double r = 0.5 * b.diameter;
    s.granite.microstructure.region.lo = {-r, -r, 0.0};
    s.granite.microstructure.region.hi = {r, r, model_t};
    s.granite.jet = JetTargetSpec{};  // no jet: explicit (0, 0)
  }
  return s;
}

// Cylindrical boundary faces (|n_z| small) on one side of the loaded diameter (side * y > 0).
std::vector<int32_t> rim_faces(const Topology& t, int side) {
  std::vector<int32_t> out;
  for (int32_t f = 0; f < t.face_count(); ++f) {
    const double* p[3];
    for (int c = 0; c < 3; ++c) p[c] = &t.x0[3 * t.face_nodes[3 * f + c]];
    const double e1[3] = {p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]};
    const double e2[3] = {p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]};
    const double n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    const double yc = (p[0][1] + p[1][1] + p[2][1]) / 3.0;
    if (std::abs(n[2]) < 0.5 * len && side * yc > 0.0 && side * n[1] > 0.5 * len) out.push_back(f);
  }
  return out;
}

// Pressure of the cushion: k times the penetration of the face points into the jaw.
PressureField cushion_field(const BrazilianSpec& b, const Jaw& jaw) {
  return [b, jaw](const double* xyz, std::size_t n, double t, double* p) {
    const double u = platen_displacement(b, t);
    for (std::size_t i = 0; i < n; ++i) p[i] = jaw.k * jaw.penetration(xyz[3 * i], xyz[3 * i + 1], u);
  };
}

// Where the cushion first acts: the outermost face quadrature point, as a plane y (Flat) or a
// radius inside the jaw's chord (Arc) [m].
double jaw_start(const Topology& topo, const std::vector<int32_t>& faces, const Jaw& jaw) {
  double start = 0.0;
  for (int32_t f : faces)
    for (int q = 0; q < 3; ++q) {
      double p[2] = {0.0, 0.0};
      for (int c = 0; c < 3; ++c)
        for (int k = 0; k < 2; ++k) p[k] += kFaceQuadBary[q][c] * topo.x0[3 * topo.face_nodes[3 * f + c] + k];
      if (jaw.shape == JawShape::Flat) start = std::max(start, jaw.side * p[1]);
      else if (std::abs(p[0]) <= jaw.half_chord) start = std::max(start, std::hypot(p[0], p[1]));
    }
  return jaw.shape == JawShape::Flat ? jaw.side * start : start;
}

// Pins x at the node nearest each end of the loaded diameter: no rigid x motion or z rotation
// (frictionless platens would leave them free), and by symmetry those points barely move in x.
void pin_diameter_ends(Model& m, double r) {
  for (int side : {1, -1}) {
    int32_t best = -1;
    double d2 = 1e300;
    for (int32_t i = 0; i < m.topo.n_nodes; ++i) {
      const double* p = &m.topo.x0[3 * i];
      const double d = p[0] * p[0] + (p[1] - side * r) * (p[1] - side * r);
      if (d < d2) {
        d2 = d;
        best = i;
      }
    }
    m.fixed[best] |= kFixX;
  }
}

}  // namespace

DiscModel build_disc_model(const BrazilianRun& run) {
  const BrazilianSpec& b = run.spec;
  DiscModel d;
  d.model_thickness = b.half_thickness ? 0.5 * b.thickness : b.thickness;
  d.force_scale = b.half_thickness ? 2.0 : 1.0;
  const FdemSettings s = disc_settings(run, d.model_thickness);
  GraniteBuild gb;
  d.model = build_model(s, make_mesh(s.mesh), {}, &gb);
  d.granite_summary = gb.summary;
  d.reference_force = 0.5 * M_PI * b.diameter * b.thickness * run.library.macro_joint.tensile_strength;
  // Arc jaws: the same cushion material as flat platens of that contact width.
  d.cushion = cushion_stiffness(d.reference_force, b.diameter, b.thickness, b.contact_width);
  for (int side : {1, -1}) {
    PressureLoad l;
    l.name = side > 0 ? "platen_top" : "platen_bottom";
    l.faces = rim_faces(d.model.topo, side);
    Jaw jaw{b.jaws, side, 0.0, 0.5 * b.contact_width, d.cushion};
    jaw.start = jaw_start(d.model.topo, l.faces, jaw);
    (side > 0 ? d.platen_start_top : d.platen_start_bottom) = jaw.start;
    (side > 0 ? d.top : d.bottom) = jaw;
    l.field = cushion_field(b, jaw);
    l.prepare();
    d.model.loads.push_back(std::move(l));
  }
  pin_diameter_ends(d.model, 0.5 * b.diameter);
  return d;
}

double Jaw::penetration(double x, double y, double u) const {
  if (side * y <= 0.0) return 0.0;
  if (shape == JawShape::Flat) return std::max(0.0, side * (y - (start - side * u)));
  if (std::abs(x) > half_chord) return 0.0;
  return std::max(0.0, std::hypot(x, y + side * u) - start);
}

double platen_force(const Topology& topo, const double* x, const std::vector<int32_t>& faces, const Jaw& jaw,
                    double u) {
  double f = 0.0;
  for (int32_t face : faces) {
    const int32_t* fn = &topo.face_nodes[3 * face];
    const double* p[3] = {x + 3 * fn[0], x + 3 * fn[1], x + 3 * fn[2]};
    // y component of the area vector A n (outward): the cushion pushes along -n.
    const double any = 0.5 * ((p[1][2] - p[0][2]) * (p[2][0] - p[0][0]) - (p[1][0] - p[0][0]) * (p[2][2] - p[0][2]));
    double pm = 0.0;
    for (int q = 0; q < 3; ++q) {
      double qx = 0.0, qy = 0.0;
      for (int c = 0; c < 3; ++c) {
        qx += kFaceQuadBary[q][c] * p[c][0];
        qy += kFaceQuadBary[q][c] * p[c][1];
      }
      pm += jaw.k * jaw.penetration(qx, qy, u) / 3.0;
    }
    f += pm * jaw.side * any;
  }
  return f;
}

double platen_force(const Topology& topo, const double* x, const std::vector<int32_t>& faces, double k,
                    double y_platen, int side) {
  return platen_force(topo, x, faces, Jaw{JawShape::Flat, side, y_platen, 0.0, k}, 0.0);
}

const char* failure_mode_name(FailureMode m) {
  switch (m) {
    case FailureMode::Tensile: return "tensile";
    case FailureMode::Shear: return "shear";
    case FailureMode::Mixed: return "mixed";
    default: return "none";
  }
}

FirstCrack locate_first_crack(const Topology& topo, const std::vector<JointPointState>& state, double time,
                              double diameter, JointStatus status) {
  FirstCrack c;
  for (int32_t j = 0; j < topo.joint_count(); ++j) {
    bool broken = false;
    uint8_t mode = 0;
    for (int p = 0; p < kJointPoints; ++p) {
      const JointPointState& ps = state[kJointPoints * j + p];
      if (ps.status < status) continue;
      broken = true;
      mode |= static_cast<uint8_t>(ps.mode);
    }
    if (!broken) continue;
    c.mode = static_cast<FailureMode>(static_cast<uint8_t>(c.mode) | mode);
    for (int i = 0; i < 3; ++i) {
      c.x += topo.x0[3 * topo.joint_nodes[6 * j + i]] / 3.0;
      c.y += topo.x0[3 * topo.joint_nodes[6 * j + i] + 1] / 3.0;
    }
    ++c.joints;
  }
  if (c.joints == 0) return c;
  c.found = true;
  c.time = time;
  c.x /= c.joints;
  c.y /= c.joints;
  c.central = in_central_third(c.x, c.y, diameter);
  return c;
}

namespace {

struct Sampler {
  const BrazilianRun& run;
  const DiscModel& disc;
  BrazilianResult& r;
  double peak_time = 0.0;

  // Records one sample; returns the reason to stop, or "".
  std::string sample(const Simulation& sim) {
    const BrazilianSpec& b = run.spec;
    const Model& m = sim.model();
    const double u = platen_displacement(b, sim.time());
    const double top = platen_force(m.topo, sim.x().data(), m.loads[m.loads.size() - 2].faces, disc.top, u);
    const double bot = platen_force(m.topo, sim.x().data(), m.loads.back().faces, disc.bottom, u);
    const double p = 0.5 * (top + bot) * disc.force_scale;
    r.time.push_back(sim.time());
    r.displacement.push_back(u);
    r.force.push_back(p);
    if (p > r.peak_force) {
      r.peak_force = p;
      r.peak_displacement = u;
      peak_time = sim.time();
    }
    if (!r.first_crack.found) r.first_crack = locate_first_crack(m.topo, sim.joint_state(), sim.time(), b.diameter);
    if (!r.first_damage.found)
      r.first_damage = locate_first_crack(m.topo, sim.joint_state(), sim.time(), b.diameter, JointStatus::Softening);
    // Only once cracking has begun: the first samples' force is small and noisy.
    if (r.first_crack.found && p < b.stop_fraction * r.peak_force)
      return cat("force fell below ", b.stop_fraction, " of the peak");
    if (u >= b.max_displacement) return cat("platen displacement reached max_displacement ", b.max_displacement, " m");
    return "";
  }
};

void write_curve(const std::filesystem::path& dir, const BrazilianResult& r, const std::string& title) {
  std::ostringstream os;
  os.precision(10);
  os << "time_s,platen_displacement_m,closure_m,force_N\n";
  for (size_t i = 0; i < r.time.size(); ++i)
    os << r.time[i] << ',' << r.displacement[i] << ',' << 2.0 * r.displacement[i] << ',' << r.force[i] << '\n';
  common::write_file_atomic(dir / "force_displacement.csv", os.str());
  common::PlotSeries s{"platen force", {}, {}, "-"};
  for (size_t i = 0; i < r.time.size(); ++i) {
    s.x.push_back(2e3 * r.displacement[i]);
    s.y.push_back(1e-3 * r.force[i]);
  }
  common::plot_png(dir / "force_displacement.png", {title, "closure of the platens [mm]", "force P [kN]", false,
                                                    false, {s}});
}

// Broken joints (end of the run) as points on the disc face, with the disc outline.
void write_crack_pattern(const std::filesystem::path& dir, const Simulation& sim, const BrazilianRun& run,
                         const BrazilianResult& r) {
  const Topology& t = sim.model().topo;
  common::PlotSeries rim{"disc", {}, {}, "-"}, cracks{"broken joints", {}, {}, "."}, first{"first crack", {}, {}, "o"};
  for (int i = 0; i <= 180; ++i) {
    rim.x.push_back(0.5e3 * run.spec.diameter * std::cos(2 * M_PI * i / 180));
    rim.y.push_back(0.5e3 * run.spec.diameter * std::sin(2 * M_PI * i / 180));
  }
  for (int32_t j = 0; j < t.joint_count(); ++j) {
    bool broken = false;
    for (int p = 0; p < kJointPoints; ++p)
      broken = broken || sim.joint_state()[kJointPoints * j + p].status == JointStatus::Broken;
    if (!broken) continue;
    double x = 0, y = 0;
    for (int i = 0; i < 3; ++i) {
      x += t.x0[3 * t.joint_nodes[6 * j + i]] / 3.0;
      y += t.x0[3 * t.joint_nodes[6 * j + i] + 1] / 3.0;
    }
    cracks.x.push_back(1e3 * x);
    cracks.y.push_back(1e3 * y);
  }
  if (r.first_crack.found) {
    first.x.push_back(1e3 * r.first_crack.x);
    first.y.push_back(1e3 * r.first_crack.y);
  }
  common::plot_png(dir / "crack_pattern.png", {run.label + ": broken joints (platens at top and bottom)", "x [mm]",
                                               "y [mm]", false, false, {rim, cracks, first}});
}

std::string result_yaml(const BrazilianRun& run, const DiscModel& disc, const BrazilianResult& r) {
  std::ostringstream os;
  os.precision(8);
  const FirstCrack& c = r.first_crack;
  os << "label: " << run.label << "\nmicrostructure: " << (run.spec.microstructure ? "true" : "false")
     << "\ndiameter_m: " << run.spec.diameter << "\nthickness_m: " << run.spec.thickness
     << "\nmesh_size_m: " << run.spec.mesh_size << "\nplaten_speed_m_per_s: " << run.spec.platen_speed
     << "\ncontact_width_m: " << run.spec.contact_width << "\njoint_free_cap_m: " << run.spec.joint_free_cap
     << "\ncushion_stiffness_Pa_per_m: " << disc.cushion << "\nhalf_thickness: " << run.spec.half_thickness
     << "\ntets: " << r.tets << "\njoints: " << r.joints << "\ndt_s: " << r.dt << "\nsteps: " << r.steps
     << "\ncpu_s: " << r.cpu_s << "\npeak_force_N: " << r.peak_force << "\nstrength_Pa: " << r.strength
     << "\ncontact_mesh_size_m: " << run.spec.contact_mesh_size << "\njaws: " << (run.spec.jaws == JawShape::Arc ? "arc" : "flat")
     << "\ncontact_angle_deg: " << r.contact_angle * 180.0 / M_PI << "  # 2 alpha at the peak"
     << "\ncentre_factor: " << r.centre_factor << "  # Hondros centre stress / (2P / (pi D t))"
     << "\ncorrected_strength_Pa: " << r.corrected_strength << "  # compared with T"
     << "\nreference_strength_Pa: " << r.reference_strength << "  # Macro joint T"
     << "\nstrength_over_T: " << r.strength / r.reference_strength
     << "\ncorrected_strength_over_T: " << r.corrected_strength / r.reference_strength
     << "\npeak_platen_displacement_m: " << r.peak_displacement << "\nfirst_crack: {found: " << c.found
     << ", time_s: " << c.time << ", x_m: " << c.x << ", y_m: " << c.y << ", joints: " << c.joints
     << ", central_third: " << c.central << ", mode: " << failure_mode_name(c.mode) << "}\nfirst_damage: {found: " << r.first_damage.found
     << ", time_s: " << r.first_damage.time << ", x_m: " << r.first_damage.x << ", y_m: " << r.first_damage.y
     << ", joints: " << r.first_damage.joints << ", central_third: " << r.first_damage.central << "}\nbroken_joints: " << r.broken_joints << "\nstop: \"" << r.stop_reason
     << "\"\n";
  if (!disc.granite_summary.empty()) {
    os << "granite:\n";
    std::istringstream in(disc.granite_summary);
    for (std::string line; std::getline(in, line);) os << "  " << line << '\n';
  }
  return os.str();
}

}  // namespace

BrazilianResult run_brazilian(const BrazilianRun& run, const std::filesystem::path& out_dir) {
  const double cpu0 = cpu_seconds();
  DiscModel disc = build_disc_model(run);
  BrazilianResult r;
  r.reference_strength = run.library.macro_joint.tensile_strength;
  SolverSettings ss;
  ss.safety_factor = run.spec.safety_factor;
  ss.audit_interval = 200;
  Simulation sim(std::move(disc.model), ss);
  r.tets = sim.model().topo.tet_count();
  r.joints = sim.model().topo.joint_count();
  r.dt = sim.dt();
  std::unique_ptr<OutputSeries> out;
  if (!out_dir.empty()) {
    out = std::make_unique<OutputSeries>(out_dir, "disc");
    out->write(sim);
  }
  common::log_info("brazilian") << run.label << ": " << r.tets << " tets, " << r.joints << " joints, dt " << r.dt
                                << " s, cushion " << disc.cushion << " Pa/m";
  Sampler smp{run, disc, r};
  const int every = 10;
  bool cracked = false;
  while (r.stop_reason.empty()) {
    sim.step();
    if (sim.step_count() % every == 0) r.stop_reason = smp.sample(sim);
    if (sim.step_count() % 5000 == 0)
      common::log_info("brazilian") << run.label << ": t " << sim.time() << " s, platen " << r.displacement.back()
                                    << " m, P " << r.force.back() << " N, peak " << r.peak_force << " N, first crack "
                                    << (r.first_crack.found ? "yes" : "not yet");
    if (out && !cracked && r.first_crack.found) {
      out->write(sim);
      cracked = true;
    }
  }
  r.steps = sim.step_count();
  r.strength = indirect_tensile_strength(r.peak_force, run.spec.diameter, run.spec.thickness);
  const double alpha = contact_half_angle(run.spec, r.peak_force, disc.reference_force);
  r.contact_angle = 2.0 * alpha;
  r.centre_factor = centre_stress_factor(run.spec.jaws, alpha);
  r.corrected_strength = r.centre_factor * r.strength;
  r.broken_joints = locate_first_crack(sim.model().topo, sim.joint_state(), sim.time(), run.spec.diameter).joints;
  r.cpu_s = cpu_seconds() - cpu0;
  common::log_info("brazilian") << run.label << ": peak " << r.peak_force << " N, sigma_t " << r.strength
                                << " Pa, corrected " << r.corrected_strength << " Pa (T " << r.reference_strength << " Pa), first crack at ("
                                << r.first_crack.x << ", " << r.first_crack.y << ") m " << failure_mode_name(r.first_crack.mode) << ", " << r.steps << " steps, CPU "
                                << r.cpu_s << " s; stop: " << r.stop_reason;
  if (out) {
    out->write(sim);
    write_curve(out_dir, r, run.label);
    write_crack_pattern(out_dir, sim, run, r);
    common::write_file_atomic(out_dir / "brazilian.yaml", result_yaml(run, disc, r));
  }
  return r;
}

}  // namespace jetgroove::fdem
