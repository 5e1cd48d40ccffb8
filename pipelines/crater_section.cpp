// Plane-triangle cuts of the crater surface (VTK XML reader; geometry only, no physics).
#include "pipelines/crater_section.hpp"

#include <vtkCellArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <array>
#include <cmath>
#include <limits>

#include "common/error.hpp"
#include "common/log.hpp"

namespace jetgroove::pipelines {

using common::cat;
using Point = std::array<double, 3>;

namespace {

// Appends the piece where the plane (signed distances d) cuts triangle p, if it does.
void cut_triangle(const std::array<Point, 3>& p, const std::array<double, 3>& d, const double t[2], double x0,
                  double y0, CraterSection& out) {
  std::array<double, 4> hit{};  // up to two points (s, z)
  int n = 0;
  for (int a = 0; a < 3 && n < 2; ++a) {
    const int b = (a + 1) % 3;
    if ((d[a] < 0) == (d[b] < 0)) continue;  // this edge does not cross
    const double u = d[a] / (d[a] - d[b]);
    const double x = p[a][0] + u * (p[b][0] - p[a][0]), y = p[a][1] + u * (p[b][1] - p[a][1]);
    hit[2 * n] = (x - x0) * t[0] + (y - y0) * t[1];
    hit[2 * n + 1] = p[a][2] + u * (p[b][2] - p[a][2]);
    ++n;
  }
  if (n < 2) return;
  const double gap = std::numeric_limits<double>::quiet_NaN();
  out.s.insert(out.s.end(), {hit[0], hit[2], gap});
  out.z.insert(out.z.end(), {hit[1], hit[3], gap});
  ++out.segments;
}

}  // namespace

CraterSection crater_section(const std::filesystem::path& vtp, double x0, double y0, double dx, double dy) {
  const double len = std::hypot(dx, dy);
  if (!(len > 0)) throw common::InternalError("crater_section: the section direction needs a horizontal component");
  const double t[2] = {dx / len, dy / len}, across[2] = {-t[1], t[0]};
  if (!std::filesystem::exists(vtp)) throw common::IoError(cat(vtp.string(), ": no such file"));
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(vtp.c_str());
  reader->Update();
  vtkPolyData* poly = reader->GetOutput();
  if (reader->GetErrorCode() != 0 || !poly || !poly->GetPoints())
    throw common::IoError(cat(vtp.string(), ": not a readable VTK XML PolyData file"));
  CraterSection out;
  vtkCellArray* polys = poly->GetPolys();
  vtkNew<vtkIdList> ids;
  polys->InitTraversal();
  while (polys->GetNextCell(ids)) {
    if (ids->GetNumberOfIds() != 3)
      throw common::IoError(cat(vtp.string(), ": expected triangles, found a polygon of ", ids->GetNumberOfIds(),
                                " points"));
    std::array<Point, 3> p;
    std::array<double, 3> d;
    for (int k = 0; k < 3; ++k) {
      poly->GetPoint(ids->GetId(k), p[k].data());
      d[k] = (p[k][0] - x0) * across[0] + (p[k][1] - y0) * across[1];
    }
    cut_triangle(p, d, t, x0, y0, out);
  }
  return out;
}

}  // namespace jetgroove::pipelines
