// Sampling, measures and VTK XML image I/O of pressure maps.
#include "coupling/pressure_map.hpp"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLImageDataWriter.h>

#include <cmath>
#include <cstdio>

#include "common/error.hpp"
#include "common/files.hpp"
#include "common/log.hpp"

namespace jetgroove::coupling {

using common::cat;

PressureMap sample_map(const JetLoad& load, double time, double depth, const MapSettings& m) {
  PressureMap map;
  map.time = time;
  map.depth = depth;
  map.n = m.resolution;
  map.spacing = 2.0 * m.half_width / (m.resolution - 1);
  // Fixed frame: centred on the axis where the jet starts, so that a moving or shifted jet
  // shows up in the pixel values (and in regression differences).
  const auto axis = load.axis(load.table().time.t_start);
  map.origin_x = axis[0] - m.half_width;
  map.origin_y = axis[1] - m.half_width;
  map.back_pressure = load.back_pressure();
  std::vector<double> xyz;
  xyz.reserve(3 * std::size_t(map.n) * map.n);
  for (int iy = 0; iy < map.n; ++iy)
    for (int ix = 0; ix < map.n; ++ix) {
      xyz.push_back(map.origin_x + ix * map.spacing);
      xyz.push_back(map.origin_y + iy * map.spacing);
      xyz.push_back(-depth);
    }
  map.pressure.resize(std::size_t(map.n) * map.n);
  load.pressure_batch(xyz.data(), map.pressure.size(), time, map.pressure.data());
  return map;
}

MapStats map_stats(const PressureMap& m) {
  MapStats st;
  double sx = 0, sy = 0;
  st.peak = -HUGE_VAL;
  for (int iy = 0; iy < m.n; ++iy)
    for (int ix = 0; ix < m.n; ++ix) {
      const double dp = m.pressure[std::size_t(iy) * m.n + ix] - m.back_pressure;
      const double x = m.origin_x + ix * m.spacing, y = m.origin_y + iy * m.spacing;
      // Trapezoid weights: half on edges, quarter on corners.
      const double w = (ix == 0 || ix == m.n - 1 ? 0.5 : 1.0) * (iy == 0 || iy == m.n - 1 ? 0.5 : 1.0);
      const double f = w * dp * m.spacing * m.spacing;
      st.force += f;
      sx += f * x;
      sy += f * y;
      if (dp > st.peak) st.peak = dp, st.peak_x = x, st.peak_y = y;
    }
  st.centre_x = st.force != 0 ? sx / st.force : 0.0;
  st.centre_y = st.force != 0 ? sy / st.force : 0.0;
  return st;
}

namespace {

vtkSmartPointer<vtkDoubleArray> point_array(const char* name, const std::vector<double>& v) {
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(1);
  a->SetNumberOfTuples(vtkIdType(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i) a->SetValue(vtkIdType(i), v[i]);
  return a;
}

void add_field(vtkImageData* img, const char* name, double v) {
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->InsertNextValue(v);
  img->GetFieldData()->AddArray(a);
}

vtkSmartPointer<vtkImageData> image_of(const PressureMap& m) {
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->SetDimensions(m.n, m.n, 1);
  img->SetOrigin(m.origin_x, m.origin_y, -m.depth);
  img->SetSpacing(m.spacing, m.spacing, m.spacing);
  add_field(img, "time", m.time);
  add_field(img, "depth", m.depth);
  add_field(img, "back_pressure", m.back_pressure);
  return img;
}

void write_image(const std::filesystem::path& file, vtkImageData* img) {
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
  common::AtomicPath out(file);
  vtkNew<vtkXMLImageDataWriter> w;
  w->SetFileName(out.tmp().c_str());
  w->SetInputData(img);
  w->SetDataModeToAppended();
  if (w->Write() != 1) throw common::IoError(cat(file.string(), ": VTK could not write the image"));
  out.commit();
}

double field(vtkImageData* img, const char* name, const std::string& file) {
  vtkDataArray* a = img->GetFieldData()->GetArray(name);
  if (!a || a->GetNumberOfTuples() < 1)
    throw common::IoError(cat(file, ": missing field data array '", name, "'"));
  return a->GetComponent(0, 0);
}

}  // namespace

void write_map_vti(const std::filesystem::path& file, const PressureMap& m) {
  auto img = image_of(m);
  std::vector<double> inc(m.pressure.size());
  for (std::size_t i = 0; i < inc.size(); ++i) inc[i] = m.pressure[i] - m.back_pressure;
  img->GetPointData()->AddArray(point_array("pressure", m.pressure));
  img->GetPointData()->AddArray(point_array("increment", inc));
  img->GetPointData()->SetActiveScalars("pressure");
  write_image(file, img);
}

PressureMap read_map_vti(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file)) throw common::IoError(cat(file.string(), ": no such map file"));
  vtkNew<vtkXMLImageDataReader> r;
  r->SetFileName(file.c_str());
  r->Update();
  vtkImageData* img = r->GetOutput();
  int dims[3] = {0, 0, 0};
  if (img) img->GetDimensions(dims);
  if (!img || dims[0] < 2 || dims[0] != dims[1] || dims[2] != 1)
    throw common::IoError(cat(file.string(), ": expected a square 2-D VTK image (n x n x 1), got ",
                              dims[0], " x ", dims[1], " x ", dims[2]));
  vtkDataArray* p = img->GetPointData()->GetArray("pressure");
  if (!p || p->GetNumberOfTuples() != vtkIdType(dims[0]) * dims[1])
    throw common::IoError(cat(file.string(), ": missing point array 'pressure' of ",
                              dims[0] * dims[1], " values"));
  PressureMap m;
  m.n = dims[0];
  double origin[3], spacing[3];
  img->GetOrigin(origin);
  img->GetSpacing(spacing);
  m.origin_x = origin[0];
  m.origin_y = origin[1];
  m.spacing = spacing[0];
  m.time = field(img, "time", file.string());
  m.depth = field(img, "depth", file.string());
  m.back_pressure = field(img, "back_pressure", file.string());
  m.pressure.resize(std::size_t(m.n) * m.n);
  for (std::size_t i = 0; i < m.pressure.size(); ++i) m.pressure[i] = p->GetComponent(vtkIdType(i), 0);
  return m;
}

void write_difference_vti(const std::filesystem::path& file, const PressureMap& run,
                          const PressureMap& golden, double atol, double rtol) {
  auto img = image_of(golden);
  const std::size_t n = golden.pressure.size();
  std::vector<double> diff(n, 0.0), tol(n), out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double a = i < run.pressure.size() ? run.pressure[i] : std::nan("");
    diff[i] = a - golden.pressure[i];
    tol[i] = atol + rtol * std::abs(golden.pressure[i]);
    out[i] = std::abs(diff[i]) <= tol[i] ? 0.0 : 1.0;
  }
  std::vector<double> run_p(run.pressure);
  run_p.resize(n, std::nan(""));
  img->GetPointData()->AddArray(point_array("run", run_p));
  img->GetPointData()->AddArray(point_array("golden", golden.pressure));
  img->GetPointData()->AddArray(point_array("difference", diff));
  img->GetPointData()->AddArray(point_array("tolerance", tol));
  img->GetPointData()->AddArray(point_array("out_of_tolerance", out));
  img->GetPointData()->SetActiveScalars("difference");
  write_image(file, img);
}

std::string map_file_name(std::size_t ti, std::size_t di) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "map_t%02zu_d%02zu.vti", ti, di);
  return buf;
}

}  // namespace jetgroove::coupling
