// Declaration and parsing of the `coupling:` case block.
#include "coupling/coupling_settings.hpp"

#include <cmath>
#include <sstream>

#include "common/log.hpp"

namespace jetgroove::coupling {

using common::KeySpec;

namespace {

KeySpec time_schema() {
  return KeySpec::map("time", "Time history of the jet load", {
      KeySpec::number("start", "s", "jet arrival time").non_negative().def("0"),
      KeySpec::number("stop", "s", "jet switch-off time (absent: never)").positive().optional(),
      KeySpec::number("ramp", "s", "rise time of the load from 0 to full").non_negative().def("1e-4"),
      KeySpec::choice("ramp_shape", {"linear", "smoothstep"}, "shape of the rise").def("linear"),
      KeySpec::number("spike_peak", "Pa", "water-hammer increment at first impact "
                      "(~ rho c v; absent: no spike)").positive().optional(),
      KeySpec::number("spike_duration", "s", "length of the water-hammer spike").positive().optional(),
  }).def("{}");
}

KeySpec path_schema() {
  return KeySpec::map("path", "Path of the jet axis over the rock surface (fdem frame)", {
      KeySpec::choice("kind", {"fixed", "line", "arc"}, "stationary jet, straight traverse or "
                      "arc of a rotating bit"),
      KeySpec::number_list("start", "m", "axis position (x, y) when the jet starts").length(2).def("[0, 0]"),
      KeySpec::number("heading", "rad", "direction of motion at the start, from +x").def("0"),
      KeySpec::number("speed", "m/s", "traverse speed (line)").positive().optional(),
      KeySpec::number("radius", "m", "arc radius: nozzle distance from the bit axis (arc)").positive().optional(),
      KeySpec::number("rpm", "rpm", "bit rotation, > 0 turns left of the heading (arc)").optional(),
  });
}

KeySpec table_schema() {
  return KeySpec::map("table", "Sampling of the boundary table", {
      KeySpec::integer("nr", "radial grid points").min(2).def("201"),
      KeySpec::integer("ns", "standoff grid points").min(2).def("121"),
      KeySpec::number("depth_range", "m", "table covers s = standoff .. standoff + depth_range")
          .positive().def("30 mm"),
      KeySpec::number("r_max", "m", "table radius (absent: where the load falls below 1e-6 of "
                      "its peak)").positive().optional(),
  }).def("{}");
}

KeySpec maps_schema() {
  return KeySpec::map("maps", "Pressure maps over the target plane (.vti)", {
      KeySpec::number_list("times", "s", "map times").at_least(1).def("[50 us, 1 ms]"),
      KeySpec::number_list("depths", "m", "depths below the original surface").at_least(1).def("[0, 5 mm]"),
      KeySpec::number("half_width", "m", "half side of the square map").positive().def("4 mm"),
      KeySpec::integer("resolution", "points per side").min(2).def("81"),
  }).def("{}");
}

}  // namespace

KeySpec coupling_schema() {
  return KeySpec::map("coupling", "Fitted jet load, standoff decay and time/path -> boundary table", {
      KeySpec::number("standoff", "m", "nozzle exit height above the original rock surface").positive(),
      KeySpec::choice("shape", shape_names(), "radial profile shape fitted per standoff"),
      KeySpec::number("fit_window", "", "fit over r < fit_window * r_half").positive().def("3"),
      KeySpec::map("decay", "Defaults for what the standoff series cannot determine", {
          KeySpec::number("default_core_length", "", "core length x_c in nozzle diameters")
              .positive().def("6.2"),
          KeySpec::number("default_exponent", "", "decay exponent n beyond the core").positive().def("2"),
      }).def("{}"),
      time_schema(), path_schema(), table_schema(), maps_schema(),
      KeySpec::boolean("plots", "write PNG plots of the fits and the decay").def("true"),
  });
}

namespace {

TimeHistory parse_time(const common::ConfigView& v, double* spike_peak) {
  TimeHistory t;
  t.t_start = v.number("start");
  if (v.has("stop")) {
    t.t_stop = v.number("stop");
    if (t.t_stop <= t.t_start)
      v.fail("stop", common::cat("must be after start (", t.t_start, " s), got ", t.t_stop, " s"));
  }
  t.t_ramp = v.number("ramp");
  t.shape = v.string("ramp_shape") == "linear" ? RampShape::Linear : RampShape::Smoothstep;
  if (v.has("spike_peak") != v.has("spike_duration"))
    v.fail(v.has("spike_peak") ? "spike_peak" : "spike_duration",
           "spike_peak and spike_duration go together (give both or neither)");
  if (v.has("spike_peak")) {
    *spike_peak = v.number("spike_peak");
    t.spike_duration = v.number("spike_duration");
  }
  return t;
}

double required(const common::ConfigView& v, const char* key, const std::string& kind) {
  if (!v.has(key)) v.fail("kind", common::cat("path kind ", kind, " needs the key '", key, "'"));
  return v.number(key);
}

JetPath parse_path(const common::ConfigView& v) {
  JetPath p;
  const std::string kind = v.string("kind");
  const std::vector<double>& start = v.numbers("start");
  const double h = v.number("heading");
  p.x0 = start[0];
  p.y0 = start[1];
  if (kind == "line") {
    p.kind = PathKind::Line;
    const double speed = required(v, "speed", kind);
    p.vx = speed * std::cos(h);
    p.vy = speed * std::sin(h);
  } else if (kind == "arc") {
    p.kind = PathKind::Arc;
    p.radius = required(v, "radius", kind);
    const double rpm = required(v, "rpm", kind);
    if (rpm == 0) v.fail("rpm", "an arc needs a non-zero rotation speed");
    p.omega = 2.0 * M_PI * rpm / 60.0;
    // The centre lies left of the heading for counter-clockwise rotation (rpm > 0).
    const double side = rpm > 0 ? 1.0 : -1.0;
    p.centre_x = p.x0 - side * p.radius * std::sin(h);
    p.centre_y = p.y0 + side * p.radius * std::cos(h);
    p.phase0 = std::atan2(p.y0 - p.centre_y, p.x0 - p.centre_x);
  }
  return p;
}

}  // namespace

CouplingSettings parse_coupling_settings(const common::ConfigView& c,
                                         const common::NozzleSetting& nozzle) {
  CouplingSettings s;
  s.standoff = c.number("standoff");
  s.shape = c.string("shape");
  s.fit.window = c.number("fit_window");
  const common::ConfigView d = c.map("decay");
  s.x_c_default = d.number("default_core_length") * nozzle.diameter;
  s.n_default = d.number("default_exponent");
  s.time = parse_time(c.map("time"), &s.spike_peak);
  s.path = parse_path(c.map("path"));
  const common::ConfigView t = c.map("table");
  s.grid.nr = int(t.integer("nr"));
  s.grid.ns = int(t.integer("ns"));
  s.grid.depth_range = t.number("depth_range");
  if (t.has("r_max")) s.grid.r_max = t.number("r_max");
  const common::ConfigView m = c.map("maps");
  s.maps.times = m.numbers("times");
  s.maps.depths = m.numbers("depths");
  s.maps.half_width = m.number("half_width");
  s.maps.resolution = int(m.integer("resolution"));
  s.plots = c.boolean("plots");
  for (double depth : s.maps.depths)
    if (depth < 0) m.fail("depths", common::cat("depths are below the surface (>= 0), got ", depth, " m"));
  return s;
}

namespace {
std::string list(const std::vector<double>& v) {
  std::ostringstream os;
  os.precision(17);
  os << "[";
  for (std::size_t i = 0; i < v.size(); ++i) os << (i ? ", " : "") << v[i];
  return os.str() + "]";
}
}  // namespace

std::string settings_yaml(const CouplingSettings& s) {
  std::ostringstream os;
  os.precision(17);
  const TimeHistory& t = s.time;
  const JetPath& p = s.path;
  os << "coupling:\n  standoff: " << s.standoff << "  # m\n  shape: " << s.shape
     << "\n  fit_window: " << s.fit.window << "\n  decay:\n    x_c_default: " << s.x_c_default
     << "  # m\n    n_default: " << s.n_default << "\n  time:\n    start: " << t.t_start
     << "  # s\n    stop: " << (std::isinf(t.t_stop) ? std::string(".inf") : common::cat(t.t_stop))
     << "  # s\n    ramp: " << t.t_ramp << "  # s\n    ramp_shape: " << to_string(t.shape)
     << "\n    spike_peak: " << s.spike_peak << "  # Pa\n    spike_duration: " << t.spike_duration
     << "  # s\n  path:\n    kind: " << to_string(p.kind) << "\n    x0: " << p.x0 << "\n    y0: "
     << p.y0 << "\n    vx: " << p.vx << "\n    vy: " << p.vy << "\n    centre: [" << p.centre_x
     << ", " << p.centre_y << "]\n    radius: " << p.radius << "\n    omega: " << p.omega
     << "  # rad/s\n    phase0: " << p.phase0 << "  # rad\n  table:\n    nr: " << s.grid.nr
     << "\n    ns: " << s.grid.ns << "\n    depth_range: " << s.grid.depth_range
     << "  # m\n    r_max: " << s.grid.r_max << "  # m, 0 = automatic\n  maps:\n    times: "
     << list(s.maps.times) << "  # s\n    depths: " << list(s.maps.depths)
     << "  # m\n    half_width: " << s.maps.half_width << "  # m\n    resolution: "
     << s.maps.resolution << "\n  plots: " << (s.plots ? "true" : "false") << "\n";
  return os.str();
}

}  // namespace jetgroove::coupling
