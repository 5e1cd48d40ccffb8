// VTK XML series and CSV writers (see output.hpp).
#include "fdem/output.hpp"

#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <cmath>
#include <cstdio>
#include <sstream>

#include "common/error.hpp"
#include "common/files.hpp"
#include "common/log.hpp"
#include "fdem/model_builder.hpp"

namespace jetgroove::fdem {

using common::cat;

double von_mises(const double* s) {
  const double a = s[0] - s[1], b = s[1] - s[2], c = s[2] - s[0];
  return std::sqrt(0.5 * (a * a + b * b + c * c) + 3.0 * (s[3] * s[3] + s[4] * s[4] + s[5] * s[5]));
}

namespace {

vtkSmartPointer<vtkDoubleArray> array(const char* name, int comps, vtkIdType n) {
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(comps);
  a->SetNumberOfTuples(n);
  return a;
}

vtkSmartPointer<vtkIntArray> iarray(const char* name, vtkIdType n) {
  auto a = vtkSmartPointer<vtkIntArray>::New();
  a->SetName(name);
  a->SetNumberOfTuples(n);
  return a;
}

void write_grid(vtkUnstructuredGrid* g, const std::filesystem::path& file) {
  common::AtomicPath ap(file);
  vtkNew<vtkXMLUnstructuredGridWriter> w;
  w->SetFileName(ap.tmp().string().c_str());
  w->SetInputData(g);
  w->SetDataModeToAppended();
  w->EncodeAppendedDataOff();
  if (w->Write() != 1) throw common::IoError(cat(file.string(), ": VTK could not write the file"));
  ap.commit();
}

// Per-tet damage: largest mean softening progress of the joints on its faces [-].
std::vector<double> tet_damage(const Simulation& sim, const std::vector<double>& jd) {
  const Topology& t = sim.model().topo;
  std::vector<double> d(t.tet_count(), 0.0);
  for (int32_t j = 0; j < t.joint_count(); ++j)
    for (int s = 0; s < 2; ++s) {
      double& v = d[t.joint_tets[2 * j + s]];
      v = std::max(v, jd[j]);
    }
  return d;
}

// Point arrays: displacement and velocity [m, m/s].
void add_point_arrays(const Simulation& sim, const OutputSelection& sel, vtkUnstructuredGrid* g) {
  const Topology& t = sim.model().topo;
  if (sel.wants("displacement")) {
    auto disp = array("displacement", 3, t.n_nodes);
    for (int32_t i = 0; i < t.n_nodes; ++i) {
      const double* x = &sim.x()[3 * i];
      const double u[3] = {x[0] - t.x0[3 * i], x[1] - t.x0[3 * i + 1], x[2] - t.x0[3 * i + 2]};
      disp->SetTuple(i, u);
    }
    g->GetPointData()->AddArray(disp);
  }
  if (sel.wants("velocity")) {
    auto vel = array("velocity", 3, t.n_nodes);
    for (int32_t i = 0; i < t.n_nodes; ++i) vel->SetTuple(i, &sim.v()[3 * i]);
    g->GetPointData()->AddArray(vel);
  }
}

// Cell arrays: stress [Pa], von Mises [Pa], damage [-] and the integer labels.
void add_cell_arrays(const Simulation& sim, const OutputSelection& sel, vtkUnstructuredGrid* g) {
  const Model& m = sim.model();
  const int32_t nt = m.topo.tet_count();
  if (sel.wants("stress") || sel.wants("von_mises")) {
    const std::vector<double> s6 = sim.tet_stress();
    auto stress = array("stress", 6, nt), vm = array("von_mises", 1, nt);
    for (int32_t e = 0; e < nt; ++e) {
      stress->SetTuple(e, &s6[6 * e]);
      vm->SetValue(e, von_mises(&s6[6 * e]));
    }
    if (sel.wants("stress")) g->GetCellData()->AddArray(stress);
    if (sel.wants("von_mises")) g->GetCellData()->AddArray(vm);
  }
  if (sel.wants("damage")) {
    const std::vector<double> dmg = tet_damage(sim, sim.joint_damage());
    auto dam = array("damage", 1, nt);
    for (int32_t e = 0; e < nt; ++e) dam->SetValue(e, dmg[e]);
    g->GetCellData()->AddArray(dam);
  }
  const auto labels = [&](const char* name, const auto& values) {
    if (!sel.wants(name)) return;
    auto a = iarray(name, nt);
    for (int32_t e = 0; e < nt; ++e) a->SetValue(e, values[e]);
    g->GetCellData()->AddArray(a);
  };
  labels("material", m.tet_material);
  labels("grain", m.tet_grain);
  if (sel.wants("mineral")) labels("mineral", tet_mineral_labels(m));
  if (sel.wants("zone")) labels("zone", tet_zone_labels(m));
}

void write_tets(const Simulation& sim, const OutputSelection& sel, const std::filesystem::path& file) {
  const Topology& t = sim.model().topo;
  vtkNew<vtkUnstructuredGrid> g;
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(t.n_nodes);
  for (int32_t i = 0; i < t.n_nodes; ++i) {
    const double* x = &sim.x()[3 * i];
    pts->SetPoint(i, x[0], x[1], x[2]);
  }
  g->SetPoints(pts);
  g->Allocate(t.tet_count());
  for (int32_t e = 0; e < t.tet_count(); ++e) {
    vtkIdType ids[4];
    for (int c = 0; c < 4; ++c) ids[c] = t.tet_nodes[4 * e + c];
    g->InsertNextCell(VTK_TETRA, 4, ids);
  }
  add_point_arrays(sim, sel, g);
  add_cell_arrays(sim, sel, g);
  write_grid(g, file);
}

// Joints as triangles on their current mid-surface; per joint its state (status: the most
// advanced of its points, 0 intact, 1 softening, 2 broken; broken_points: how many of its 3
// points are broken), damage, opening, material row, role and flaw flag.
void write_joints(const Simulation& sim, const std::filesystem::path& file) {
  const Topology& t = sim.model().topo;
  const int32_t nj = t.joint_count();
  vtkNew<vtkUnstructuredGrid> g;
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(3 * static_cast<vtkIdType>(nj));
  g->Allocate(nj);
  const std::vector<double> jd = sim.joint_damage();
  auto dam = array("damage", 1, nj), open = array("opening", 1, nj);
  auto status = iarray("status", nj), mode = iarray("failure_mode", nj), nbroken = iarray("broken_points", nj);
  auto prop = iarray("joint_material", nj), role = iarray("role", nj), flaw = iarray("flaw", nj);
  const std::vector<uint8_t> roles = joint_role_labels(sim.model());
  const std::vector<uint8_t> flaws = joint_flaw_labels(sim.model(), roles);
  const auto& st = sim.joint_state();
  for (int32_t j = 0; j < nj; ++j) {
    double gap = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double* a = &sim.x()[3 * t.joint_nodes[6 * j + i]];
      const double* b = &sim.x()[3 * t.joint_nodes[6 * j + 3 + i]];
      pts->SetPoint(3 * j + i, 0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2]));
      gap = std::max(gap, std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                                    (a[2] - b[2]) * (a[2] - b[2])));
    }
    const vtkIdType ids[3] = {3 * j, 3 * j + 1, 3 * j + 2};
    g->InsertNextCell(VTK_TRIANGLE, 3, ids);
    int s = 0, md = 0, nb = 0;
    for (int p = 0; p < kJointPoints; ++p) {
      s = std::max(s, static_cast<int>(st[kJointPoints * j + p].status));
      md |= static_cast<int>(st[kJointPoints * j + p].mode);
      nb += st[kJointPoints * j + p].status == JointStatus::Broken;
    }
    dam->SetValue(j, jd[j]);
    open->SetValue(j, gap);
    status->SetValue(j, s);
    nbroken->SetValue(j, nb);
    mode->SetValue(j, md);
    prop->SetValue(j, sim.model().joint_prop[j]);
    role->SetValue(j, roles[j]);
    flaw->SetValue(j, flaws[j]);
  }
  g->SetPoints(pts);
  g->GetCellData()->AddArray(dam);
  g->GetCellData()->AddArray(open);
  g->GetCellData()->AddArray(status);
  g->GetCellData()->AddArray(mode);
  g->GetCellData()->AddArray(nbroken);
  g->GetCellData()->AddArray(prop);
  g->GetCellData()->AddArray(role);
  g->GetCellData()->AddArray(flaw);
  write_grid(g, file);
}

