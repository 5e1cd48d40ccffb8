// Writes the HDF5 entries of the bad-input catalogue (tests/bad_inputs/profiles_h5/ and
// tests/bad_inputs/boundary_table/) and the valid seed of the boundary-table fuzzer: each bad
// file is a valid file from the real writer with exactly one defect. Run after a format change:
//   build-reliability/tests/reliability/make_h5_bad_inputs /work/main/tests
#include <H5Cpp.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

#include "cfd/profiles/pressure_profiles.hpp"
#include "common/h5.hpp"
#include "coupling/table/boundary_table.hpp"
#include "tests/reliability/tiny_simulation.hpp"

namespace fs = std::filesystem;
namespace h5 = jetgroove::common::h5;
using jetgroove::cfd::Profile;
using jetgroove::cfd::ProfileSet;
using jetgroove::coupling::BoundaryTable;

namespace {

// Two profiles of a 1 mm nozzle at Pb = 20 MPa: a made-up but valid set (the content is not
// physics here, only the structure matters).
ProfileSet valid_profiles() {
  ProfileSet set;
  set.nozzle = {1e-3, 2e-3, 240e6, 20e6, 1007.0, 1e-3};
  set.source = "import:bad_inputs";
  for (double s : {3e-3, 6e-3}) {
    Profile pr;
    pr.standoff = s;
    pr.r = {0.0, 0.25e-3, 0.5e-3, 1e-3, 2e-3};
    for (double r : pr.r) pr.p.push_back(20e6 + 100e6 * std::exp(-r * r / (s * s / 9)));
    pr.force = jetgroove::cfd::force_integral(pr.r, pr.p, 20e6);
    pr.exit_velocity = pr.mass_flow = pr.momentum_flux = pr.cd = pr.cv = std::nan("");
    set.profiles.push_back(pr);
  }
  return set;
}

BoundaryTable valid_table() {
  BoundaryTable t;
  t.r = {0.0, 0.5e-3, 1e-3, 2e-3};
  t.s = {2e-3, 4e-3};
  t.dp = {100e6, 60e6, 20e6, 1e6, 50e6, 40e6, 25e6, 5e6};
  t.back_pressure = 20e6;
  t.nozzle_height = 3e-3;
  t.nozzle_diameter = 1e-3;
  t.fit.shape = "quadratic";
  t.fit.standoff = t.s;
  t.fit.p0 = {100e6, 50e6};
  t.fit.width = {1.5e-3, 2.5e-3};
  t.fit.exponent = {2.0, 2.0};
  t.fit.p_core = 100e6;
  t.fit.x_c = 6.2e-3;
  t.provenance["pressure_profiles.h5"] = "0000";
  return t;
}

void replace_attr(H5::H5Object& o, const std::string& name, const std::string& v) {
  if (o.attrExists(name)) o.removeAttr(name);
  h5::set_attr(o, name, v);
}
void replace_attr(H5::H5Object& o, const std::string& name, double v) {
  if (o.attrExists(name)) o.removeAttr(name);
  h5::set_attr(o, name, v);
}
void replace_attr(H5::H5Object& o, const std::string& name, long long v) {
  if (o.attrExists(name)) o.removeAttr(name);
  h5::set_attr(o, name, v);
}

// Rewrites dataset `name` of g with new values / shape and a `units` attribute (if not "").
void replace_dataset(H5::Group& g, const std::string& name, const std::vector<double>& v,
                     const std::vector<hsize_t>& dims, const std::string& units) {
  g.unlink(name);
  h5::write_doubles(g, name, v, dims);
  if (!units.empty()) {
    H5::DataSet ds = g.openDataSet(name);
    h5::set_attr(ds, "units", units);
  }
}

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

void truncate_copy(const fs::path& from, const fs::path& to) {
  const auto n = fs::file_size(from);
  std::ifstream in(from, std::ios::binary);
  std::string bytes(n / 2, '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  write_text(to, bytes);
}

// Copies a valid file to dir/name and applies `edit` to it.
void mutate(const fs::path& valid, const fs::path& dir, const std::string& name,
            const std::function<void(H5::H5File&)>& edit) {
  const fs::path out = dir / name;
  fs::copy_file(valid, out, fs::copy_options::overwrite_existing);
  H5::H5File f(out.string(), H5F_ACC_RDWR);
  edit(f);
  std::cout << out.string() << "\n";
}

void make_profiles(const fs::path& dir) {
  fs::create_directories(dir);
  const fs::path valid = dir / "valid.tmp.h5";
  jetgroove::cfd::write_profiles(valid, valid_profiles());
  write_text(dir / "not_hdf5.h5", "standoff [m],r [m],p [Pa]\n0.003,0,1e8\n");
  truncate_copy(valid, dir / "truncated.h5");
  mutate(valid, dir, "wrong_schema.h5", [](H5::H5File& f) {
    H5::Group g = f.openGroup("/");
    replace_attr(g, "schema", std::string("jetgroove.boundary_table"));
  });
  mutate(valid, dir, "future_version.h5", [](H5::H5File& f) {
    H5::Group g = f.openGroup("/");
    replace_attr(g, "schema_version", 2LL);
  });
  mutate(valid, dir, "missing_profiles_group.h5", [](H5::H5File& f) { f.unlink("profiles"); });
  mutate(valid, dir, "missing_force.h5", [](H5::H5File& f) { f.openGroup("/profiles/s_000").removeAttr("force"); });
  mutate(valid, dir, "missing_r.h5", [](H5::H5File& f) { f.openGroup("/profiles/s_000").unlink("r"); });
  mutate(valid, dir, "radii_not_increasing.h5", [](H5::H5File& f) {
    H5::Group g = f.openGroup("/profiles/s_001");
    replace_dataset(g, "r", {0.0, 0.5e-3, 0.25e-3, 1e-3, 2e-3}, {}, "m");
  });
  mutate(valid, dir, "nan_pressure.h5", [](H5::H5File& f) {
    H5::Group g = f.openGroup("/profiles/s_000");
    std::vector<double> p = h5::read_doubles(g, "p");
    p[2] = std::nan("");
    replace_dataset(g, "p", p, {}, "Pa");
  });
  mutate(valid, dir, "group_gap.h5", [](H5::H5File& f) { f.move("/profiles/s_001", "/profiles/s_002"); });
  mutate(valid, dir, "standoffs_not_increasing.h5", [](H5::H5File& f) {
    H5::Group g = f.openGroup("/profiles/s_001");
    replace_attr(g, "standoff", 3e-3);
  });
  fs::remove(valid);
}

void make_tables(const fs::path& dir, const fs::path& seed_dir) {
  fs::create_directories(dir);
  fs::create_directories(seed_dir);
  const fs::path valid = seed_dir / "valid_table.h5";
  jetgroove::coupling::write_boundary_table(valid, valid_table());
  write_text(dir / "empty_file.h5", "");
  truncate_copy(valid, dir / "truncated.h5");
  mutate(valid, dir, "future_version.h5", [](H5::H5File& f) {
    H5::Group g = f.openGroup("/");
    replace_attr(g, "schema_version", 9LL);
  });
  mutate(valid, dir, "missing_grid.h5", [](H5::H5File& f) { f.unlink("grid"); });
  mutate(valid, dir, "dp_shape_mismatch.h5", [](H5::H5File& f) {
    H5::Group g = f.openGroup("/grid");
    replace_dataset(g, "r", {0.0, 0.5e-3, 1e-3}, {}, "m");
  });
  mutate(valid, dir, "r_units_mm.h5", [](H5::H5File& f) {
    H5::DataSet ds = f.openDataSet("/grid/r");
    replace_attr(ds, "units", std::string("mm"));
  });
  mutate(valid, dir, "r_rank2.h5", [](H5::H5File& f) {
    H5::Group g = f.openGroup("/grid");
    replace_dataset(g, "r", {0.0, 0.5e-3, 1e-3, 2e-3}, {1, 4}, "m");
  });
  mutate(valid, dir, "s_not_increasing.h5", [](H5::H5File& f) {
    H5::Group g = f.openGroup("/grid");
    replace_dataset(g, "s", {2e-3, 2e-3}, {}, "m");
  });
  mutate(valid, dir, "nan_dp.h5", [](H5::H5File& f) {
    H5::Group g = f.openGroup("/grid");
    std::vector<double> dp = h5::read_doubles(g, "dp");
    dp[5] = std::nan("");
    replace_dataset(g, "dp", dp, {2, 4}, "Pa");
  });
  mutate(valid, dir, "unknown_ramp_shape.h5", [](H5::H5File& f) {
    H5::Group g = f.openGroup("/time");
    replace_attr(g, "ramp_shape", std::string("cubic"));
  });
  mutate(valid, dir, "missing_t_ramp.h5", [](H5::H5File& f) { f.openGroup("/time").removeAttr("t_ramp"); });
  mutate(valid, dir, "unknown_path_kind.h5", [](H5::H5File& f) {
    H5::Group g = f.openGroup("/path");
    replace_attr(g, "kind", std::string("spiral"));
  });
  mutate(valid, dir, "fit_length_mismatch.h5", [](H5::H5File& f) {
    H5::Group g = f.openGroup("/fit");
    replace_dataset(g, "p0", {100e6}, {}, "Pa");
  });
  mutate(valid, dir, "negative_nozzle_height.h5", [](H5::H5File& f) {
    H5::Group g = f.openGroup("/");
    replace_attr(g, "nozzle_height", -3e-3);
  });
}

// Checkpoints (fdem::read_checkpoint): a valid one of the tiny simulation after 10 steps, then
// one defect each.
void make_checkpoints(const fs::path& dir) {
  fs::create_directories(dir);
  jetgroove::fdem::Simulation sim = jetgroove::fdem::testing::tiny_simulation();
  sim.run(10.5 * sim.dt());
  const fs::path tmp = dir / "valid.tmp";
  const fs::path valid = jetgroove::fdem::write_checkpoint(tmp, jetgroove::fdem::testing::kTinyIdentity, sim, {});
  truncate_copy(valid, dir / "truncated.h5");
  mutate(valid, dir, "future_version.h5", [](H5::H5File& f) { replace_attr(f, "version", 99LL); });
  mutate(valid, dir, "another_case.h5", [](H5::H5File& f) { replace_attr(f, "config_sha256", std::string("another-case")); });
  mutate(valid, dir, "missing_positions.h5", [](H5::H5File& f) { f.openGroup("simulation").unlink("x"); });
  mutate(valid, dir, "another_model.h5", [](H5::H5File& f) {
    H5::Group g = f.openGroup("simulation");
    g.unlink("v");
    h5::write_doubles(g, "v", std::vector<double>(9, 0.0));
  });
  mutate(valid, dir, "not_a_checkpoint.h5", [](H5::H5File& f) { replace_attr(f, "schema", std::string("jetgroove.boundary_table")); });
  fs::remove_all(tmp);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_h5_bad_inputs <tests dir>\n");
    return 1;
  }
  const fs::path tests = argv[1];
  try {
    make_profiles(tests / "bad_inputs" / "profiles_h5");
    make_tables(tests / "bad_inputs" / "boundary_table", tests / "fuzz" / "corpus" / "boundary_table");
    make_checkpoints(tests / "bad_inputs" / "checkpoint");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_h5_bad_inputs: %s\n", e.what());
    return 1;
  } catch (const H5::Exception& e) {
    std::fprintf(stderr, "make_h5_bad_inputs: HDF5: %s\n", e.getDetailMsg().c_str());
    return 1;
  }
  return 0;
}
