// Declaration and parsing of the `cfd:` case block.
#include "cfd/cfd_settings.hpp"

#include <sstream>

#include "common/log.hpp"

namespace jetgroove::cfd {
using common::KeySpec;

int CfdSettings::cells_per_radius() const {
  const int factor = mesh_level == "coarse" ? 1 : mesh_level == "medium" ? 2 : 4;
  return coarse_cells_per_radius * factor;
}

namespace {

KeySpec residual_schema() {
  return KeySpec::map(
             "residual_targets", "SIMPLE stops once every initial residual stays below these",
             {KeySpec::number("p", "", "pressure initial residual").positive().def("1e-4"),
              KeySpec::number("U", "", "Ux, Uy initial residuals (Uz, out of the wedge plane, is "
                                       "noise on a zero field and is not checked)")
                  .positive()
                  .def("1e-3"),
              KeySpec::number("turbulence", "", "k, omega / epsilon initial residuals").positive().def("1e-2")})
      .def("{}");
}

KeySpec relaxation_schema() {
  return KeySpec::map("relaxation", "SIMPLE under-relaxation factors",
                      {KeySpec::number("p", "", "pressure field").min(0, true).max(1).def("0.3"),
                       KeySpec::number("U", "", "momentum equation").min(0, true).max(1).def("0.7"),
                       KeySpec::number("turbulence", "", "turbulence equations").min(0, true).max(1).def("0.7")})
      .def("{}");
}

KeySpec mesh_schema() {
  return KeySpec::map(
             "mesh", "Wedge mesh of the nozzle bore and the nozzle-target gap",
             {KeySpec::choice("level", {"coarse", "medium", "fine"},
                              "each level halves the cell size in both directions")
                  .def("medium"),
              KeySpec::integer("coarse_cells_per_radius", "radial cells across the nozzle radius at the coarse level")
                  .min(2)
                  .def("8"),
              KeySpec::number("axial_aspect", "", "axial / radial cell size in the bore and the gap").positive().def("2"),
              KeySpec::number("radial_growth", "", "cell size ratio between neighbours outward of the nozzle radius")
                  .min(1)
                  .max(1.5)
                  .def("1.08"),
              KeySpec::number("tip_radius", "", "radius of the flat nozzle tip wall, in nozzle diameters").min(0.5, true).def("2"),
              KeySpec::number("outer_radius", "", "far-field radius, in nozzle diameters").min(1).def("10"),
              KeySpec::number("wedge_angle", "", "wedge opening angle [degrees]").positive().max(5).def("1")})
      .def("{}");
}

}  // namespace

KeySpec cfd_schema() {
  return KeySpec::map(
      "cfd", "CFD stage: OpenFOAM submerged-jet runs (or imported profiles) -> pressure_profiles.h5",
      {KeySpec::choice("source", {"openfoam", "import"}, "run OpenFOAM, or import profiles from import_file")
           .def("openfoam"),
       KeySpec::string("import_file", "profile file to import (.csv, .raw, .vtp), relative to the case file")
           .optional(),
       KeySpec::number_list("standoffs", "m", "target standoffs, strictly increasing (source: openfoam)")
           .optional(),
       mesh_schema(),
       KeySpec::choice("turbulence_model", {"kOmegaSST", "realizableKE"}, "RAS model").def("kOmegaSST"),
       KeySpec::number("inlet_intensity", "", "turbulence intensity at the bore inlet").fraction().def("0.05"),
       KeySpec::number("ambient_intensity", "", "turbulence of entrained fluid, as a fraction of the ideal jet speed")
           .fraction()
           .def("0.0005"),
       KeySpec::integer("iterations", "SIMPLE iteration limit").min(1).def("3000"),
       KeySpec::integer("converged_window", "consecutive iterations meeting the targets to stop")
           .min(1)
           .def("100"),
       KeySpec::integer("check_interval",
                        "iterations between convergence checks (fields are written there; a converged run "
                        "ends at the first check that meets the targets, so the result does not depend on timing)")
           .min(1)
           .def("50"),
       KeySpec::number("stagnation_tolerance", "",
                       "largest change of the stagnation-point pressure over the window, relative to dP/rho")
           .positive()
           .def("1e-3"),
       KeySpec::number("force_tolerance", "", "largest relative change (max - min) of the target force over the window")
           .positive()
           .def("1e-3"),
       KeySpec::boolean("require_convergence", "non-convergence within the iteration limit is an error")
           .def("true"),
       residual_schema(), relaxation_schema(),
       KeySpec::number("blowup_residual", "", "an initial residual above this means divergence").positive().def("10"),
       KeySpec::string("openfoam_dir", "WM_PROJECT_DIR given to every OpenFOAM process").def("/usr/share/openfoam"),
       KeySpec::string("openfoam_bin_dir", "directory holding blockMesh, extrudeMesh, checkMesh, simpleFoam")
           .def("/usr/bin")});
}

namespace {

void parse_source(const common::ConfigView& c, CfdSettings& s) {
  s.source = c.string("source") == "import" ? CfdSource::Import : CfdSource::OpenFoam;
  if (s.source == CfdSource::Import) {
    if (!c.has("import_file")) c.fail("source", "source: import needs cfd.import_file (a .csv, .raw or .vtp file)");
    std::filesystem::path f = c.string("import_file");
    const std::filesystem::path case_file = c.loc("import_file").file;
    if (f.is_relative() && !case_file.empty()) f = case_file.parent_path() / f;
    s.import_file = f;
    return;
  }
  if (!c.has("standoffs") || c.numbers("standoffs").empty())
    c.fail("source", "source: openfoam needs cfd.standoffs (a list of lengths, e.g. [3 mm, 4 mm])");
  s.standoffs = c.numbers("standoffs");
  for (std::size_t i = 0; i < s.standoffs.size(); ++i) {
    if (!(s.standoffs[i] > 0)) c.fail("standoffs", common::cat("standoff ", i, " must be positive, got ", s.standoffs[i], " m"));
    if (i > 0 && !(s.standoffs[i] > s.standoffs[i - 1]))
      c.fail("standoffs", common::cat("standoffs must be strictly increasing: ", s.standoffs[i], " m follows ",
                                      s.standoffs[i - 1], " m"));
  }
}

}  // namespace

CfdSettings parse_cfd_settings(const common::ConfigView& c) {
  CfdSettings s;
  parse_source(c, s);
  const common::ConfigView m = c.map("mesh");
  s.mesh_level = m.string("level");
  s.coarse_cells_per_radius = static_cast<int>(m.integer("coarse_cells_per_radius"));
  s.axial_aspect = m.number("axial_aspect");
  s.radial_growth = m.number("radial_growth");
  s.tip_radius = m.number("tip_radius");
  s.outer_radius = m.number("outer_radius");
  s.wedge_angle = m.number("wedge_angle");
  if (s.outer_radius <= s.tip_radius)
    m.fail("outer_radius", common::cat("must exceed tip_radius (", s.tip_radius, " d), got ", s.outer_radius, " d"));
  s.turbulence_model = c.string("turbulence_model");
  s.inlet_intensity = c.number("inlet_intensity");
  s.ambient_intensity = c.number("ambient_intensity");
  s.iterations = static_cast<int>(c.integer("iterations"));
  s.converged_window = static_cast<int>(c.integer("converged_window"));
  s.check_interval = static_cast<int>(c.integer("check_interval"));
  s.stagnation_tolerance = c.number("stagnation_tolerance");
  s.force_tolerance = c.number("force_tolerance");
  s.require_convergence = c.boolean("require_convergence");
  const common::ConfigView r = c.map("residual_targets"), x = c.map("relaxation");
  s.residuals = {r.number("p"), r.number("U"), r.number("turbulence")};
  s.relaxation = {x.number("p"), x.number("U"), x.number("turbulence")};
  s.blowup_residual = c.number("blowup_residual");
  s.openfoam_dir = c.string("openfoam_dir");
  s.openfoam_bin_dir = c.string("openfoam_bin_dir");
  return s;
}

std::string settings_yaml(const CfdSettings& s) {
  std::ostringstream o;
  o.precision(17);
  o << "source: " << (s.source == CfdSource::Import ? "import" : "openfoam") << "\n";
  if (s.source == CfdSource::Import) {
    o << "import_file: \"" << s.import_file.string() << "\"\n";
    return o.str();  // nothing else determines an imported result
  }
  o << "standoffs: [";
  for (std::size_t i = 0; i < s.standoffs.size(); ++i) o << (i ? ", " : "") << s.standoffs[i];
  o << "]\nmesh: {level: " << s.mesh_level << ", coarse_cells_per_radius: " << s.coarse_cells_per_radius
    << ", axial_aspect: " << s.axial_aspect << ", radial_growth: " << s.radial_growth
    << ", tip_radius: " << s.tip_radius << ", outer_radius: " << s.outer_radius << ", wedge_angle: " << s.wedge_angle
    << "}\nturbulence_model: " << s.turbulence_model << "\ninlet_intensity: " << s.inlet_intensity
    << "\nambient_intensity: " << s.ambient_intensity << "\niterations: " << s.iterations
    << "\nconverged_window: " << s.converged_window << "\ncheck_interval: " << s.check_interval << "\nstagnation_tolerance: " << s.stagnation_tolerance
    << "\nforce_tolerance: " << s.force_tolerance << "\nrequire_convergence: " << (s.require_convergence ? "true" : "false") << "\nresidual_targets: {p: " << s.residuals.p
    << ", U: " << s.residuals.u << ", turbulence: " << s.residuals.turbulence << "}\nrelaxation: {p: "
    << s.relaxation.p << ", U: " << s.relaxation.u << ", turbulence: " << s.relaxation.turbulence
    << "}\nblowup_residual: " << s.blowup_residual << "\nopenfoam_dir: " << s.openfoam_dir
    << "\nopenfoam_bin_dir: " << s.openfoam_bin_dir << "\n";
  return o.str();
}

}  // namespace jetgroove::cfd
