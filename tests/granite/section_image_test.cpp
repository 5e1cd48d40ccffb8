// The microstructure section PNG is written (PNG signature) with both panels' pixel data, and
// the pixels carry the mineral the microstructure has there.
#include "fdem/granite/section_image.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "common/files.hpp"

namespace jetgroove::fdem {
namespace {

TEST(SectionImage, WritesPngAndPixelData) {
  const MaterialLibrary lib = load_material_library("cases/materials/sidobre.yaml");
  MicrostructureSpec spec;
  spec.region.lo = {-0.003, -0.003, -0.006};
  spec.region.hi = {0.003, 0.003, 0.0};
  spec.seed = 2;
  spec.minerals = lib.composition;
  const Microstructure ms = generate_microstructure(spec);
  const auto dir = std::filesystem::temp_directory_path() / "jetgroove_granite_section_test";
  std::filesystem::remove_all(dir);
  JetTarget jet;
  write_section_png(dir / "section.png", ms, lib, &jet, 60);
  const std::string png = common::read_file(dir / "section.png");
  ASSERT_GT(png.size(), 1000u);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  std::istringstream csv(common::read_file(dir / "section.csv"));
  std::string line;
  int panels = 0;
  std::string first_row;
  while (std::getline(csv, line)) {
    if (line.rfind("@panel", 0) == 0 && ++panels == 1) std::getline(csv, first_row);
  }
  EXPECT_EQ(panels, 2);
  // Every non-boundary pixel of the first row holds the mineral at its cell centre.
  const double px = 0.006 / 60;
  std::istringstream row(first_row);
  std::string cell;
  int checked = 0;
  for (int i = 0; std::getline(row, cell, ','); ++i) {
    const int value = std::stoi(cell);
    if (value < 0) continue;  // a grain-boundary pixel
    const double p[3] = {-0.003 + (i + 0.5) * px, -0.003 + 0.5 * px, -1e-9 * 0.006};
    EXPECT_EQ(value, ms.grain_mineral[ms.locate(p)]) << "pixel " << i;
    ++checked;
  }
  EXPECT_GT(checked, 30);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace jetgroove::fdem
