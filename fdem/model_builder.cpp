// Model construction from settings, with the granite microstructure when asked (see model_builder.hpp).
#include "fdem/model_builder.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <numeric>
#include <sstream>

#include "common/error.hpp"
#include "common/files.hpp"
#include "common/log.hpp"
#include "fdem/crater.hpp"
#include "fdem/granite/granite_model.hpp"
#include "fdem/node_kernel.hpp"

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

// [T] 1 = the tet's centroid lies outside fdem.mesh.fracturable (the surround), 0 inside;
// x [3N] node coordinates [m], tets [4T] node ids (of the mesh or of the FDEM topology).
std::vector<uint8_t> surround_tets(const FdemSettings& s, const std::vector<double>& x, const std::vector<int32_t>& tets) {
  std::vector<uint8_t> out(tets.size() / 4, 0);
  if (!s.mesh.has_fracturable_box) return out;
  for (size_t t = 0; t < out.size(); ++t) {
    double c[3] = {0, 0, 0};
    for (int a = 0; a < 4; ++a)
      for (int k = 0; k < 3; ++k) c[k] += 0.25 * x[3 * static_cast<size_t>(tets[4 * t + a]) + k];
    out[t] = s.mesh.fracturable.contains(c) ? 0 : 1;
  }
  return out;
}

// Topology zones: without joints everything is continuum; a continuum surround shares nodes,
// a jointed one is discrete like the zone (its joints get the unbreakable row, see below).
std::vector<uint8_t> zones(const FdemSettings& s, const std::vector<uint8_t>& surround) {
  std::vector<uint8_t> z(surround.size(), static_cast<uint8_t>(Zone::Fracturable));
  for (size_t t = 0; t < z.size(); ++t) {
    const bool frac = s.jointed && (s.mesh.jointed_surround || !surround[t]);
    z[t] = static_cast<uint8_t>(frac ? Zone::Fracturable : Zone::Continuum);
  }
  return z;
}

// fdem.mesh.surround: jointed. A joint with both tets in the surround gets a row of its own
// with the Macro penalties and strengths of kSurroundStrength: the law's elastic fast path
// (sigma_n <= T, |tau| <= c - sigma_n tan(phi)) then holds for any stress a finite model
// reaches, so these joints never soften, break, wet or release fragments, and cost what an
// intact joint costs. Joints between a zone tet and a surround tet keep their own row, as the
// interface joints of the continuum surround do. Returns the row (-1 if none).
constexpr double kSurroundStrength = 1e20;  // [Pa]

