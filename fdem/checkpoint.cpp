// HDF5 checkpoints (see checkpoint.hpp), including Simulation::save_state / load_state, which
// live here to keep HDF5 out of the solver's translation unit.
#include "fdem/checkpoint.hpp"

#include <H5Cpp.h>
#include <omp.h>

#include <algorithm>
#include <cstdio>

#include "common/error.hpp"
#include "common/files.hpp"
#include "common/h5.hpp"
#include "common/log.hpp"

namespace jetgroove::fdem {

namespace fs = std::filesystem;
using common::cat;

namespace ckpt {

void write_i32(H5::Group& g, const std::string& name, const std::vector<int32_t>& v) {
  common::h5::write_ints(g, name, std::vector<long long>(v.begin(), v.end()));
}
void write_u8(H5::Group& g, const std::string& name, const std::vector<uint8_t>& v) {
  common::h5::write_ints(g, name, std::vector<long long>(v.begin(), v.end()));
}
void write_f64(H5::Group& g, const std::string& name, const std::vector<double>& v) {
  common::h5::write_doubles(g, name, v);
}

namespace {
template <class T>
void check_size(const H5::Group& g, const std::string& name, const std::vector<T>& v, size_t expected) {
  if (expected != kAnySize && v.size() != expected)
    throw common::IoError(cat(common::h5::where(g), "/", name, ": expected ", expected, " values, found ",
                              v.size(), " (checkpoint of another model?)"));
}
template <class T>
std::vector<T> read_int_as(const H5::Group& g, const std::string& name, size_t expected, long long lo, long long hi) {
  const std::vector<long long> raw = common::h5::read_ints(g, name);
  check_size(g, name, raw, expected);
  std::vector<T> out(raw.size());
  for (size_t i = 0; i < raw.size(); ++i) {
    if (raw[i] < lo || raw[i] > hi)
      throw common::IoError(cat(common::h5::where(g), "/", name, ": value ", raw[i], " at index ", i,
                                " outside [", lo, ", ", hi, "]"));
    out[i] = static_cast<T>(raw[i]);
  }
  return out;
}
}  // namespace

std::vector<int32_t> read_i32(const H5::Group& g, const std::string& name, size_t expected) {
  return read_int_as<int32_t>(g, name, expected, INT32_MIN, INT32_MAX);
}
std::vector<uint8_t> read_u8(const H5::Group& g, const std::string& name, size_t expected) {
  return read_int_as<uint8_t>(g, name, expected, 0, 255);
}
std::vector<double> read_f64(const H5::Group& g, const std::string& name, size_t expected) {
  std::vector<double> v = common::h5::read_doubles(g, name);
  check_size(g, name, v, expected);
  return v;
}

}  // namespace ckpt

namespace {

constexpr int kAuditColumns = 15;

std::vector<double> pack_audits(const std::vector<EnergyAudit>& audits) {
  std::vector<double> out;
  out.reserve(kAuditColumns * audits.size());
  for (const auto& a : audits) {
    const double row[kAuditColumns] = {a.time, static_cast<double>(a.step), a.external, a.kinetic, a.elastic,
                                       a.joint_elastic, a.fracture, a.damping, a.residual, a.relative,
                                       a.removed, a.contact, static_cast<double>(a.broken_joints),
                                       static_cast<double>(a.softening_joints), 0.0};
    out.insert(out.end(), row, row + kAuditColumns);
  }
  return out;
}

std::vector<EnergyAudit> unpack_audits(const std::vector<double>& v) {
  std::vector<EnergyAudit> out(v.size() / kAuditColumns);
  for (size_t i = 0; i < out.size(); ++i) {
    const double* r = &v[kAuditColumns * i];
    EnergyAudit& a = out[i];
    a.time = r[0];
    a.step = static_cast<int64_t>(r[1]);
    a.external = r[2];
    a.kinetic = r[3];
    a.elastic = r[4];
    a.joint_elastic = r[5];
    a.fracture = r[6];
    a.damping = r[7];
    a.residual = r[8];
    a.relative = r[9];
    a.removed = r[10];
    a.contact = r[11];
    a.broken_joints = static_cast<int32_t>(r[12]);
    a.softening_joints = static_cast<int32_t>(r[13]);
  }
  return out;
}

// A string as a byte dataset (attributes are limited to 64 kB).
void write_text(H5::Group& g, const std::string& name, const std::string& s) {
  ckpt::write_u8(g, name, std::vector<uint8_t>(s.begin(), s.end()));
}
std::string read_text(const H5::Group& g, const std::string& name) {
  const std::vector<uint8_t> b = ckpt::read_u8(g, name, ckpt::kAnySize);
  return std::string(b.begin(), b.end());
}

void save_journal(H5::Group& g, const CraterJournal& j) {
  ckpt::write_u8(g, "broken", j.broken);
  ckpt::write_u8(g, "removed", j.removed);
  ckpt::write_i32(g, "broken_off", j.broken_off);
  ckpt::write_i32(g, "broken_ids", j.broken_ids);
  ckpt::write_i32(g, "removed_off", j.removed_off);
  ckpt::write_i32(g, "removed_ids", j.removed_ids);
  ckpt::write_i32(g, "aperture_entry", j.aperture_entry);
  ckpt::write_f64(g, "apertures", j.apertures);
}

CraterJournal load_journal(const H5::Group& g, size_t nj, size_t nt) {
  CraterJournal j;
  j.broken = ckpt::read_u8(g, "broken", ckpt::kAnySize);
  j.removed = ckpt::read_u8(g, "removed", ckpt::kAnySize);
  j.broken_off = ckpt::read_i32(g, "broken_off", ckpt::kAnySize);
  j.broken_ids = ckpt::read_i32(g, "broken_ids", ckpt::kAnySize);
  j.removed_off = ckpt::read_i32(g, "removed_off", j.broken_off.size());
  j.removed_ids = ckpt::read_i32(g, "removed_ids", ckpt::kAnySize);
  j.aperture_entry = ckpt::read_i32(g, "aperture_entry", ckpt::kAnySize);
  j.apertures = ckpt::read_f64(g, "apertures", ckpt::kAnySize);
  const auto bad = [&](const char* what) {
    throw common::IoError(cat(common::h5::where(g), ": inconsistent crater journal (", what, ")"));
  };
  if ((!j.broken.empty() && j.broken.size() != nj) || (!j.removed.empty() && j.removed.size() != nt)) bad("mirror sizes");
  if (j.broken_off.empty() || j.broken_off.front() != 0 || j.removed_off.front() != 0 ||
      j.broken_off.back() != static_cast<int32_t>(j.broken_ids.size()) ||
      j.removed_off.back() != static_cast<int32_t>(j.removed_ids.size()) ||
      !std::is_sorted(j.broken_off.begin(), j.broken_off.end()) || !std::is_sorted(j.removed_off.begin(), j.removed_off.end()))
    bad("entry offsets");
  for (int32_t b : j.broken_ids)
    if (b < 0 || static_cast<size_t>(b) >= nj) bad("joint id");
  for (int32_t t : j.removed_ids)
    if (t < 0 || static_cast<size_t>(t) >= nt) bad("tet id");
  if (j.apertures.size() != j.aperture_entry.size() * nj) bad("apertures");
  return j;
}

}  // namespace

void Simulation::save_state(H5::Group& g) const {
  if (frozen_time_) throw common::InternalError("Simulation::save_state during the equilibrium phase");
  namespace h5 = common::h5;
  h5::set_attr(g, "step", static_cast<long long>(step_));
  h5::set_attr(g, "time", t_);
  h5::set_attr(g, "dt", dt_.dt);
  h5::set_attr(g, "mass_damping", mass_damping_);
  h5::set_attr(g, "energy_scale", energy_scale_);
  h5::set_attr(g, "initial_energy", initial_energy_);
  h5::set_attr(g, "last_finite_check", static_cast<long long>(last_finite_check_));
  const std::pair<const char*, const std::vector<double>*> arrays[] = {
      {"x", &x_},         {"v", &v_},           {"f_tet", &f_tet_},   {"f_joint", &f_joint_},
      {"f_face", &f_face_}, {"w_ext", &w_ext_},  {"w_damp", &w_damp_}, {"dw_ext", &dw_ext_},
      {"dw_damp", &dw_damp_}, {"visc", &visc_},  {"e_tet", &e_tet_},   {"diss", &diss_},
      {"e_joint", &e_joint_}};
  for (const auto& [name, v] : arrays) ckpt::write_f64(g, name, *v);
  std::vector<double> damage, shear;
  std::vector<uint8_t> status, mode;
  for (const auto& p : jstate_) {
    damage.push_back(p.damage);
    shear.push_back(p.shear_strength);
    status.push_back(static_cast<uint8_t>(p.status));
    mode.push_back(static_cast<uint8_t>(p.mode));
  }
  ckpt::write_f64(g, "joint_damage", damage);
  ckpt::write_f64(g, "joint_shear_strength", shear);
  ckpt::write_u8(g, "joint_status", status);
  ckpt::write_u8(g, "joint_mode", mode);
  ckpt::write_u8(g, "fixed", m_.fixed);  // removal holds the nodes of removed tets
  common::h5::write_doubles(g, "audits", pack_audits(audits_), {hsize_t(audits_.size()), hsize_t(kAuditColumns)});
  H5::Group loads = g.createGroup("loads");  // removal drops faces of removed tets
  for (size_t i = 0; i < m_.loads.size(); ++i) ckpt::write_i32(loads, cat("load_", i), m_.loads[i].faces);
  if (crater_) {
    H5::Group cg = g.createGroup("crater");
    crater_->save_state(cg);
    H5::Group jg = g.createGroup("crater_journal");
    save_journal(jg, journal_);
  }
}

void Simulation::load_state(const H5::Group& g) {
  if (step_ != 0) throw common::InternalError("Simulation::load_state after the first step");
  namespace h5 = common::h5;
  const size_t nn = x_.size() / 3, nt = e_tet_.size(), nj = diss_.size();
  std::pair<const char*, std::vector<double>*> arrays[] = {
      {"x", &x_},         {"v", &v_},           {"f_tet", &f_tet_},   {"f_joint", &f_joint_},
      {"f_face", &f_face_}, {"w_ext", &w_ext_},  {"w_damp", &w_damp_}, {"dw_ext", &dw_ext_},
      {"dw_damp", &dw_damp_}, {"visc", &visc_},  {"e_tet", &e_tet_},   {"diss", &diss_},
      {"e_joint", &e_joint_}};
  for (auto& [name, v] : arrays) *v = ckpt::read_f64(g, name, v->size());
  const auto damage = ckpt::read_f64(g, "joint_damage", jstate_.size());
  const auto shear = ckpt::read_f64(g, "joint_shear_strength", jstate_.size());
  const auto status = ckpt::read_u8(g, "joint_status", jstate_.size());
  const auto mode = ckpt::read_u8(g, "joint_mode", jstate_.size());
  for (size_t i = 0; i < jstate_.size(); ++i) {
    if (status[i] > 2 || mode[i] > 3)
      throw common::IoError(cat(h5::where(g), ": joint point ", i, " has an unknown status or failure mode"));
    jstate_[i] = {damage[i], shear[i], static_cast<JointStatus>(status[i]), static_cast<FailureMode>(mode[i])};
  }
  m_.fixed = ckpt::read_u8(g, "fixed", nn);
  std::vector<hsize_t> dims;
  const std::vector<double> audits = h5::read_doubles(g, "audits", &dims);
  if (dims.size() != 2 || dims[1] != kAuditColumns)
    throw common::IoError(cat(h5::where(g), "/audits: expected ", kAuditColumns, " columns"));
  audits_ = unpack_audits(audits);
  const H5::Group loads = g.openGroup("loads");
  for (size_t i = 0; i < m_.loads.size(); ++i) {
    m_.loads[i].faces = ckpt::read_i32(loads, cat("load_", i), ckpt::kAnySize);
    for (int32_t f : m_.loads[i].faces)
      if (f < 0 || f >= m_.topo.face_count()) throw common::IoError(cat(h5::where(loads), ": face id ", f, " out of range"));
  }
  if (crater_ != nullptr) {
    if (!g.nameExists("crater") || !g.nameExists("crater_journal"))
      throw common::ConfigError(cat(h5::where(g), ": the run has fdem.fracture but the checkpoint has no crater state"));
    journal_ = load_journal(g.openGroup("crater_journal"), nj, nt);
    crater_->load_state(g.openGroup("crater"), journal_);
  } else if (g.nameExists("crater")) {
    throw common::ConfigError(cat(h5::where(g), ": the checkpoint has crater state but the run has no fdem.fracture"));
  }
  step_ = h5::attr_int(g, "step");
  t_ = h5::attr_double(g, "time");
  dt_.dt = h5::attr_double(g, "dt");
  mass_damping_ = h5::attr_double(g, "mass_damping");
  energy_scale_ = h5::attr_double(g, "energy_scale");
  initial_energy_ = h5::attr_double(g, "initial_energy");
  last_finite_check_ = h5::attr_int(g, "last_finite_check");
  if (!state_finite()) throw common::IoError(cat(h5::where(g), ": non-finite positions or velocities"));
}

namespace {

std::string step_name(int64_t step) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "checkpoint_%012lld.h5", static_cast<long long>(step));
  return buf;
}