std::string frame_name(const std::string& stem, int k) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "_%05d.vtu", k);
  return stem + buf;
}

}  // namespace

OutputSeries::OutputSeries(std::filesystem::path dir, std::string prefix, OutputSelection sel)
    : dir_(std::move(dir)), prefix_(std::move(prefix)), sel_(std::move(sel)) {
  std::filesystem::create_directories(dir_);
}

void OutputSeries::write(const Simulation& sim) {
  const int k = frames();
  const bool joints = sel_.joints && sim.model().topo.joint_count() > 0;
  write_tets(sim, sel_, dir_ / frame_name(prefix_, k));
  if (joints) write_joints(sim, dir_ / frame_name(prefix_ + "_joints", k));
  times_.push_back(sim.time());
  write_pvd(prefix_ + ".pvd", prefix_);
  if (joints) write_pvd(prefix_ + "_joints.pvd", prefix_ + "_joints");
}

void OutputSeries::write_pvd(const std::string& name, const std::string& stem) const {
  std::ostringstream os;
  os.precision(12);
  os << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n"
        "  <Collection>\n";
  for (int k = 0; k < frames(); ++k)
    os << "    <DataSet timestep=\"" << times_[k] << "\" part=\"0\" file=\""
       << frame_name(stem, k) << "\"/>\n";
  os << "  </Collection>\n</VTKFile>\n";
  common::write_file_atomic(dir_ / name, os.str());
}

std::vector<std::string> OutputSeries::files() const {
  if (!sel_.joints) return {prefix_ + ".pvd"};
  return {prefix_ + ".pvd", prefix_ + "_joints.pvd"};
}

void write_energy_csv(const std::filesystem::path& file, const std::vector<EnergyAudit>& audits) {
  std::ostringstream os;
  os.precision(12);
  os << "time_s,step,external_J,kinetic_J,elastic_J,joint_elastic_J,fracture_J,damping_J,"
        "residual_J,relative_residual,broken_joints,softening_joints,removed_J,contact_J\n";
  for (const auto& a : audits)
    os << a.time << ',' << a.step << ',' << a.external << ',' << a.kinetic << ',' << a.elastic
       << ',' << a.joint_elastic << ',' << a.fracture << ',' << a.damping << ',' << a.residual
       << ',' << a.relative << ',' << a.broken_joints << ',' << a.softening_joints << ','
       << a.removed << ',' << a.contact << '\n';
  common::write_file_atomic(file, os.str());
}

}  // namespace jetgroove::fdem