int32_t add_surround_joints(const FdemSettings& s, const std::vector<uint8_t>& surround, Model& m) {
  if (!s.jointed || !s.mesh.jointed_surround) return -1;
  const JointSettings& js = s.joints;
  const double e = s.material.youngs_modulus;  // the Macro block (= the library's Macro row)
  const JointProps row{kSurroundStrength, kSurroundStrength * (1.0 + js.tan_phi), js.tan_phi, js.g_ic,
                       js.g_iic, js.normal_penalty_factor * e, js.tangential_penalty_factor * e};
  validate_joint_props(row, "fdem.mesh.surround: jointed");
  // Granite rows come in (sound, flaw) pairs read from the index parity: keep the row even.
  if (s.granite_enabled && m.joint_props.size() % 2 == 1) m.joint_props.push_back(m.joint_props.back());
  const int32_t r = static_cast<int32_t>(m.joint_props.size());
  m.joint_props.push_back(row);
  if (s.granite_enabled) m.joint_props.push_back(row);
  const auto& jt = m.topo.joint_tets;
  m.joint_prop.resize(jt.size() / 2, 0);
  for (size_t j = 0; j < jt.size() / 2; ++j)
    if (surround[jt[2 * j]] && surround[jt[2 * j + 1]]) m.joint_prop[j] = r;
  const SurroundCounts c = count_surround(s, m);
  common::log_info("fdem") << "surround: jointed, " << c.tets << " of " << c.model_tets
                           << " tets outside fdem.mesh.fracturable are discrete with " << c.joints
                           << " unbreakable joints (" << c.model_joints - c.joints << " zone and interface joints; "
                           << c.model_nodes << " nodes, " << c.model_joints << " joints in all)";
  return r;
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
// law); say how many joints exceed it (each its own row's) at the most compressive confinement.
// The unbreakable surround rows (from `first_skipped` on, -1 = none) never soften: not counted.
void log_brittle_joints(const Model& m, const FdemSettings& s, int32_t first_skipped) {
  double sn_min = 0.0;
  if (s.loads.has_confinement)
    for (double c : s.loads.confinement) sn_min = std::min(sn_min, -c);
  const size_t rows = first_skipped >= 0 ? static_cast<size_t>(first_skipped) : m.joint_props.size();
  std::vector<double> crit(m.joint_props.size(), 1e300);
  for (size_t k = 0; k < rows; ++k) crit[k] = joint_critical_length(m.joint_props[k], sn_min);
  int32_t over = 0;
  double hmax = 0.0;
  for (size_t j = 0; j < m.joint_h.size(); ++j) {
    if (m.joint_prop[j] >= static_cast<int32_t>(rows)) continue;
    over += m.joint_h[j] > crit[m.joint_prop[j]];
    hmax = std::max(hmax, m.joint_h[j]);
  }
  auto line = over > 0 ? common::log_warn("fdem") : common::log_info("fdem");
  line << "joint critical length " << *std::min_element(crit.begin(), crit.begin() + static_cast<std::ptrdiff_t>(rows))
       << " m (smallest over the joint rows; exact fracture energy below it, at sigma_n >= " << sn_min
       << " Pa); " << over << " of " << m.joint_h.size() << " joints are longer than their row's (largest h "
       << hmax << " m) and behave brittle";
}

// The jet field seen from a frame moved by (dx, dy): its axis lands on the targeted location.
// The buffer grows once per load size (the field is called with the same n every step).
PressureField shifted_field(const PressureField& f, double dx, double dy) {
  if (!f || (dx == 0.0 && dy == 0.0)) return f;
  auto buf = std::make_shared<std::vector<double>>();
  return [f, dx, dy, buf](const double* xyz, std::size_t n, double t, double* p) {
    if (buf->size() < 3 * n) buf->resize(3 * n);
    double* y = buf->data();
    for (std::size_t i = 0; i < n; ++i) {
      y[3 * i] = xyz[3 * i] - dx;
      y[3 * i + 1] = xyz[3 * i + 1] - dy;
      y[3 * i + 2] = xyz[3 * i + 2];
    }
    f(y, n, t, p);
  };
}

// Joint rows in sound/flaw pairs (2k, 2k + 1), one pair per (library row, penalty modulus).
void set_granite_joint_props(const FdemSettings& s, const GraniteModel& g, Model& m) {
  const auto& jt = m.topo.joint_tets;
  const auto& rows = g.rows;
  std::vector<int32_t> sound(rows.rows.size());
  std::iota(sound.begin(), sound.end(), 0);
  for (size_t r = 0; r < rows.rows.size(); ++r)
    if (rows.flaw_row[r] >= 0) sound[rows.flaw_row[r]] = static_cast<int32_t>(r);
  const double pn = s.joints.normal_penalty_factor, pt = s.joints.tangential_penalty_factor;
  std::map<std::pair<int32_t, double>, int32_t> pair_of;
  m.joint_props.clear();
  m.joint_prop.assign(jt.size() / 2, 0);
  for (size_t j = 0; j < jt.size() / 2; ++j) {
    const int32_t base = sound[g.joints.row[j]];
    const double e = std::max(g.tets.youngs_modulus[jt[2 * j]], g.tets.youngs_modulus[jt[2 * j + 1]]);
    auto [it, added] = pair_of.try_emplace({base, e}, static_cast<int32_t>(m.joint_props.size() / 2));
    if (added) {
      const int32_t flaw = rows.flaw_row[base] >= 0 ? rows.flaw_row[base] : base;
      m.joint_props.push_back(to_joint_props(rows.rows[base], e, pn, pt));
      m.joint_props.push_back(to_joint_props(rows.rows[flaw], e, pn, pt));
      validate_joint_props(m.joint_props.back(), cat("fdem.granite joint row \"", rows.names[flaw], "\""));
    }
    m.joint_prop[j] = 2 * it->second + (g.joints.flaw[j] ? 1 : 0);
  }
}

// Legends of the integer arrays in the .vtu files, and the jet placement, as YAML.
std::string granite_legends(const FdemSettings& s, const GraniteBuild& b) {
  std::ostringstream os;
  os.precision(9);
  os << "jet_axis_m: [" << b.jet_axis[0] << ", " << b.jet_axis[1] << "]\njet_offset_m: [" << b.jet_offset[0]
     << ", " << b.jet_offset[1] << "]  # shift from the boundary table's axis\n"
     << "vtu_legend:\n  material: {0: macro";
  const auto& lib = s.granite.library;
  for (size_t k = 0; k < lib.minerals.size(); ++k) os << ", " << k + 1 << ": " << lib.minerals[k].name;
  os << "}\n  mineral: {-1: macro";
  for (size_t k = 0; k < lib.minerals.size(); ++k) os << ", " << k << ": " << lib.minerals[k].name;
  os << "}\n  zone: {0: microstructure, 1: macro_jointed, 2: continuum}\n  role: {";
  for (int r = 0; r < kJointRoleCount; ++r) os << (r ? ", " : "") << r << ": " << joint_role_name(static_cast<JointRole>(r));
  os << "}\n  flaw: {0: sound, 1: flaw}\n";
  return os.str();
}

// The flaws as the water would see them if every flaw broke and nothing else: how many the
// top surface reaches through flaws alone and how deep, against the microstructure region's
// depth (docs/fdem.md, "Flaw network"). Logged and returned as a granite.yaml block.
std::string flaw_network(const Model& m, const GraniteModel& g, const GraniteSettings& gs) {
  const Topology& t = m.topo;
  std::vector<int32_t> flaws;
  for (size_t j = 0; j < g.joints.flaw.size(); ++j)
    if (g.joints.flaw[j]) flaws.push_back(static_cast<int32_t>(j));
  const JointReach r =
      reachable_joints(surface_of(t), t.tet_count(), named_face_set(t, "zmax"), flaws, t.x0);
  const double fraction = flaws.empty() ? 0.0 : static_cast<double>(r.joints) / static_cast<double>(flaws.size());
  const double region = gs.microstructure.region.hi[2] - gs.microstructure.region.lo[2];
  common::log_info("granite") << "flaw network: " << r.joints << " of " << flaws.size() << " flaws ("
                              << std::round(1e3 * fraction) / 10.0 << " %) reachable from the top surface through "
                              << "flaws alone, down to " << std::round(1e5 * r.depth) / 100.0
                              << " mm (microstructure region " << std::round(1e5 * region) / 100.0 << " mm deep)";
  std::ostringstream os;
  os.precision(9);
  os << "flaw_network:  # the water's reach if every flaw broke and nothing else\n  flaws: " << flaws.size()
     << "\n  reachable: " << r.joints << "\n  reachable_fraction: " << fraction << "\n  depth_m: " << r.depth
     << "\n  region_depth_m: " << region << "\n";
  return os.str();
}

// Per-tet mineral properties, per-joint role/flaw rows and the jet placement from fdem.granite.
void apply_granite(const FdemSettings& s, Model& m, GraniteBuild& b) {
  std::vector<double> centroids, volumes;
  tet_centroids_and_volumes(m.topo.x0, m.topo.tet_nodes, centroids, volumes);
  const GraniteModel g = build_granite_model(s.granite, centroids, m.topo.joint_tets, volumes);
  const auto& lib = s.granite.library;
  for (const auto& row : lib.minerals) {
    m.laws.push_back(make_tet_law(row.solid.density, row.solid.youngs_modulus, row.solid.poisson_ratio));
    m.damping_ratio.push_back(s.material.damping_ratio);
  }
  m.tet_material.resize(g.tets.mineral.size());
  int32_t continuum = 0;
  for (size_t t = 0; t < g.tets.mineral.size(); ++t) {
    m.tet_material[t] = g.tets.mineral[t] + 1;
    continuum += g.tet_grain[t] >= 0 && m.topo.tet_zone[t] == static_cast<uint8_t>(Zone::Continuum);
  }
  m.tet_grain = g.tet_grain;
  if (continuum > 0)
    common::log_warn("granite") << continuum << " microstructure tets lie in the continuum zone (outside "
                                << "fdem.mesh.fracturable): their grain boundaries carry no joints";
  set_granite_joint_props(s, g, m);
  b.enabled = true;
  b.jet_axis[0] = g.jet.x;
  b.jet_axis[1] = g.jet.y;
  if (s.loads.jet) {
    b.jet_offset[0] = g.jet.x - s.crater.path_origin[0];
    b.jet_offset[1] = g.jet.y - s.crater.path_origin[1];
  }
  b.summary = granite_summary(g, s.granite) + flaw_network(m, g, s.granite) + granite_legends(s, b);
  common::log_info("granite") << "microstructure of fdem.granite:\n" << b.summary;
}

}  // namespace

