// Schema and parser of the `granite:` case block.
#include "fdem/granite/granite_settings.hpp"

#include "common/error.hpp"
#include "common/log.hpp"

namespace jetgroove::fdem {

using common::cat;
using common::ConfigView;
using common::KeySpec;

KeySpec granite_schema() {
  return KeySpec::map(
      "granite", "granite microstructure under the jet (docs/fdem.md \"Granite\")",
      {KeySpec::string("material_file", "rock material library, relative to the case file's folder "
                                        "(e.g. ../materials/sidobre.yaml)"),
       KeySpec::map("region", "microstructure region (a box whose top face is the jetted surface); outside it: Macro",
                    {KeySpec::number_list("center", "m", "centre of the box").length(3),
                     KeySpec::number_list("size", "m", "edge lengths of the box (x, y, z)").length(3)}),
       KeySpec::integer("seed", "integer seed of the microstructure (same seed, same grains)").min(0),
       composition_schema("minerals", "volume fractions and grain sizes per mineral; absent: the material "
                                      "file's composition")
           .optional(),
       KeySpec::number("defect_intensity", "", "DI: fraction of microstructure joints made flaws").fraction(),
       KeySpec::integer("defect_seed", "seed of the flaw choice; absent: `seed`").min(0).optional(),
       KeySpec::map("jet_target", "where the jet axis is placed on the top surface",
                    {KeySpec::choice("location", {"feldspar_center", "quartz_center", "biotite_quartz_boundary", "explicit"},
                                     "microstructure location of the jet axis"),
                     KeySpec::number("x", "m", "axis x (location: explicit)").optional(),
                     KeySpec::number("y", "m", "axis y (location: explicit)").optional(),
                     KeySpec::number("search_radius", "m", "search disc around the top-surface centre; 0: a quarter "
                                                           "of the region's smaller xy side")
                         .non_negative()
                         .def("0"),
                     KeySpec::number("resolution", "m", "top-surface sampling step; 0: smallest grain / 25")
                         .non_negative()
                         .def("0")}),
       KeySpec::map("sampling", "numerics of the grain tuning",
                    {KeySpec::number("spacing", "m", "tuning sample grid; 0: smallest mean grain size / 6")
                         .non_negative()
                         .def("0"),
                     KeySpec::number("margin", "m", "padding of the generation box; 0: half the largest grain size")
                         .non_negative()
                         .def("0"),
                     KeySpec::integer("max_iterations", "weight-tuning iterations").min(1).def("80"),
                     KeySpec::number("fraction_tolerance", "", "target relative error |realised / requested - 1| of "
                                                                   "the region's volume fractions")
                         .positive()
                         .def("0.005"),
                     KeySpec::number("volume_tolerance", "", "target misplaced-volume fraction sum|V - V_target| / V")
                         .positive()
                         .def("0.05")})
           .optional()});
}

namespace {

GrainBox parse_region(const ConfigView& r) {
  const auto& c = r.numbers("center");
  const auto& s = r.numbers("size");
  GrainBox b;
  for (int k = 0; k < 3; ++k) {
    if (!(s[k] > 0.0)) r.fail("size", cat("expected positive edge lengths [m], got ", s[k], " for axis ", k));
    b.lo[k] = c[k] - 0.5 * s[k];
    b.hi[k] = c[k] + 0.5 * s[k];
  }
  return b;
}

JetTargetSpec parse_jet(const ConfigView& j) {
  JetTargetSpec t;
  const std::string& loc = j.string("location");
  t.mode = loc == "feldspar_center"         ? JetTargetMode::FeldsparCenter
           : loc == "quartz_center"         ? JetTargetMode::QuartzCenter
           : loc == "biotite_quartz_boundary" ? JetTargetMode::BiotiteQuartzBoundary
                                            : JetTargetMode::Explicit;
  const bool has_xy = j.has("x") || j.has("y");
  if (t.mode == JetTargetMode::Explicit && !(j.has("x") && j.has("y")))
    j.fail("location", "location: explicit needs both x and y");
  if (t.mode != JetTargetMode::Explicit && has_xy)
    j.fail("location", cat("x and y are only read with location: explicit (location is ", loc, ")"));
  if (t.mode == JetTargetMode::Explicit) {
    t.x = j.number("x");
    t.y = j.number("y");
  }
  t.search_radius = j.number("search_radius");
  t.resolution = j.number("resolution");
  return t;
}

void parse_sampling(const ConfigView& v, MicrostructureSpec& ms) {
  if (!v.has("sampling")) return;  // the spec's own defaults are the schema's
  const ConfigView s = v.map("sampling");
  ms.sample_spacing = s.number("spacing");
  ms.margin = s.number("margin");
  ms.max_iterations = static_cast<int>(s.integer("max_iterations"));
  ms.fraction_tolerance = s.number("fraction_tolerance");
  ms.volume_tolerance = s.number("volume_tolerance");
}

}  // namespace

GraniteSettings parse_granite(const ConfigView& v, const std::filesystem::path& case_file) {
  GraniteSettings g;
  const std::filesystem::path given = v.string("material_file");
  g.material_file = given.is_absolute() ? given : case_file.parent_path() / given;
  if (!std::filesystem::exists(g.material_file))
    v.fail("material_file", cat("material library not found: ", g.material_file.string(),
                                " (relative paths are taken from the case file's folder)"));
  g.library = load_material_library(g.material_file);
  g.microstructure.region = parse_region(v.map("region"));
  g.microstructure.seed = static_cast<uint64_t>(v.integer("seed"));
  g.microstructure.minerals = v.has("minerals") ? parse_composition(v.maps("minerals"), v, "minerals", g.library)
                                                : g.library.composition;
  parse_sampling(v, g.microstructure);
  g.defect_intensity = v.number("defect_intensity");
  g.defect_seed = v.has("defect_seed") ? static_cast<uint64_t>(v.integer("defect_seed")) : g.microstructure.seed;
  g.jet = parse_jet(v.map("jet_target"));
  return g;
}

}  // namespace jetgroove::fdem
