// The `fdem:` block declarations and parser (see settings.hpp).
#include "fdem/settings.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "common/log.hpp"
#include "fdem/joints/joint_element.hpp"

namespace jetgroove::fdem {

using common::KeySpec;

namespace {

KeySpec mesh_schema() {
  return KeySpec::map(
      "mesh", "tetrahedral mesh",
      {KeySpec::choice("source", {"box", "disc", "file"}, "generate a box or disc with gmsh, or read a .msh"),
       KeySpec::string("file", "gmsh .msh file (source: file), relative to the case file").optional(),
       KeySpec::number_list("domain", "m", "box [xmin, ymin, zmin, xmax, ymax, zmax]; the rock surface is z = zmax = 0 for a jet").length(6).optional(),
       KeySpec::number("h_coarse", "m", "element size outside the refined zone (box)").positive().optional(),
       KeySpec::number_list("refined", "m", "refined box [xmin, ymin, zmin, xmax, ymax, zmax]").length(6).optional(),
       KeySpec::number("h_fine", "m", "element size in the refined box").positive().optional(),
       KeySpec::number("transition", "m", "width of the size transition around the refined box").non_negative().def("0"),
       KeySpec::number("disc_radius", "m", "disc radius (source: disc)").positive().optional(),
       KeySpec::number("disc_thickness", "m", "disc thickness (source: disc)").positive().optional(),
       KeySpec::number("disc_h", "m", "disc element size (source: disc)").positive().optional(),
       KeySpec::number("min_quality", "", "reject tets whose shape quality 6 sqrt(2) V / l_rms^3 is below this").min(0.0, true).max(1.0).def("0.05"),
       KeySpec::number_list("fracturable", "m", "box [xmin, ymin, zmin, xmax, ymax, zmax] of the fracturable zone (tets by centroid); absent = everything").length(6).optional(),
       KeySpec::choice("surround", {"continuum", "jointed"}, "tets outside `fracturable`: continuum (shared nodes) or jointed (discrete, joints that never break, Macro penalties)").def("continuum")});
}

KeySpec material_schema() {
  return KeySpec::map(
      "material", "homogeneous rock (tetrahedra)",
      {KeySpec::number("density", "kg/m3", "density rho").positive(),
       KeySpec::number("youngs_modulus", "Pa", "Young's modulus E").positive(),
       KeySpec::number("poisson_ratio", "", "Poisson's ratio nu").min(-1.0, true).max(0.5, true),
       KeySpec::number("damping_ratio", "", "Munjiza viscous damping as a fraction of 2 h sqrt(E rho)").fraction().def("0")});
}

KeySpec joints_schema() {
  return KeySpec::map(
      "joints", "joint law of the homogeneous rock (docs/fdem.md, Joint law)",
      {KeySpec::boolean("enabled", "joints in the fracturable zone (false: pure continuum)").def("true"),
       KeySpec::number("tensile_strength", "Pa", "tensile strength T").positive(),
       KeySpec::number("cohesion", "Pa", "cohesion c").positive(),
       KeySpec::number("tan_phi", "", "friction coefficient tan(phi)").non_negative(),
       KeySpec::number("g_ic", "N/m", "mode I fracture energy").positive(),
       KeySpec::number("g_iic", "N/m", "mode II fracture energy").positive(),
       KeySpec::number("normal_penalty_factor", "", "p_n / E: compliance ~E/p per interface vs step ~sqrt(E/p)").positive().def("10"),
       KeySpec::number("tangential_penalty_factor", "", "p_t / E").positive().def("10"),
       KeySpec::integer("screen_interval", "steps between bound-based screens of the joints' strength check (0 = off; docs/fdem.md Performance)").min(0).def("0")});
}

KeySpec time_schema() {
  return KeySpec::map(
      "time", "time integration",
      {KeySpec::number("end_time", "s", "simulated time of the loading phase").positive(),
       KeySpec::number("safety_factor", "", "multiplies the stable step estimate").positive().def("1"),
       KeySpec::number("mass_scaling", "", "multiplies every density for inertia only (>= 1; the step grows with its square root, gravity keeps the true weight)").min(1).def("1"),
       KeySpec::integer("audit_interval", "steps between energy audits").min(1).def("100"),
       KeySpec::number("audit_tolerance", "", "stop if |energy residual| exceeds this fraction of the energy scale").positive().def("0.02"),
       KeySpec::number("mass_damping", "1/s", "mass-proportional damping during loading").non_negative().def("0"),
       KeySpec::number("thermo_interval", "s", "wall time between thermo lines").positive().def("10"),
       KeySpec::integer("finite_check_interval", "steps between non-finite checks of positions and velocities (0 = off; 1 names the kernel exactly)").min(0).def("1"),
       KeySpec::map("early_stop", "end the loading phase once the crater has converged (no new broken joint and no removed fragment for a window of simulated time)",
                    {KeySpec::boolean("enabled", "switch the early stop on").def("false"),
                     KeySpec::number("window", "s", "simulated time without a new broken joint or removed fragment").positive().def("5e-6"),
                     KeySpec::number("min_time", "s", "never stop before this time (e.g. the end of the jet's rise)").non_negative().def("0")}).def("{}"),
       KeySpec::map("fast_forward", "with crack filling: once the loads are steady and the rock quiet for a window (no new broken joint, removal or wetted face), jump the clock to the next crack's filling (docs/fdem.md Fast forward)",
                    {KeySpec::boolean("enabled", "switch the fast forward on").def("false"),
                     KeySpec::number("window", "s", "quiet simulated time before a jump").positive().def("5e-6"),
                     KeySpec::number("min_jump", "s", "jump only when the next crack is full at least this far ahead").positive().def("1e-6")}).def("{}")});
}

// fdem.checkpoint (reliability helper): checkpoints of the loading phase.
KeySpec checkpoint_schema() {
  return KeySpec::map(
      "checkpoint", "HDF5 checkpoints of the loading phase in <stage dir>/checkpoints; a rerun resumes from the newest (docs/reliability.md)",
      {KeySpec::boolean("enabled", "write checkpoints").def("true"),
       KeySpec::integer("interval_steps", "steps between checkpoints (0 = by wall time only)").min(0).def("0"),
       KeySpec::number("wall_interval", "s", "wall time between checkpoints (0 = by steps only)").non_negative().def("600")})
      .def("{}");
}

KeySpec equilibrium_schema() {
  return KeySpec::map(
      "equilibrium", "damped phase under confinement, gravity and Pb before the jet",
      {KeySpec::boolean("enabled", "run the phase").def("true"),
       KeySpec::number("damping", "1/s", "mass damping; 0 = critical for the model's fundamental mode").non_negative().def("0"),
       KeySpec::number("ke_tolerance", "", "stop when KE < this x stored elastic energy").positive().def("1e-6"),
       KeySpec::number("min_time", "s", "minimum damped time").non_negative().def("0"),
       KeySpec::number("max_time", "s", "fail if not reached after this damped time").positive().def("1e-3")})
      .def("{}");
}

KeySpec loads_schema() {
  const auto& faces = face_set_names();
  return KeySpec::map(
      "loads", "loads and constraints; face sets are the bounding-box planes",
      {KeySpec::number_list("gravity", "m/s2", "gravity vector").length(3).def("[0, 0, -9.81]"),
       KeySpec::map_list("constraints", "fixed displacement components on face sets",
                         {KeySpec::choice("faces", faces, "face set"),
                          KeySpec::string("components", "subset of xyz held fixed").def("xyz")}),
       KeySpec::number_list("confinement", "Pa", "[sigma_x, sigma_y, sigma_z], compression positive, on xmin/xmax, ymin/ymax, zmin").length(3).optional(),
       KeySpec::boolean("jet", "apply Pb + the jet increment of coupling/boundary_table.h5 on zmax"),
       KeySpec::map_list("pressures", "extra uniform pressures",
                         {KeySpec::choice("faces", faces, "face set"),
                          KeySpec::number("pressure", "Pa", "pressure, compression positive"),
                          KeySpec::number_list("times", "s", "time function abscissae").optional(),
                          KeySpec::number_list("factors", "", "time function values").optional()})
           .optional(),
       KeySpec::string_list("absorbing", "face sets with a viscous absorbing boundary (dashpots rho c_p normal, rho c_s tangential, of each face's tet: waves leave instead of reflecting; docs/fdem.md Loads)").def("[]")});
}

constexpr std::string_view kTetOutputFields[] = {"displacement", "velocity", "stress", "von_mises",
                                                 "damage", "material", "grain", "mineral", "zone"};

KeySpec output_schema() {
  return KeySpec::map("output", "result files",
                      {KeySpec::number("vtu_interval", "s", "simulated time between .vtu frames (0 = first and last)").non_negative().def("0"),
                       KeySpec::string("prefix", "file name prefix").def("fdem"),
                       KeySpec::number("crater_interval", "s", "simulated time between crater.csv rows (0 = a row at every fragment removal)").non_negative().def("0"),
                       KeySpec::string_list("fields", "tet arrays in the .vtu frames: any of displacement, velocity, stress, von_mises, damage, material, grain, mineral, zone ([] = all)").def("[]"),
                       KeySpec::boolean("joints", "write the joint surface series <prefix>_joints_*.vtu").def("true")})
      .def("{}");
}

OutputSelection parse_output_selection(const common::ConfigView& o) {
  OutputSelection sel{o.strings("fields"), o.boolean("joints")};
  for (const std::string& f : sel.tet_fields) {
    const auto known = tet_output_fields();
    if (std::find(known.begin(), known.end(), f) != known.end()) continue;
    std::string valid;
    for (std::string_view k : known) valid += (valid.empty() ? "" : ", ") + std::string(k);
    o.fail("fields", common::cat("unknown output field \"", f, "\"; valid fields: ", valid));
  }
  return sel;
}

Box3 box_of(const std::vector<double>& v) {
  Box3 b;
  for (int k = 0; k < 3; ++k) {
    b.lo[k] = v[k];
    b.hi[k] = v[k + 3];
  }
  return b;
}

void check_box(const common::ConfigView& v, const char* key) {
  if (!v.has(key)) return;
  const auto& b = v.numbers(key);
  for (int k = 0; k < 3; ++k)
    if (!(b[k + 3] > b[k])) v.fail(key, "expected [xmin, ymin, zmin, xmax, ymax, zmax] with max > min");
}

MeshSettings parse_mesh(const common::ConfigView& v) {
  MeshSettings m;
  const std::string& src = v.string("source");
  m.min_quality = v.number("min_quality");
  check_box(v, "domain");
  check_box(v, "refined");
  check_box(v, "fracturable");
  if (v.has("fracturable")) {
    m.has_fracturable_box = true;
    m.fracturable = box_of(v.numbers("fracturable"));
  }
  m.jointed_surround = v.string("surround") == "jointed";
  auto need = [&](const char* key) {
    if (!v.has(key)) v.fail("source", std::string("source ") + src + " needs mesh." + key);
  };
  if (src == "box") {
    m.source = MeshSource::Box;
    need("domain");
    need("h_coarse");
    m.box.domain = box_of(v.numbers("domain"));
    m.box.h_coarse = v.number("h_coarse");
    m.box.transition = v.number("transition");
    if (v.has("refined")) {
      need("h_fine");
      m.box.refined = box_of(v.numbers("refined"));
      m.box.h_fine = v.number("h_fine");
    }
  } else if (src == "disc") {
    m.source = MeshSource::Disc;
    need("disc_radius");
    need("disc_thickness");
    need("disc_h");
    m.disc = {v.number("disc_radius"), v.number("disc_thickness"), v.number("disc_h")};
  } else {
    m.source = MeshSource::File;
    need("file");
    m.file = v.string("file");
    const std::filesystem::path base = v.loc("file").file;
    if (m.file.is_relative() && !base.empty()) m.file = base.parent_path() / m.file;
  }
  return m;
}

LoadSettings parse_loads(const common::ConfigView& v) {
  LoadSettings l;
  const auto& g = v.numbers("gravity");
  std::copy(g.begin(), g.end(), l.gravity.begin());
  for (const auto& c : v.maps("constraints")) {
    const std::string& comp = c.string("components");
    if (comp.empty() || comp.find_first_not_of("xyz") != std::string::npos)
      c.fail("components", "expected a non-empty subset of \"xyz\"");
    l.constraints.push_back({c.string("faces"), comp});
  }
  if (v.has("confinement")) {
    l.has_confinement = true;
    const auto& s = v.numbers("confinement");
    std::copy(s.begin(), s.end(), l.confinement.begin());
  }
  l.jet = v.boolean("jet");
  if (v.has("pressures"))
    for (const auto& p : v.maps("pressures")) {
      PressureSettings ps{p.string("faces"), p.number("pressure"), {}, {}};
      if (p.has("times") != p.has("factors")) p.fail("times", "times and factors go together");
      if (p.has("times")) {
        ps.times = p.numbers("times");
        ps.factors = p.numbers("factors");
        if (ps.times.size() != ps.factors.size() || ps.times.empty())
          p.fail("factors", "expected as many factors as times");
        for (size_t i = 1; i < ps.times.size(); ++i)
          if (!(ps.times[i] > ps.times[i - 1])) p.fail("times", "expected strictly increasing times");
      }
      l.pressures.push_back(ps);
    }
  l.absorbing = v.strings("absorbing");
  const auto& names = face_set_names();
  for (const auto& f : l.absorbing)
    if (std::find(names.begin(), names.end(), f) == names.end()) {
      std::string expected;
      for (const auto& n : names) expected += (expected.empty() ? "" : ", ") + n;
      v.fail("absorbing", "unknown face set \"" + f + "\": expected some of " + expected);
    }
  return l;
}

// fdem.granite: the microstructure needs joints, and the Macro block (fdem.material, fdem.joints)
// is the material library's Macro row, so the two cannot disagree.
void parse_granite_block(const common::ConfigView& v, FdemSettings& s) {
  const common::ConfigView g = v.map("granite");
  s.granite_enabled = true;
  s.granite = parse_granite(g, g.loc("material_file").file);
  if (!s.jointed) v.map("joints").fail("enabled", "fdem.granite needs joints (joints.enabled: true)");
  const SolidRow& ms = s.granite.library.macro_solid;
  const JointRow& mj = s.granite.library.macro_joint;
  const std::pair<const char*, std::array<double, 2>> mat[] = {
      {"density", {s.material.density, ms.density}},
      {"youngs_modulus", {s.material.youngs_modulus, ms.youngs_modulus}},
      {"poisson_ratio", {s.material.poisson_ratio, ms.poisson_ratio}}};
  const std::pair<const char*, std::array<double, 2>> jnt[] = {
      {"tensile_strength", {s.joints.tensile_strength, mj.tensile_strength}},
      {"cohesion", {s.joints.cohesion, mj.cohesion}}, {"tan_phi", {s.joints.tan_phi, mj.tan_phi}},
      {"g_ic", {s.joints.g_ic, mj.g_ic}}, {"g_iic", {s.joints.g_iic, mj.g_iic}}};
  auto check = [&](const common::ConfigView& block, const char* key, std::array<double, 2> a) {
    if (std::abs(a[0] - a[1]) > 1e-9 * std::abs(a[1]))
      block.fail(key, common::cat("with fdem.granite this is the Macro block: expected the Macro row of ",
                                  s.granite.material_file.string(), " (", a[1], "), got ", a[0]));
  };
  for (const auto& [key, a] : mat) check(v.map("material"), key, a);
  for (const auto& [key, a] : jnt) check(v.map("joints"), key, a);
  const GrainBox& r = s.granite.microstructure.region;
  if (s.mesh.source == MeshSource::Box) {
    const Box3& d = s.mesh.box.domain;
    for (int k = 0; k < 3; ++k)
      if (r.lo[k] < d.lo[k] - 1e-12 || r.hi[k] > d.hi[k] + 1e-12)
        g.map("region").fail("size", "expected the microstructure region inside fdem.mesh.domain");
    if (s.loads.jet && std::abs(r.hi[2] - d.hi[2]) > 1e-9 * (d.hi[2] - d.lo[2]))
      g.map("region").fail("center", common::cat("with loads.jet the region's top face is the jetted surface: "
                                                 "expected its top at z = ", d.hi[2], " m, got ", r.hi[2], " m"));
  }
}

}  // namespace

std::span<const std::string_view> tet_output_fields() { return kTetOutputFields; }

bool OutputSelection::wants(std::string_view field) const {
  return tet_fields.empty() || std::find(tet_fields.begin(), tet_fields.end(), field) != tet_fields.end();
}

KeySpec fdem_schema() {
  return KeySpec::map("fdem", "FDEM solid stage (docs/fdem.md)",
                      {mesh_schema(), material_schema(), joints_schema(), time_schema(),
                       equilibrium_schema(), loads_schema(), output_schema(), checkpoint_schema(),
                       fracture_schema().optional(),
                       granite_schema().optional(),
                       KeySpec::map("contact", "contact between tets with free faces (penalties and friction from fdem.fracture)",
                                    {KeySpec::boolean("enabled", "switch contact on (needs fdem.fracture)").def("false"),
                                     KeySpec::choice("candidates", {"free_faces", "all"}, "tets in the detection: free_faces (with a free face) or all (every fracturable tet not removed; for measuring the free-face skip); only with enabled: true").def("free_faces"),
                                     KeySpec::boolean("skip_apart", "skip the pairs provably still apart since they were last evaluated (a plane separated them by more than their nodes can have moved since; the same forces; false only to measure what it saves); only with enabled: true").def("true")})
                           .def("{}")});
}

FdemSettings parse_fdem_settings(const common::ConfigView& v) {
  FdemSettings s;
  s.mesh = parse_mesh(v.map("mesh"));
  const auto mat = v.map("material");
  s.material = {mat.number("density"), mat.number("youngs_modulus"), mat.number("poisson_ratio"),
                mat.number("damping_ratio")};
  const auto j = v.map("joints");
  s.jointed = j.boolean("enabled");
  s.joints = {j.number("tensile_strength"), j.number("cohesion"), j.number("tan_phi"),
              j.number("g_ic"), j.number("g_iic"), j.number("normal_penalty_factor"),
              j.number("tangential_penalty_factor")};
  s.solver.joint_screen_interval = static_cast<int>(j.integer("screen_interval"));
  if (s.joints.cohesion <= s.joints.tensile_strength * s.joints.tan_phi)
    j.fail("cohesion", "expected c > T tan(phi) so that the shear strength at the tension "
                       "cut-off stays positive");
  const auto t = v.map("time");
  s.end_time = t.number("end_time");
  s.solver.safety_factor = t.number("safety_factor");
  s.mass_scaling = t.number("mass_scaling");
  s.solver.audit_interval = static_cast<int>(t.integer("audit_interval"));
  s.solver.audit_tolerance = t.number("audit_tolerance");
  s.solver.mass_damping = t.number("mass_damping");
  s.solver.thermo_interval = t.number("thermo_interval");
  s.solver.finite_check_interval = static_cast<int>(t.integer("finite_check_interval"));
  const auto es = t.map("early_stop");
  s.early_stop = {es.boolean("enabled"), es.number("window"), es.number("min_time")};
  const auto ff = t.map("fast_forward");
  s.fast_forward = {ff.boolean("enabled"), ff.number("window"), ff.number("min_jump")};
  const auto e = v.map("equilibrium");
  s.equilibrium = {e.boolean("enabled"), e.number("damping"), e.number("ke_tolerance"),
                   e.number("max_time"), e.number("min_time")};
  s.loads = parse_loads(v.map("loads"));
  if (s.loads.jet && s.mesh.source == MeshSource::Box && s.mesh.box.domain.hi[2] != 0.0)
    v.map("mesh").fail("domain", "with loads.jet the rock surface must be at z = zmax = 0 "
                                 "(the boundary table's frame)");
  const auto o = v.map("output");
  s.output = {o.number("vtu_interval"), o.string("prefix"), o.number("crater_interval"),
              parse_output_selection(o)};
  const auto ck = v.map("checkpoint");
  s.checkpoint = {ck.boolean("enabled"), ck.integer("interval_steps"), ck.number("wall_interval")};
  s.contact = v.map("contact").boolean("enabled");
  if (s.contact && !v.has("fracture"))
    v.map("contact").fail("enabled", "contact needs the fdem.fracture block (penalties, friction)");
  if (v.has("fracture")) {
    s.fracture_enabled = true;
    s.fracture = parse_fracture_settings(v.map("fracture"));
    s.crater.profile_bins = s.fracture.profile_bins;
    if (!s.loads.jet)
      v.map("fracture").fail("removal_policy", "fdem.fracture needs loads.jet: the jet load is "
                                               "the water on the wetted surface");
  }
  // A key that cannot act is refused, as granite's jet_target x, y without location: explicit.
  const auto contact = v.map("contact");
  for (const char* key : {"candidates", "skip_apart"})
    if (!s.contact && !contact.value(key).defaulted)
      contact.fail(key, "has no effect with contact off (fdem.contact.enabled is false): "
                        "remove it or set enabled: true");
  s.fracture.all_contact_candidates = contact.string("candidates") == "all";
  s.fracture.skip_apart_contacts = contact.boolean("skip_apart");
  if (v.has("granite")) parse_granite_block(v, s);
  return s;
}

}  // namespace jetgroove::fdem