Model build_model(const FdemSettings& s, const TetMesh& mesh, const PressureField& jet, GraniteBuild* granite) {
  Model m;
  const std::vector<uint8_t> surround = surround_tets(s, mesh.x, mesh.tets);
  m.topo = build_topology(mesh, zones(s, surround));
  const MaterialSettings& ms = s.material;
  m.laws = {make_tet_law(ms.density, ms.youngs_modulus, ms.poisson_ratio)};
  m.damping_ratio = {ms.damping_ratio};
  const JointSettings& js = s.joints;
  m.joint_props = {{js.tensile_strength, js.cohesion, js.tan_phi, js.g_ic, js.g_iic,
                    js.normal_penalty_factor * ms.youngs_modulus,
                    js.tangential_penalty_factor * ms.youngs_modulus}};
  if (s.jointed) validate_joint_props(m.joint_props[0], "fdem.joints");
  GraniteBuild local;
  GraniteBuild& gb = granite ? *granite : local;
  gb = GraniteBuild{};
  if (s.granite_enabled) apply_granite(s, m, gb);
  const int32_t surround_row = add_surround_joints(s, surround, m);
  // Mass scaling changes inertia only: every later use of rho (masses, stable step, damping
  // coefficients, contact step) sees the scaled density, and gravity is divided by the factor
  // so that scaled mass x scaled gravity stays the true weight.
  for (auto& law : m.laws) law.rho *= s.mass_scaling;
  for (int d = 0; d < 3; ++d) m.gravity[d] = s.loads.gravity[d] / s.mass_scaling;
  add_loads(s, shifted_field(jet, gb.jet_offset[0], gb.jet_offset[1]), m);
  finish_model(m);
  if (s.jointed) log_brittle_joints(m, s, surround_row);
  for (const auto& c : s.loads.constraints) {
    uint8_t mask = 0;
    for (char ch : c.components) mask |= static_cast<uint8_t>(1u << (ch - 'x'));
    for (int32_t n : nodes_of_faces(m.topo, named_face_set(m.topo, c.faces))) m.fixed[n] |= mask;
  }
  std::vector<int32_t> absorbing;
  for (const auto& f : s.loads.absorbing) {
    const std::vector<int32_t> set = named_face_set(m.topo, f);
    absorbing.insert(absorbing.end(), set.begin(), set.end());
  }
  if (!absorbing.empty()) m.absorbing = make_absorbing_faces(m.topo, m.laws, m.tet_material, std::move(absorbing));
  return m;
}

