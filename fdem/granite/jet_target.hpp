// Jet targeting: puts the jet axis (x, y) on the top surface of the microstructure at a chosen
// location: the centre of a feldspar or quartz crystal, a biotite-quartz boundary, or explicit.
#pragma once
#include <cstdint>
#include <string>

#include "fdem/granite/material_library.hpp"
#include "fdem/granite/microstructure.hpp"

namespace jetgroove::fdem {

enum class JetTargetMode { FeldsparCenter, QuartzCenter, BiotiteQuartzBoundary, Explicit };

struct JetTargetSpec {
  JetTargetMode mode = JetTargetMode::Explicit;
  double x = 0.0, y = 0.0;      // [m] axis for Explicit
  double search_radius = 0.0;   // [m] around the top-surface centre; <= 0: a quarter of the region's smaller xy side
  double resolution = 0.0;      // [m] top-surface sampling step; <= 0: smallest grain diameter / 25
};

struct JetTarget {
  double x = 0.0, y = 0.0;  // [m] jet axis
  int32_t grain = -1;       // grain under the axis (for the boundary mode: the biotite grain)
  int32_t other_grain = -1; // boundary mode: the quartz grain across the boundary, else -1
  double section_area = 0.0;  // [m2] centre modes: top-surface section of the chosen grain in the search disc
  // [m] on the top surface, the distance from the axis to the nearest point of another grain
  // (to one sampling step; -1 if none within the top face): how far the grain under the jet
  // reaches compared with the jet's loaded radius (~1 mm for the benchmark nozzle).
  double boundary_distance = -1.0;
};

// Top surface: z = region.hi[2] (just below it, inside the microstructure). Mineral names are
// looked up in `lib` ("feldspar", "quartz", "biotite"). If the search disc holds no such grain
// (boundary), the disc doubles until it covers the top face; throws common::ConfigError naming
// the mode if the rock has no such mineral or the top face none.
//  - centre modes: of the grains of that mineral cut by the search disc, the one with the
//    largest section inside it; the axis is the centroid of that section (a power cell is
//    convex, so is its section clipped by the disc: the centroid lies inside the grain);
//  - boundary mode: the point of the biotite/quartz boundary trace nearest the centre.
// Every mode also measures boundary_distance (rings around the axis at the sampling step).
JetTarget place_jet(const Microstructure& ms, const MaterialLibrary& lib, const JetTargetSpec& spec);

const char* jet_target_mode_name(JetTargetMode m);

}  // namespace jetgroove::fdem