void check_identity(const H5::H5File& f, const fs::path& file, const CheckpointIdentity& id) {
  namespace h5 = common::h5;
  if (!h5::has_attr(f, "schema") || h5::attr_string(f, "schema") != "jetgroove.fdem_checkpoint")
    throw common::IoError(cat(file.string(), ": not a jetgroove fdem checkpoint (attribute schema)"));
  const long long v = h5::attr_int(f, "version");
  if (v < kCheckpointOldestVersion || v > kCheckpointSchemaVersion)
    throw common::IoError(cat(file.string(), ": checkpoint schema version ", v, ", this jetgroove reads versions ",
                              kCheckpointOldestVersion, " to ", kCheckpointSchemaVersion));
  const std::string cfg = h5::attr_string(f, "config_sha256"), tab = h5::attr_string(f, "boundary_table_sha256");
  if (cfg != id.config_sha256)
    throw common::ConfigError(cat(file.string(), ": checkpoint of another case: its fdem block hash ", cfg,
                                  " differs from this case's ", id.config_sha256,
                                  " (delete the checkpoint or rerun without --resume)"));
  if (tab != id.table_sha256)
    throw common::ConfigError(cat(file.string(), ": checkpoint made with another boundary table: hash ", tab,
                                  " differs from this run's ", id.table_sha256,
                                  " (delete the checkpoint or rerun without --resume)"));
}

}  // namespace

