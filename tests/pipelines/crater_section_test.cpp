// The report's crater section: plane cuts of a known surface (an inverted square pyramid pit
// in a flat top face) against the exact section lines.
#include "pipelines/crater_section.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "common/error.hpp"
#include "common/files.hpp"

namespace fs = std::filesystem;
using namespace jetgroove;

namespace {

// Pit of half-width 1 and depth 1 (apex (0, 0, -1), rim z = 0 at |x|, |y| = 1), written the
// way fdem writes crater_surface.vtp (ASCII triangles).
fs::path write_pit(const fs::path& dir) {
  const double pts[5][3] = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}, {0, 0, -1}};
  const int tris[4][3] = {{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};
  std::ostringstream os;
  os << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
     << "<PolyData>\n<Piece NumberOfPoints=\"5\" NumberOfPolys=\"4\">\n<Points>\n"
     << "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const auto& p : pts) os << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  os << "</DataArray>\n</Points>\n<Polys>\n<DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const auto& t : tris) os << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  os << "</DataArray>\n<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">\n3\n6\n9\n12\n"
     << "</DataArray>\n</Polys>\n</Piece>\n</PolyData>\n</VTKFile>\n";
  fs::create_directories(dir);
  common::write_file_atomic(dir / "pit.vtp", os.str());
  return dir / "pit.vtp";
}

// Every cut point lies on the exact section z = |s| - 1 (|s| <= 1) of the plane through the
// apex, or z = max(|s|, |c|) - 1 for a plane at offset c: exact up to round-off (1e-12).
void expect_on_pyramid(const pipelines::CraterSection& cut, double offset) {
  for (size_t i = 0; i < cut.s.size(); ++i) {
    if (std::isnan(cut.s[i])) continue;
    EXPECT_NEAR(cut.z[i], std::max(std::abs(cut.s[i]), std::abs(offset)) - 1.0, 1e-12) << i;
  }
}

}  // namespace

TEST(CraterSection, PlaneThroughTheApexGivesTheVProfile) {
  const fs::path vtp = write_pit(fs::temp_directory_path() / "jetgroove_section");
  const auto cut = pipelines::crater_section(vtp, 0.0, 0.0, 1.0, 0.0);
  // The plane y = 0 crosses the faces x = -1..0 (two triangles meeting at the apex: one
  // passes exactly through its vertex) and x = 0..1.
  ASSERT_GE(cut.segments, 2u);
  expect_on_pyramid(cut, 0.0);
  double smin = 1e9, smax = -1e9, zmin = 1e9;
  for (size_t i = 0; i < cut.s.size(); ++i)
    if (!std::isnan(cut.s[i])) smin = std::min(smin, cut.s[i]), smax = std::max(smax, cut.s[i]), zmin = std::min(zmin, cut.z[i]);
  EXPECT_NEAR(smin, -1.0, 1e-12);
  EXPECT_NEAR(smax, 1.0, 1e-12);
  EXPECT_NEAR(zmin, -1.0, 1e-12);  // the section reaches the deepest point
}

TEST(CraterSection, OffsetAndDiagonalPlanes) {
  const fs::path vtp = write_pit(fs::temp_directory_path() / "jetgroove_section");
  const auto off = pipelines::crater_section(vtp, 0.0, 0.5, 1.0, 0.0);  // y = 0.5: flat bottom at z = -0.5
  ASSERT_GE(off.segments, 3u);
  expect_on_pyramid(off, 0.5);
  // Along the diagonal through the apex: the section runs from the corners (s = +-sqrt 2, z = 0).
  const auto diag = pipelines::crater_section(vtp, 0.0, 0.0, 1.0, 1.0);
  double smax = 0;
  for (size_t i = 0; i < diag.s.size(); ++i) {
    if (std::isnan(diag.s[i])) continue;
    smax = std::max(smax, std::abs(diag.s[i]));
    EXPECT_NEAR(diag.z[i], std::abs(diag.s[i]) / std::sqrt(2.0) - 1.0, 1e-12);
  }
  EXPECT_NEAR(smax, std::sqrt(2.0), 1e-12);
  // A plane that misses the pit cuts nothing.
  EXPECT_EQ(pipelines::crater_section(vtp, 0.0, 3.0, 1.0, 0.0).segments, 0u);
}

TEST(CraterSection, UnreadableFileIsAnIoError) {
  const fs::path dir = fs::temp_directory_path() / "jetgroove_section";
  fs::create_directories(dir);
  common::write_file_atomic(dir / "bad.vtp", "not xml");
  EXPECT_THROW(pipelines::crater_section(dir / "bad.vtp", 0, 0, 1, 0), common::IoError);
  EXPECT_THROW(pipelines::crater_section(dir / "missing.vtp", 0, 0, 1, 0), common::IoError);
}
