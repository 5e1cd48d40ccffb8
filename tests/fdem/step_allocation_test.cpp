// The time-step loop allocates nothing (issue 5 design rule; issue 9 acceptance 5): a counting
// global operator new around the steps of Simulation::run.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "fdem/node_kernel.hpp"
#include "fdem/simulation.hpp"
#include "fdem_test_util.hpp"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
// The nothrow pair too, so that every new/delete in the process goes through malloc/free
// (libraries that use new(nothrow) would otherwise free sanitizer-new'd memory).
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  return std::malloc(n ? n : 1);
}
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }

namespace jetgroove::fdem {
namespace {

TEST(StepLoop, AllocatesNothing) {
  TetMesh mesh = testing::structured_box(6, 2, 2, 0.06, 0.02, 0.02);
  Model m;
  m.topo = build_topology(mesh, {});
  m.laws = {make_tet_law(2500.0, 50e9, 0.2)};
  m.damping_ratio = {0.05};
  m.joint_props = {{2e6, 4e6, 0.6, 20.0, 60.0, 500e9, 500e9}};
  PressureLoad l;
  l.faces = faces_on_plane(m.topo, 0, 0.06, 1e-9);
  l.pressure = -3e6;
  l.scale = TimeFunction{{0, 1e-4}, {0, 1}};
  m.loads.push_back(l);
  PressureLoad f;  // a field load exercises the scratch buffers and the callable
  f.faces = faces_on_plane(m.topo, 2, 0.02, 1e-9);
  f.field = [](const double* xyz, std::size_t n, double, double* p) {
    for (std::size_t i = 0; i < n; ++i) p[i] = 1e5 * (1.0 + xyz[3 * i]);
  };
  m.loads.push_back(f);
  m.gravity[2] = -9.81;
  finish_model(m);
  for (int32_t n : nodes_of_faces(m.topo, faces_on_plane(m.topo, 0, 0.0, 1e-9))) m.fixed[n] = kFixAll;
  // The absorbing dashpots on a loaded face set (x = 0.06) and an unloaded one (y = 0).
  std::vector<int32_t> absorbing = faces_on_plane(m.topo, 0, 0.06, 1e-9), side = faces_on_plane(m.topo, 1, 0.0, 1e-9);
  absorbing.insert(absorbing.end(), side.begin(), side.end());
  m.absorbing = make_absorbing_faces(m.topo, m.laws, m.tet_material, absorbing);
  SolverSettings ss;
  ss.audit_interval = 10;
  ss.thermo_interval = 1e9;  // the thermo line formats a string; it is not part of a step
  ss.parallel_min = 0;       // include the OpenMP regions
  Simulation sim(std::move(m), ss);
  sim.run(10 * sim.dt());  // warm-up: scratch buffers sized, OpenMP pool started
  g_allocations = 0;
  // run() sizes the audit history once before its loop; count from the first step's end.
  sim.run(2e-5, [](const Simulation&) { g_counting = true; }, 1);
  g_counting = false;
  EXPECT_GT(sim.step_count(), 100);
  EXPECT_EQ(g_allocations.load(), 0) << "allocations inside the step loop";
}

}  // namespace
}  // namespace jetgroove::fdem
