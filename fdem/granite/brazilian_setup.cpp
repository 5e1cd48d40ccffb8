// Brazilian-disc set-up: schema, load schedule and strength formula.
#include "fdem/granite/brazilian_setup.hpp"

#include <algorithm>
#include <cmath>

#include "common/log.hpp"

namespace jetgroove::fdem {

using common::cat;
using common::KeySpec;

namespace {
constexpr double kPi = 3.14159265358979323846;
}

std::vector<KeySpec> brazilian_test_keys() {
  return {KeySpec::number("diameter", "m", "disc diameter D").positive(),
          KeySpec::number("thickness", "m", "disc thickness t").positive(),
          KeySpec::number("platen_speed", "m/s", "closing speed of each platen (show quasi-static: halve it)").positive(),
          KeySpec::number("ramp_time", "s", "smooth start of the platen speed").non_negative().def("10 us"),
          KeySpec::number("contact_width", "m", "platen cushion: contact width at the reference force pi D t T_macro / 2; "
                                                "0: D / 8").non_negative().def("0"),
          KeySpec::number("mesh_size", "m", "target tet edge length").positive(),
          KeySpec::boolean("half_thickness", "model half the thickness with a symmetry roller (force x 2)").def("true"),
          KeySpec::number("stop_fraction", "", "stop once the force falls below this fraction of the peak").fraction().def("0.5"),
          KeySpec::number("max_displacement", "m", "stop at this platen displacement in any case; 0: D / 20")
              .non_negative()
              .def("0"),
          KeySpec::number("safety_factor", "", "time-step safety factor").positive().def("1"),
          KeySpec::choice("jaws", {"flat", "arc"}, "flat: flat cushioned platens (parabolic contact pressure); arc: "
                                                   "curved jaws of the disc radius over the arc sin(alpha) = contact_width / D "
                                                   "(uniform pressure, Hondros)")
              .def("flat"),
          KeySpec::number("contact_mesh_size", "m", "tet size within contact_width of the two loaded ends (growing "
                                                    "to mesh_size over another contact_width); 0: mesh_size")
              .non_negative()
              .def("0"),
          KeySpec::number("joint_free_cap", "m", "height of the continuum (joint-free) caps under the platens, so "
                                                 "contact crushing cannot start the failure; 0: joints everywhere")
              .non_negative()
              .def("0")};
}

KeySpec brazilian_schema() {
  return KeySpec::map("brazilian", "Brazilian-disc virtual test (indirect tensile strength 2P / (pi D t))",
                      brazilian_test_keys());
}

BrazilianSpec parse_brazilian(const common::ConfigView& v) {
  BrazilianSpec s;
  s.diameter = v.number("diameter");
  s.thickness = v.number("thickness");
  s.platen_speed = v.number("platen_speed");
  s.ramp_time = v.number("ramp_time");
  s.contact_width = v.number("contact_width") > 0.0 ? v.number("contact_width") : s.diameter / 8.0;
  s.mesh_size = v.number("mesh_size");
  s.half_thickness = v.boolean("half_thickness");
  s.stop_fraction = v.number("stop_fraction");
  s.max_displacement = v.number("max_displacement") > 0.0 ? v.number("max_displacement") : s.diameter / 20.0;
  s.safety_factor = v.number("safety_factor");
  s.joint_free_cap = v.number("joint_free_cap");
  s.jaws = v.string("jaws") == "arc" ? JawShape::Arc : JawShape::Flat;
  s.contact_mesh_size = v.number("contact_mesh_size");
  if (s.contact_mesh_size > s.mesh_size)
    v.fail("contact_mesh_size", cat("expected at most mesh_size = ", s.mesh_size, " m (0: no refinement)"));
  if (s.joint_free_cap >= s.diameter / 3.0)
    v.fail("joint_free_cap", cat("expected caps below D/3 = ", s.diameter / 3.0, " m (the central third must crack)"));
  if (s.thickness >= s.diameter)
    v.fail("thickness", cat("a Brazilian disc is thinner than its diameter (ISRM: t ~ D/2), got t = ", s.thickness,
                            " m for D = ", s.diameter, " m"));
  if (s.contact_width >= 0.5 * s.diameter)
    v.fail("contact_width", cat("expected a platen contact narrower than D/2 = ", 0.5 * s.diameter,
                                " m (a loaded arc 2 alpha below 60 degrees)"));
  if (s.mesh_size > s.diameter / 10.0)
    v.fail("mesh_size", cat("expected at least 10 elements across the disc (<= ", s.diameter / 10.0, " m)"));
  return s;
}

double cushion_stiffness(double force, double diameter, double thickness, double width) {
  const double b = 0.5 * width;
  return 3.0 * force * 0.5 * diameter / (2.0 * thickness * b * b * b);
}

double platen_velocity(const BrazilianSpec& s, double t) {
  if (t <= 0.0) return 0.0;
  if (t >= s.ramp_time) return s.platen_speed;
  return 0.5 * s.platen_speed * (1.0 - std::cos(kPi * t / s.ramp_time));
}

double platen_displacement(const BrazilianSpec& s, double t) {
  if (t <= 0.0) return 0.0;
  if (t >= s.ramp_time) return s.platen_speed * (t - 0.5 * s.ramp_time);
  return 0.5 * s.platen_speed * (t - s.ramp_time / kPi * std::sin(kPi * t / s.ramp_time));
}

double indirect_tensile_strength(double peak_force, double diameter, double thickness) {
  return 2.0 * peak_force / (kPi * diameter * thickness);
}

double contact_half_angle(const BrazilianSpec& s, double force, double reference_force) {
  if (s.jaws == JawShape::Arc) return std::asin(s.contact_width / s.diameter);
  const double b = 0.5 * s.contact_width * std::cbrt(std::max(force, 0.0) / reference_force);
  return std::asin(std::min(2.0 * b / s.diameter, 1.0));
}

double centre_stress_factor(JawShape shape, double alpha) {
  if (!(alpha > 0.0)) return 1.0;
  // Closed forms over |phi| < a: int cos(phi)(1 - 4 sin^2 phi) = 2 sin a - (8/3) sin^3 a,
  // int (1 - 4 sin^2 phi) = 2 sin 2a - 2a, int cos^2 phi = a + sin(2a) / 2, int cos phi = 2 sin a.
  const double a = alpha, s = std::sin(a), c = std::cos(a), s2 = std::sin(2.0 * a);
  const double cos_moment = 2.0 * s - 8.0 / 3.0 * s * s * s, cos2 = a + 0.5 * s2;
  if (shape == JawShape::Arc) return cos_moment / cos2;  // q ~ cos(phi)
  return (cos_moment - c * (2.0 * s2 - 2.0 * a)) / (cos2 - c * 2.0 * s);  // q ~ cos(phi) - cos(a)
}

bool in_central_third(double x, double y, double diameter) {
  return std::abs(x) <= diameter / 6.0 && std::abs(y) <= diameter / 6.0;
}

double rate_sensitivity(double peak_force, double peak_force_half_rate) {
  return std::abs(peak_force_half_rate / peak_force - 1.0);
}

}  // namespace jetgroove::fdem