namespace {

// The checkpoint as an HDF5 file image built in memory (core driver, no backing store): HDF5
// never writes to disk, so a full disk is one clean IoError from the plain write below instead
// of a file HDF5 failed to close (which crashed the process at exit).
std::string checkpoint_image(const fs::path& file, const CheckpointIdentity& id, const Simulation& sim,
                             const RunnerState& runner) {
  namespace h5 = common::h5;
  H5::FileAccPropList fapl;
  fapl.setCore(1 << 20, false);
  H5::H5File f(file.string() + ".image", H5F_ACC_TRUNC, H5::FileCreatPropList::DEFAULT, fapl);
  h5::set_attr(f, "schema", std::string("jetgroove.fdem_checkpoint"));
  h5::set_attr(f, "version", kCheckpointSchemaVersion);
  h5::set_attr(f, "config_sha256", id.config_sha256);
  h5::set_attr(f, "boundary_table_sha256", id.table_sha256);
  {
    H5::Group sg = f.createGroup("simulation");
    sim.save_state(sg);
    H5::Group rg = f.createGroup("runner");
    ckpt::write_f64(rg, "frame_times", runner.frame_times);
    write_text(rg, "crater_csv", runner.crater_csv);
    h5::set_attr(rg, "equilibrium_steps", static_cast<long long>(runner.equilibrium_steps));
    const FastForwardState& ff = runner.fast_forward;
    ckpt::write_f64(rg, "fast_forward", {ff.quiet_since, static_cast<double>(ff.progress[0]),
                                         static_cast<double>(ff.progress[1]), static_cast<double>(ff.progress[2]),
                                         static_cast<double>(ff.jumps), ff.skipped});
    h5::set_attr(rg, "wall_s", runner.wall_s);
  }
  f.flush(H5F_SCOPE_GLOBAL);
  const ssize_t n = H5Fget_file_image(f.getId(), nullptr, 0);
  std::string image(n > 0 ? static_cast<size_t>(n) : 0, '\0');
  if (n <= 0 || H5Fget_file_image(f.getId(), image.data(), image.size()) != n)
    throw common::IoError(cat(file.string(), ": cannot build the checkpoint image in memory"));
  f.close();
  return image;
}

}  // namespace

