// The `fracture:` block declarations and parser (see fracture_settings.hpp).
#include "fdem/fracture/fracture_settings.hpp"

#include <string>
#include <vector>

namespace jetgroove::fdem {

using common::KeySpec;

common::KeySpec fracture_schema() {
  std::vector<std::string> policies;
  for (const RemovalPolicyEntry& e : removal_policies()) policies.emplace_back(e.name);
  return KeySpec::map(
      "fracture", "contact, wetted surface, fragment removal (docs/fdem.md, Contact, wetted surface and fragments)",
      {KeySpec::number("normal_penalty_factor", "", "contact p_n / E (distributed potential; stiffness ~8-10 p_n / h)").positive().def("1"),
       KeySpec::number("tangential_penalty_factor", "", "contact p_t / E (k_t = p_t A / h)").positive().def("10"),
       KeySpec::number("friction", "", "Coulomb coefficient mu of contacts (absent: the joints' tan_phi)").non_negative().optional(),
       KeySpec::number("normal_damping", "Pa s/m", "contact viscous normal damping c (force -c A v_n)").non_negative().def("0"),
       KeySpec::number("buffer_factor", "", "Verlet buffer of contact detection / mean tet edge").positive().def("0.1"),
       KeySpec::number("aperture_threshold", "m", "crack opening above which broken joints are wettable (0: any)").non_negative().def("0"),
       KeySpec::number("crack_pressure_factor", "", "share of the jet's increment above Pb on wetted crack faces (1: the full jet enters connected cracks; 0: cracks hold still fluid at Pb, only crater faces see the jet)").fraction().def("1"),
       KeySpec::number("fill_aperture", "m", "hydraulic aperture of a closed broken joint for finite crack filling: a crack the water reaches is wetted once filled (fill_length, fill_width) (0: at once)").non_negative().def("0"),
       KeySpec::choice("fill_width", {"opening", "fixed"}, "aperture w of the filling rate: opening (the larger of fill_aperture and the crack's current opening) or fixed (fill_aperture, whatever the opening)").def("opening"),
       KeySpec::number("fill_viscosity", "Pa.s", "water viscosity mu of the crack filling rate").positive().def("1.0e-3"),
       KeySpec::choice("fill_length", {"hop", "distance"}, "length in the filling time: hop (each joint from the one before in 12 mu L^2 / (w^2 dp): the front's speed depends on the element size) or distance (a Poiseuille front fed from the crater faces: a crack X deep fills in 6 mu X^2 / (w^2 dp) at any element size)").def("hop"),
       KeySpec::choice("removal_policy", policies, "fragment removal policy"),
       KeySpec::integer("removal_interval", "steps between fragment refreshes").min(1).def("100"),
       KeySpec::number_list("crater_region", "m", "box [xmin, ymin, zmin, xmax, ymax, zmax] (policy free)").length(6).optional(),
       KeySpec::number("max_displacement", "m", "policy free: remove fragments displaced more than this").positive().optional(),
       KeySpec::number("min_free_fraction", "", "policy mobile: remove a detached wetted fragment once this share of its boundary area is wetted surface, void or open crack").positive().def("0.5"),
       KeySpec::number("open_aperture", "m", "policy mobile: a broken joint opened more than this no longer holds its fragment (absent: 1e-4 x the mean tet size)").non_negative().optional(),
       KeySpec::integer("profile_bins", "bins of the crater depth profile along the path").min(1).def("40")});
}

FractureSettings parse_fracture_settings(const common::ConfigView& v) {
  FractureSettings s;
  s.normal_penalty_factor = v.number("normal_penalty_factor");
  s.tangential_penalty_factor = v.number("tangential_penalty_factor");
  if (v.has("friction")) s.friction = v.number("friction");
  s.normal_damping = v.number("normal_damping");
  s.buffer_factor = v.number("buffer_factor");
  s.aperture_threshold = v.number("aperture_threshold");
  s.crack_pressure_factor = v.number("crack_pressure_factor");
  s.fill_aperture = v.number("fill_aperture");
  s.fill_viscosity = v.number("fill_viscosity");
  s.fill_by_distance = v.string("fill_length") == "distance";
  s.fill_width_fixed = v.string("fill_width") == "fixed";
  s.removal.policy = removal_policy(v.string("removal_policy"));
  s.removal_interval = static_cast<int>(v.integer("removal_interval"));
  s.profile_bins = static_cast<int>(v.integer("profile_bins"));
  if (v.has("max_displacement")) s.removal.max_displacement = v.number("max_displacement");
  s.removal.min_free_fraction = v.number("min_free_fraction");
  if (v.has("open_aperture")) s.removal.open_aperture = v.number("open_aperture");
  if (s.removal.min_free_fraction > 1.0) v.fail("min_free_fraction", "expected a share in (0, 1]");
  if (v.has("crater_region")) {
    const std::vector<double>& b = v.numbers("crater_region");
    for (int k = 0; k < 3; ++k) {
      if (!(b[k + 3] > b[k]))
        v.fail("crater_region", "expected [xmin, ymin, zmin, xmax, ymax, zmax] with max > min");
      s.removal.region_min[k] = b[k];
      s.removal.region_max[k] = b[k + 3];
    }
  } else if (s.removal.policy == RemovalPolicy::Free) {
    v.fail("removal_policy", "policy free needs fracture.crater_region");
  }
  return s;
}

}  // namespace jetgroove::fdem
