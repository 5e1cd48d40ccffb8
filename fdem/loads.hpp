// Surface pressure loads on boundary face sets: uniform with a time function, or from a
// field such as the coupling's JetLoad, integrated with a 3-point rule per triangle on the
// current (deformed) faces, traction -p n along the current outward normal.
#pragma once
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "fdem/tet_kernel.hpp"
#include "fdem/topology.hpp"

namespace jetgroove::fdem {

// Piecewise-linear factor f(t) [-] through (t_i, f_i), constant beyond the ends; empty = 1.
struct TimeFunction {
  std::vector<double> t;  // [s] strictly increasing
  std::vector<double> f;  // [-]
  double operator()(double time) const;
};

// Absolute pressure at n points: xyz interleaved [3n] [m], time [s], p_out[n] [Pa].
using PressureField = std::function<void(const double* xyz, std::size_t n, double t, double* p)>;

struct PressureLoad {
  std::string name;
  std::vector<int32_t> faces;  // boundary face ids (Topology::face_nodes rows)
  double pressure = 0.0;       // [Pa] uniform value, used when field is empty
  TimeFunction scale;          // multiplies the uniform value or the field [-]
  PressureField field;         // optional spatial field
  // Scratch for the field evaluation, sized once by prepare(): no allocation per step.
  std::vector<double> qp_xyz;  // [9 faces] quadrature points [m]
  std::vector<double> qp_p;    // [3 faces] pressures [Pa]
  void prepare();
};

// Viscous absorbing boundary (Lysmer and Kuhlemeyer 1969): dashpots on boundary faces with
// traction t = -(z_p (v.n) n + z_s (v - (v.n) n)), impedances z = rho c of the face's own tet
// (c_p, c_s its P and S wave speeds), so a plane wave meeting the face at normal incidence
// leaves instead of reflecting. Lumped: each corner gets A / 3 of the traction at its own
// velocity. Its work enters the audit as (negative) external work, like any face force.
struct AbsorbingFaces {
  std::vector<int32_t> faces;  // boundary face ids (Topology::face_nodes rows), each once
  std::vector<double> zp, zs;  // [faces] rho c_p, rho c_s [Pa s/m]
  bool empty() const { return faces.empty(); }
};

// The impedances of each face's tet from its law (rho as the model holds it, i.e. mass-scaled).
AbsorbingFaces make_absorbing_faces(const Topology& topo, const std::vector<TetLaw>& laws,
                                    const std::vector<int32_t>& tet_material, std::vector<int32_t> faces);

// Adds the dashpot forces at positions x [3N] [m] and velocities v [3N] [m/s] to f_face [9F]
// (zero_faces first clears them: other face forces are written by pressure_forces in between).
void zero_faces(const std::vector<int32_t>& faces, double* f_face);
void absorbing_forces(const Topology& topo, const double* x, const double* v, const AbsorbingFaces& a,
                      double* f_face, int64_t parallel_min = 0);

// Barycentric coordinates of the 3-point (degree-2) triangle rule, weights 1/3.
constexpr double kFaceQuadBary[3][3] = {
    {2.0 / 3.0, 1.0 / 6.0, 1.0 / 6.0}, {1.0 / 6.0, 2.0 / 3.0, 1.0 / 6.0},
    {1.0 / 6.0, 1.0 / 6.0, 2.0 / 3.0}};

// Recomputes the face forces f_face [9F] (forces ON the 3 face nodes [N]) of every loaded
// face at positions x [3N] [m] and time t [s]. Unloaded faces keep zero.
// Serial below parallel_min faces in all (the field loads' quadrature points: per load).
void pressure_forces(const Topology& topo, const double* x, double t,
                     std::vector<PressureLoad>& loads, double* f_face, int64_t parallel_min = 0);

}  // namespace jetgroove::fdem
