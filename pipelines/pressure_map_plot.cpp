// Writes the table as CSV and runs pipelines/plot/pressure_map.py, as common/plot does for lines.
#include "pipelines/pressure_map_plot.hpp"

#include <sstream>

#include "common/error.hpp"
#include "common/files.hpp"
#include "common/log.hpp"
#include "common/plot.hpp"
#include "coupling/table/boundary_table.hpp"

namespace jetgroove::pipelines {

using common::cat;

void plot_pressure_map(const std::filesystem::path& table_h5, const std::filesystem::path& png) {
  const coupling::BoundaryTable t = coupling::read_boundary_table(table_h5);
  const double r_max_shown = 3.0 * t.nozzle_diameter;
  size_t nr = 0;
  while (nr < t.r.size() && (nr < 2 || t.r[nr] <= r_max_shown)) ++nr;
  std::ostringstream os;
  os.precision(8);
  os << "Boundary table: jet increment over Pb (" << t.fit.shape << ")\n";
  auto row = [&os](const double* v, size_t n, double scale) {
    for (size_t j = 0; j < n; ++j) os << (j ? "," : "") << v[j] * scale;
    os << "\n";
  };
  row(t.r.data(), nr, 1e3);
  row(t.s.data(), t.s.size(), 1e3);
  row(&t.nozzle_height, 1, 1e3);
  for (size_t i = 0; i < t.s.size(); ++i) row(t.dp.data() + i * t.r.size(), nr, 1e-6);
  const std::filesystem::path data = png.string() + ".data.csv";
  common::write_file_atomic(data, os.str());
  try {
    common::run_plot_script("pipelines/plot/pressure_map.py", data, png, "plotting the pressure map");
  } catch (...) {
    std::filesystem::remove(data);
    throw;
  }
  std::filesystem::remove(data);
}

}  // namespace jetgroove::pipelines
