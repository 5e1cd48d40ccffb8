// fdem output: VTK XML .vtu + .pvd series for ParaView (tets with displacement, velocity,
// stress, von Mises, material, grain, mineral, zone, damage; joints as a surface mesh with
// their state, damage, role and flaw flag; legends in model_builder.hpp) and the energy CSV.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "fdem/settings.hpp"
#include "fdem/simulation.hpp"

namespace jetgroove::fdem {

class OutputSeries {
public:
  // Files go to dir: <prefix>_NNNNN.vtu, <prefix>_joints_NNNNN.vtu, <prefix>.pvd,
  // <prefix>_joints.pvd.
  // `sel` picks the tet arrays and whether the joint series is written (default: everything).
  OutputSeries(std::filesystem::path dir, std::string prefix, OutputSelection sel = {});
  void write(const Simulation& sim);
  int frames() const { return static_cast<int>(times_.size()); }
  std::vector<std::string> files() const;  // relative to dir

private:
  void write_pvd(const std::string& name, const std::string& stem) const;
  std::filesystem::path dir_;
  std::string prefix_;
  OutputSelection sel_;
  std::vector<double> times_;
};

// Writes one line per audit: time, step, energies [J], residual, broken/softening joints.
void write_energy_csv(const std::filesystem::path& file, const std::vector<EnergyAudit>& audits);

// von Mises equivalent of a stress stored xx yy zz xy yz xz [Pa].
double von_mises(const double* s6);

}  // namespace jetgroove::fdem
