// The joints' .vtu series (OutputSeries): per joint `status` (its most advanced point) and
// `broken_points` (how many of its 3 points are broken), read back with VTK's own reader, on
// two joints between three tets: one pre-cut (3 broken), one intact (0).
#include <gtest/gtest.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <filesystem>

#include "fdem/output.hpp"
#include "fdem/simulation.hpp"

namespace jetgroove::fdem {
namespace {

// Three tets around the edge 0-1 of the unit-leg corner: A (0,1,2,3), B (0,1,3,4), C (0,1,4,5),
// so A-B share face (0,1,3) and B-C face (0,1,4); all fracturable: two joints.
Model three_tets() {
  TetMesh mesh;
  const double L = 1e-3;
  mesh.x = {0, 0, 0, 0, 0, L, L, 0, 0, 0, L, 0, -L, 0, 0, 0, -L, 0};
  mesh.tets = {0, 1, 2, 3, 0, 1, 3, 4, 0, 1, 4, 5};
  for (int t = 0; t < 3; ++t) {  // positive orientation for each
    int32_t* n = &mesh.tets[4 * t];
    const double* a = &mesh.x[3 * n[0]];
    double e[3][3];
    for (int k = 0; k < 3; ++k)
      for (int d = 0; d < 3; ++d) e[k][d] = mesh.x[3 * n[k + 1] + d] - a[d];
    const double det = e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) - e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
                       e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
    if (det < 0) std::swap(n[2], n[3]);
  }
  mesh.tet_tag = {0, 0, 0};
  Model m;
  m.topo = build_topology(mesh, std::vector<uint8_t>(3, static_cast<uint8_t>(Zone::Fracturable)));
  m.laws = {make_tet_law(2600.0, 50e9, 0.25)};
  m.damping_ratio = {0.0};
  m.tet_material = {0, 0, 0};
  m.joint_props = {{10e6, 20e6, 1.0, 10.0, 30.0, 500e9, 500e9}};
  m.joint_prop.assign(m.topo.joint_count(), 0);
  finish_model(m);
  return m;
}

TEST(JointOutput, BrokenPointsCountsThePointsAndStatusTheMostAdvanced) {
  Simulation sim(three_tets(), SolverSettings{});
  ASSERT_EQ(sim.model().topo.joint_count(), 2);
  sim.precut_joints({1});
  const auto dir = std::filesystem::temp_directory_path() / "jetgroove_joint_output_test";
  std::filesystem::remove_all(dir);
  OutputSeries out(dir, "fdem");
  out.write(sim);
  vtkNew<vtkXMLUnstructuredGridReader> r;
  r->SetFileName((dir / "fdem_joints_00000.vtu").c_str());
  r->Update();
  vtkUnstructuredGrid* g = r->GetOutput();
  ASSERT_EQ(g->GetNumberOfCells(), 2);
  vtkDataArray* nb = g->GetCellData()->GetArray("broken_points");
  vtkDataArray* st = g->GetCellData()->GetArray("status");
  ASSERT_NE(nb, nullptr);
  ASSERT_NE(st, nullptr);
  EXPECT_EQ(nb->GetTuple1(0), 0.0);
  EXPECT_EQ(st->GetTuple1(0), 0.0);
  EXPECT_EQ(nb->GetTuple1(1), 3.0);
  EXPECT_EQ(st->GetTuple1(1), 2.0);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace jetgroove::fdem