SurroundCounts count_surround(const FdemSettings& s, const Model& m) {
  const Topology& topo = m.topo;
  SurroundCounts c;
  c.model_tets = topo.tet_count();
  c.model_nodes = topo.n_nodes;
  c.model_joints = topo.joint_count();
  if (!s.mesh.has_fracturable_box || !s.jointed) {
    c.kind = "none";  // no joints: every tet is continuum, there is no zone to surround
    return c;
  }
  c.kind = s.mesh.jointed_surround ? "jointed" : "continuum";
  const std::vector<uint8_t> surround = surround_tets(s, topo.x0, topo.tet_nodes);
  std::vector<uint8_t> node_in(static_cast<size_t>(topo.n_nodes), 0);
  for (size_t t = 0; t < surround.size(); ++t) {
    if (!surround[t]) continue;
    ++c.tets;
    for (int a = 0; a < 4; ++a) node_in[static_cast<size_t>(topo.tet_nodes[4 * t + a])] = 1;
  }
  for (uint8_t o : node_in) c.nodes += o;
  for (size_t j = 0; j < topo.joint_tets.size() / 2; ++j) {
    const auto* jt = &topo.joint_tets[2 * j];
    const int in = surround[static_cast<size_t>(jt[0])] + surround[static_cast<size_t>(jt[1])];
    c.joints += in == 2;
    c.interface_joints += in == 1;
  }
  return c;
}

