// Brazilian-disc set-up: schema, load schedule and strength formula.
#include "fdem/granite/brazilian_setup.hpp"

#include <cmath>

#include "common/log.hpp"

namespace jetgroove::fdem {

using common::cat;
using common::KeySpec;

namespace {
constexpr double kPi = 3.14159265358979323846;
}

KeySpec brazilian_schema() {
  return KeySpec::map(
      "brazilian", "Brazilian-disc virtual test (indirect tensile strength 2P / (pi D t))",
      {KeySpec::number("diameter", "m", "disc diameter D").positive(),
       KeySpec::number("thickness", "m", "disc thickness t").positive(),
       KeySpec::number("platen_speed", "m/s", "closing speed of each platen (show quasi-static: halve it)").positive(),
       KeySpec::number("ramp_time", "s", "smooth start of the platen speed").non_negative().def("0"),
       KeySpec::number("platen_width", "m", "flat contact width of each platen; 0: line contact").non_negative().def("0"),
       KeySpec::number("mesh_size", "m", "target tet edge length").positive(),
       KeySpec::boolean("microstructure", "true: the granite block's microstructure fills the disc; false: Macro")});
}

BrazilianSpec parse_brazilian(const common::ConfigView& v) {
  BrazilianSpec s{v.number("diameter"),    v.number("thickness"), v.number("platen_speed"), v.number("ramp_time"),
                  v.number("platen_width"), v.number("mesh_size"), v.boolean("microstructure")};
  if (s.thickness >= s.diameter)
    v.fail("thickness", cat("a Brazilian disc is thinner than its diameter (ISRM: t ~ D/2), got t = ", s.thickness,
                            " m for D = ", s.diameter, " m"));
  if (s.platen_width >= 0.25 * s.diameter)
    v.fail("platen_width", cat("expected a platen contact narrower than D/4 = ", 0.25 * s.diameter, " m"));
  if (s.mesh_size > s.diameter / 10.0)
    v.fail("mesh_size", cat("expected at least 10 elements across the disc (<= ", s.diameter / 10.0, " m)"));
  return s;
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

bool in_central_third(double x, double y, double diameter) {
  return std::abs(x) <= diameter / 6.0 && std::abs(y) <= diameter / 6.0;
}

double rate_sensitivity(double peak_force, double peak_force_half_rate) {
  return std::abs(peak_force_half_rate / peak_force - 1.0);
}

}  // namespace jetgroove::fdem
