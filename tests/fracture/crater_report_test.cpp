// Crater output: CSV header and rows agree (and carry the columns the report plots),
// crater.yaml reads back with the values written, the .vtp holds the listed faces.
#include "fdem/fracture/crater_report.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "block_mesh.hpp"
#include "common/files.hpp"

namespace jetgroove::fdem {
namespace {

CraterRecord sample() {
  CraterRecord r;
  r.time = 1.5e-4;
  r.metrics.max_depth = 0.02;
  r.metrics.width = 0.03;
  r.metrics.removed_volume = 8e-6;
  r.metrics.profile_s = {0.5, 1.5};
  r.metrics.profile_depth = {0.0, 0.02};
  r.fragments.count = 3;
  r.fragments.detached = 2;
  r.fragments.volumes = {2e-6, 1e-6};
  r.joints.total = 4;
  r.joints.by_role_mode[1][2] = 3;
  r.joints.by_role_mode[2][1] = 1;
  r.removed.fragments = 1;
  return r;
}

TEST(CraterReport, CsvColumnsMatchAndStartWithTheReportColumns) {
  const std::string h = crater_csv_header(), row = crater_csv_row(sample());
  EXPECT_EQ(h.rfind("time_s,max_depth_m,width_m,", 0), 0u) << h;
  EXPECT_EQ(std::count(h.begin(), h.end(), ','), std::count(row.begin(), row.end(), ','));
  EXPECT_EQ(row.rfind("0.00015,0.02,0.03,", 0), 0u) << row;
}

TEST(CraterReport, YamlReadsBack) {
  const YAML::Node y = YAML::Load(crater_yaml(sample()));
  EXPECT_DOUBLE_EQ(y["max_depth_m"].as<double>(), 0.02);
  EXPECT_DOUBLE_EQ(y["removed_volume_m3"].as<double>(), 8e-6);
  EXPECT_EQ(y["broken_grain_boundary"].as<int>(), 3);
  EXPECT_EQ(y["broken_shear"].as<int>(), 3);
  EXPECT_EQ(y["broken_tensile"].as<int>(), 1);
  EXPECT_EQ(y["profile_depth_m"].size(), 2u);
  EXPECT_DOUBLE_EQ(y["largest_fragment_volumes_m3"][0].as<double>(), 2e-6);
}

TEST(CraterReport, VtpHoldsTheListedFaces) {
  const testing::BlockMesh m = testing::make_block_mesh(1, 1, 1, 0.01);
  const SurfaceFaces s =
      build_surface_faces(m.face_nodes, m.face_tet, m.joint_nodes, m.joint_tets, m.node_origin);
  const std::vector<int32_t> top = testing::faces_at_z(m, 0.0, 1e-12);
  const auto path = std::filesystem::temp_directory_path() / "jetgroove_fracture_vtp_test" / "crater.vtp";
  write_faces_vtp(path, s, top, m.x0, {});
  const std::string text = common::read_file(path);
  EXPECT_NE(text.find("NumberOfPoints=\"6\" NumberOfPolys=\"2\""), std::string::npos) << text;
  std::filesystem::remove_all(path.parent_path());
}

}  // namespace
}  // namespace jetgroove::fdem