std::vector<int32_t> tet_zone_labels(const Model& m) {
  std::vector<int32_t> z(m.topo.tet_count());
  for (int32_t t = 0; t < m.topo.tet_count(); ++t)
    z[t] = m.tet_grain[t] >= 0 ? 0 : m.topo.tet_zone[t] == static_cast<uint8_t>(Zone::Continuum) ? 2 : 1;
  return z;
}

std::vector<int32_t> tet_mineral_labels(const Model& m) {
  std::vector<int32_t> k(m.topo.tet_count());
  for (int32_t t = 0; t < m.topo.tet_count(); ++t) k[t] = m.tet_grain[t] >= 0 ? m.tet_material[t] - 1 : -1;
  return k;
}

std::vector<uint8_t> joint_role_labels(const Model& m) {
  const auto& jt = m.topo.joint_tets;
  std::vector<uint8_t> r(jt.size() / 2);
  for (size_t j = 0; j < r.size(); ++j) {
    const int32_t a = jt[2 * j], b = jt[2 * j + 1], ga = m.tet_grain[a], gb = m.tet_grain[b];
    JointRole role = JointRole::Macro;
    if (ga >= 0 && gb >= 0)
      role = ga == gb                                    ? JointRole::IntraGrain
             : m.tet_material[a] == m.tet_material[b] ? JointRole::SameMineralBoundary
                                                        : JointRole::GrainBoundary;
    else if (ga >= 0 || gb >= 0)
      role = JointRole::Interface;
    r[j] = static_cast<uint8_t>(role);
  }
  return r;
}

std::vector<uint8_t> joint_flaw_labels(const Model& m, const std::vector<uint8_t>& roles) {
  std::vector<uint8_t> f(roles.size());
  for (size_t j = 0; j < f.size(); ++j)
    f[j] = is_microstructure_role(static_cast<JointRole>(roles[j])) && (m.joint_prop[j] & 1) ? 1 : 0;
  return f;
}

void shift_crater_path(FdemSettings& s, const GraniteBuild& g) {
  s.crater.path_origin[0] += g.jet_offset[0];
  s.crater.path_origin[1] += g.jet_offset[1];
}

std::string write_granite_yaml(const std::filesystem::path& out_dir, const GraniteBuild& g) {
  if (!g.enabled) return "";
  std::filesystem::create_directories(out_dir);
  common::write_file_atomic(out_dir / "granite.yaml", "# fdem.granite as realised (model_builder.hpp)\n" + g.summary);
  return "granite.yaml";
}

}  // namespace jetgroove::fdem
