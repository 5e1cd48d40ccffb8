// Pixel sampling of the two sections and the call of section_plot.py.
#include "fdem/granite/section_image.hpp"

#include <sstream>

#include "common/error.hpp"
#include "common/files.hpp"
#include "common/log.hpp"
#include "common/plot.hpp"

namespace jetgroove::fdem {

using common::cat;

namespace {

// One panel: pixel (i, j) at u = u0 + (i + 0.5) du along axis au, v likewise along av, the
// third coordinate fixed. Value: mineral index, or -1 where the grain differs from the pixel
// to the right or above (a grain-boundary pixel).
void panel(std::ostringstream& os, const Microstructure& ms, const char* title, int au, int av, double fixed, int nu,
           int nv) {
  const auto& r = ms.region;
  const int aw = 3 - au - av;
  const double du = (r.hi[au] - r.lo[au]) / nu, dv = (r.hi[av] - r.lo[av]) / nv;
  std::vector<int32_t> grain(static_cast<size_t>(nu) * nv);
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      double p[3];
      p[au] = r.lo[au] + (i + 0.5) * du;
      p[av] = r.lo[av] + (j + 0.5) * dv;
      p[aw] = fixed;
      grain[static_cast<size_t>(j) * nu + i] = ms.locate(p);
    }
  os << "@panel\t" << title << "\t" << "xyz"[au] << "\t" << "xyz"[av] << "\t" << r.lo[au] << "\t" << r.hi[au] << "\t"
     << r.lo[av] << "\t" << r.hi[av] << "\t" << nu << "\t" << nv << "\n";
  for (int j = 0; j < nv; ++j) {
    for (int i = 0; i < nu; ++i) {
      const int32_t g = grain[static_cast<size_t>(j) * nu + i];
      const bool edge = (i + 1 < nu && grain[static_cast<size_t>(j) * nu + i + 1] != g) ||
                        (j + 1 < nv && grain[static_cast<size_t>(j + 1) * nu + i] != g);
      os << (i ? "," : "") << (edge ? -1 : ms.grain_mineral[g]);
    }
    os << "\n";
  }
}


}  // namespace

void write_section_png(const std::filesystem::path& png, const Microstructure& ms, const MaterialLibrary& lib,
                       const JetTarget* jet, int pixels) {
  const auto& r = ms.region;
  const double sx = r.hi[0] - r.lo[0], sy = r.hi[1] - r.lo[1], sz = r.hi[2] - r.lo[2];
  const double px = std::max({sx, sy, sz}) / std::max(pixels, 16);  // square pixels [m]
  const auto n = [&](double len) { return std::max(2, static_cast<int>(std::lround(len / px))); };
  const double jy = jet ? jet->y : 0.5 * (r.lo[1] + r.hi[1]);
  std::ostringstream os;
  os.precision(12);
  for (size_t m = 0; m < lib.minerals.size(); ++m) os << "#mineral\t" << m << "\t" << lib.minerals[m].name << "\n";
  if (jet) os << "#jet\t" << jet->x << "\t" << jet->y << "\n";
  os << "#title\t" << lib.rock << " microstructure (" << ms.grain_count() << " grains)\n";
  panel(os, ms, "top surface (z = top)", 0, 1, r.hi[2] - 1e-9 * sz, n(sx), n(sy));
  panel(os, ms, cat("vertical section through the jet axis (y = ", jy * 1e3, " mm)").c_str(), 0, 2, jy, n(sx), n(sz));
  std::filesystem::path csv = png;
  csv.replace_extension(".csv");
  common::write_file_atomic(csv, os.str());
  common::run_plot_script("fdem/granite/section_plot.py", csv, png, "drawing the microstructure section");
}

}  // namespace jetgroove::fdem
