// One OpenFOAM case per standoff: the mesh plan (block sizes, cell counts, gradings), the
// boundary values, and the case directory written from the templates in cfd/templates/.
#pragma once
#include <filesystem>
#include <map>
#include <string>

#include "cfd/cfd_settings.hpp"
#include "common/nozzle.hpp"

namespace jetgroove::cfd {

// Geometry and block structure of the wedge (x = jet axis, y = radius; all lengths in m).
struct MeshPlan {
  double bore_length = 0, nozzle_radius = 0, tip_radius = 0, outer_radius = 0, standoff = 0;  // [m]
  int n_bore_x = 0, n_gap_x = 0, n_core_r = 0, n_tip_r = 0, n_outer_r = 0;  // cells per block edge
  double grade_tip_r = 1, grade_outer_r = 1;  // [-] last / first cell size along the radius
  double exit_plane_x = 0;                    // [m] sampling plane inside the last bore cell layer
  double probe_x = 0, probe_r = 0;            // [m] stagnation probe: target-side cell on the axis
  double wedge_angle = 1;                     // [deg]
  long long cell_count() const {
    return static_cast<long long>(n_bore_x + n_gap_x) * n_core_r +
           static_cast<long long>(n_gap_x) * (n_tip_r + n_outer_r);
  }
};

MeshPlan plan_mesh(const common::NozzleSetting& nozzle, const CfdSettings& s, double standoff);

// Cells n and grading g (last/first) of a geometric progression that starts at size h0,
// grows by about q per cell and exactly fills `length`; end_size receives the last size * q.
struct Progression {
  int n = 1;
  double grading = 1, next_size = 0;
};
Progression geometric_cells(double h0, double q, double length);

// @NAME@ -> text for every placeholder in the templates.
std::map<std::string, std::string> case_substitutions(const common::NozzleSetting& nozzle, const CfdSettings& s,
                                                      const MeshPlan& plan);

// Copies template_dir into case_dir, replacing placeholders. A placeholder without a value
// (or a value nobody used) is an InternalError: templates and code must agree.
void write_case(const std::filesystem::path& template_dir, const std::filesystem::path& case_dir,
                const std::map<std::string, std::string>& subst);

// cfd/templates of the source tree.
std::filesystem::path default_template_dir();

}  // namespace jetgroove::cfd
