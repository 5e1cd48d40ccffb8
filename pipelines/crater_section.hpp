// Vertical section of the final crater surface (fdem/crater_surface.vtp) through the jet axis,
// for the report: where a vertical plane cuts the wetted surface triangles.
#pragma once
#include <filesystem>
#include <vector>

namespace jetgroove::pipelines {

// The cut as polyline pieces in the section plane: s [m] along the plane from the axis,
// z [m] height (the original surface is z = 0). Pieces are separated by NaN entries (the
// plotting convention for a gap).
struct CraterSection {
  std::vector<double> s, z;
  std::size_t segments = 0;
};

// Plane through (x0, y0) [m] containing the horizontal direction (dx, dy) and the vertical.
// Throws IoError if the file cannot be read as VTK XML PolyData of triangles.
CraterSection crater_section(const std::filesystem::path& vtp, double x0, double y0, double dx, double dy);

}  // namespace jetgroove::pipelines