fs::path write_checkpoint(const fs::path& dir, const CheckpointIdentity& id, const Simulation& sim,
                          const RunnerState& runner) {
  const fs::path file = dir / step_name(sim.step_count());
  std::string image;
  try {
    image = checkpoint_image(file, id, sim, runner);
  } catch (const H5::Exception& e) {
    throw common::IoError(cat(file.string(), ": cannot write the checkpoint: ", e.getDetailMsg()));
  }
  common::write_file_atomic(file, image);  // temporary + fsync + rename; IoError naming the file
  const std::vector<fs::path> all = list_checkpoints(dir);
  for (size_t i = 2; i < all.size(); ++i) fs::remove(all[i]);
  return file;
}

std::vector<fs::path> list_checkpoints(const fs::path& dir) {
  std::vector<fs::path> out;
  if (!fs::is_directory(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (e.is_regular_file() && n.size() == step_name(0).size() && n.rfind("checkpoint_", 0) == 0 &&
        n.substr(n.size() - 3) == ".h5")
      out.push_back(e.path());
  }
  std::sort(out.begin(), out.end(), [](const fs::path& a, const fs::path& b) { return a.filename() > b.filename(); });
  return out;
}

RunnerState read_checkpoint(const fs::path& file, const CheckpointIdentity& id, Simulation& sim) {
  H5::H5File f = common::h5::open_read(file.string());
  check_identity(f, file, id);
  try {
    if (!f.nameExists("simulation") || !f.nameExists("runner"))
      throw common::IoError(cat(file.string(), ": missing group /simulation or /runner"));
    sim.load_state(f.openGroup("simulation"));
    const H5::Group rg = f.openGroup("runner");
    RunnerState r;
    r.frame_times = ckpt::read_f64(rg, "frame_times", ckpt::kAnySize);
    r.crater_csv = read_text(rg, "crater_csv");
    r.equilibrium_steps = common::h5::attr_int(rg, "equilibrium_steps");
    if (rg.nameExists("fast_forward")) {  // absent in checkpoints of earlier versions
      const std::vector<double> ff = ckpt::read_f64(rg, "fast_forward", 6);
      FastForwardState& st = r.fast_forward;
      st.quiet_since = ff[0];
      for (int k = 0; k < 3; ++k) st.progress[k] = static_cast<int64_t>(ff[1 + k]);
      st.jumps = static_cast<int64_t>(ff[4]);
      st.skipped = ff[5];
    }
    if (rg.attrExists("wall_s")) r.wall_s = common::h5::attr_double(rg, "wall_s");  // absent before session 16
    return r;
  } catch (const H5::Exception& e) {
    throw common::IoError(cat(file.string(), ": cannot read the checkpoint: ", e.getDetailMsg()));
  }
}

Checkpointer::Checkpointer(CheckpointOptions o) : o_(std::move(o)) {
  active_ = o_.settings.enabled && !o_.dir.empty();
  last_wall_ = omp_get_wtime();
}

std::optional<RunnerState> Checkpointer::resume(Simulation& sim) {
  if (o_.dir.empty()) return std::nullopt;
  const std::vector<fs::path> files = list_checkpoints(o_.dir);
  if (fs::is_directory(o_.dir))  // temporaries of a checkpoint write the run was killed in
    for (const auto& e : fs::directory_iterator(o_.dir))
      if (e.path().filename().string().rfind(".checkpoint_", 0) == 0) fs::remove(e.path());
  // A fresh start must not leave older checkpoints that a later resume could pick up.
  const auto fresh = [&]() -> std::optional<RunnerState> {
    for (const fs::path& old : files) fs::remove(old);
    return std::nullopt;
  };
  if (o_.resume == ResumeMode::Never) return fresh();
  for (const fs::path& file : files) {
    try {
      check_identity(common::h5::open_read(file.string()), file, o_.identity);
    } catch (const common::IoError& e) {
      common::log_warn("fdem") << "skipping an unreadable checkpoint: " << e.what();
      continue;
    } catch (const common::ConfigError& e) {
      if (o_.resume == ResumeMode::Required) throw;
      common::log_warn("fdem") << e.what() << "; starting afresh";
      return fresh();
    }
    RunnerState r = read_checkpoint(file, o_.identity, sim);
    last_ = file;
    last_step_ = sim.step_count();
    common::log_info("fdem") << "resumed from " << file.string() << " (step " << sim.step_count()
                             << ", t = " << sim.time() << " s)";
    return r;
  }
  if (!files.empty() || o_.resume == ResumeMode::Required)
    common::log_info("fdem") << "no valid checkpoint in " << o_.dir.string() << "; starting from the beginning";
  return fresh();
}

bool Checkpointer::due(const Simulation& sim) const {
  if (!active_) return false;
  const int64_t n = o_.settings.interval_steps;
  if (n > 0 && sim.step_count() % n == 0) return true;
  return o_.settings.wall_interval > 0.0 && omp_get_wtime() - last_wall_ >= o_.settings.wall_interval;
}

void Checkpointer::write_now(const Simulation& sim, const RunnerState& runner) {
  if (!active_ || sim.step_count() == last_step_) return;
  // Only finite states are written, so the newest checkpoint is always a good state to return to.
  if (!sim.state_finite()) return;
  last_ = write_checkpoint(o_.dir, o_.identity, sim, runner);
  last_step_ = sim.step_count();
  last_wall_ = omp_get_wtime();
}

}  // namespace jetgroove::fdem
