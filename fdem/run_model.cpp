// The shared run driver: equilibrium, loading phase, outputs and crater log (see
// run_model.hpp); the fdem stage and the tests call it.
#include "fdem/run_model.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <sstream>
#include <utility>

#include "common/error.hpp"
#include "common/files.hpp"
#include "common/interrupt.hpp"
#include "common/log.hpp"
#include "fdem/crater.hpp"
#include "fdem/output.hpp"

namespace jetgroove::fdem {

using common::cat;

namespace {

// Surface height and profile range from the mesh when the settings leave them open.
CraterSettings resolve_crater(CraterSettings c, const Topology& topo) {
  double zmax = -1e300, lo = 1e300, hi = -1e300;
  const double dx = c.path_direction[0], dy = c.path_direction[1];
  const double len = std::hypot(dx, dy);
  for (int32_t i = 0; i < topo.n_nodes; ++i) {
    const double* p = &topo.x0[3 * i];
    zmax = std::max(zmax, p[2]);
    const double s = len > 0 ? ((p[0] - c.path_origin[0]) * dx + (p[1] - c.path_origin[1]) * dy) / len : 0.0;
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
  c.surface_z = zmax;
  if (!(c.profile_end > c.profile_start)) {
    c.profile_start = lo;
    c.profile_end = hi;
  }
  return c;
}

// crater.csv rows (rewritten whole at each row, so an aborted run keeps its history).
struct CraterLog {
  std::filesystem::path file;
  std::string text = crater_csv_header();
  void add(const CraterRecord& r) {
    text += crater_csv_row(r);
    if (!file.empty()) common::write_file_atomic(file, text);
  }
};

std::string pvd_text(const std::vector<double>& times, const std::string& stem) {
  std::ostringstream os;
  os.precision(12);
  os << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n"
        "  <Collection>\n";
  char name[32];
  for (size_t k = 0; k < times.size(); ++k) {
    std::snprintf(name, sizeof name, "_%05zu.vtu", k);
    os << "    <DataSet timestep=\"" << times[k] << "\" part=\"0\" file=\"" << stem << name << "\"/>\n";
  }
  os << "  </Collection>\n</VTKFile>\n";
  return os.str();
}

// The .vtu/.pvd series. A fresh run writes through OutputSeries. OutputSeries numbers frames
// from 0, so a resumed run writes each frame into a scratch folder and renames it to continue
// the interrupted run's numbering, and rewrites the .pvd files (OutputSeries' format).
class Frames {
public:
  Frames(const std::filesystem::path& dir, const std::string& prefix, OutputSelection sel, std::vector<double> earlier)
      : dir_(dir), prefix_(prefix), sel_(std::move(sel)), times_(std::move(earlier)), resumed_(!times_.empty()) {
    if (!resumed_) series_ = std::make_unique<OutputSeries>(dir, prefix, sel_);
  }
  void write(Simulation& sim) {
    const double t0 = omp_get_wtime();
    if (resumed_) write_resumed(sim);
    else series_->write(sim);
    times_.push_back(sim.time());
    sim.add_output_time(omp_get_wtime() - t0);
  }
  const std::vector<double>& times() const { return times_; }
  std::vector<std::string> files() const {
    if (!sel_.joints) return {prefix_ + ".pvd"};
    return {prefix_ + ".pvd", prefix_ + "_joints.pvd"};
  }

private:
  void write_resumed(const Simulation& sim) {
    const std::filesystem::path scratch = dir_ / ".resumed_frame";
    std::filesystem::remove_all(scratch);
    OutputSeries one(scratch, prefix_, sel_);
    one.write(sim);
    const bool joints = sel_.joints && sim.model().topo.joint_count() > 0;
    char num[32];
    std::snprintf(num, sizeof num, "_%05zu.vtu", times_.size());
    std::filesystem::rename(scratch / (prefix_ + "_00000.vtu"), dir_ / (prefix_ + num));
    if (joints) std::filesystem::rename(scratch / (prefix_ + "_joints_00000.vtu"), dir_ / (prefix_ + "_joints" + num));
    std::filesystem::remove_all(scratch);
    std::vector<double> t = times_;
    t.push_back(sim.time());
    common::write_file_atomic(dir_ / (prefix_ + ".pvd"), pvd_text(t, prefix_));
    if (joints) common::write_file_atomic(dir_ / (prefix_ + "_joints.pvd"), pvd_text(t, prefix_ + "_joints"));
  }
  std::filesystem::path dir_;
  std::string prefix_;
  OutputSelection sel_;
  std::vector<double> times_;
  bool resumed_;
  std::unique_ptr<OutputSeries> series_;
};

// Temporaries of atomic writes the interrupted run was killed in (".<name>.tmp.<pid>").
void remove_stale_temporaries(const std::filesystem::path& dir) {
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (e.is_regular_file() && n.size() > 1 && n[0] == '.' && n.find(".tmp.") != std::string::npos)
      std::filesystem::remove(e.path());
  }
}

// Final outputs: last frame, energy.csv, crater surface, and crater.yaml (+ crater_profile.csv)
// last: crater.yaml is the stage's result file, so a failed write leaves none behind.
void write_final(const std::filesystem::path& out_dir, Simulation& sim, Frames& frames, RunResult& r) {
  frames.write(sim);
  write_energy_csv(out_dir / "energy.csv", sim.audits());
  r.outputs = frames.files();
  r.outputs.push_back("energy.csv");
  Crater* c = sim.crater();
  if (c) {
    write_faces_vtp(out_dir / "crater_surface.vtp", c->wetted().faces(), c->active_faces(), sim.x(),
                    c->wetted().wetted());
    r.outputs.push_back("crater.csv");
    r.outputs.push_back("crater_surface.vtp");
  }
  const CraterRecord last = c ? c->record(sim.model(), sim.x(), sim.joint_state(), sim.time())
                              : joint_record(sim.joint_state(), crater_joint_roles(sim.model()), sim.time());
  write_crater_outputs(out_dir, last, c ? c->removed_energy() : 0.0, r.early_stop_time);
  r.outputs.push_back("crater.yaml");
  r.outputs.push_back("crater_profile.csv");
}

// One run: the simulation, its outputs and checkpoints, wired to the step observer.
class RunDriver {
public:
  RunDriver(const FdemSettings& s, Model model, const std::filesystem::path& out_dir, const CheckpointOptions& ck)
      : s_(s), out_dir_(out_dir), sim_(std::move(model), s.solver), cp_(ck) {}

  // Restores the newest checkpoint or runs the equilibrium phase; opens the outputs.
  void start(const CraterSettings& crater, RunResult& r) {
    // The loads are steady once every time function is past its last point (and the jet past
    // its rise): the fast forward's condition.
    steady_from_ = s_.load_steady_from;
    for (const PressureLoad& l : sim_.model().loads)
      if (!l.scale.t.empty()) steady_from_ = std::max(steady_from_, l.scale.t.back());
    if (s_.fracture_enabled) sim_.enable_fracture(s_.fracture, crater, "jet", s_.contact);
    const std::optional<RunnerState> resumed = cp_.resume(sim_);
    if (resumed) {
      r.resumed_from_step = sim_.step_count();
      r.wall_earlier_s = wall_earlier_ = resumed->wall_s;
    }
    equilibrium_steps_ = r.equilibrium_steps = resumed ? resumed->equilibrium_steps : sim_.equilibrate(s_.equilibrium);
    r.time_step = sim_.time_step();
    if (!out_dir_.empty()) {
      out_ = std::make_unique<Frames>(out_dir_, s_.output.prefix, s_.output.selection, resumed ? resumed->frame_times : std::vector<double>{});
      clog_.file = out_dir_ / "crater.csv";
    }
    if (resumed) {
      clog_.text = resumed->crater_csv;
      ff_ = resumed->fast_forward;
      if (!out_dir_.empty()) remove_stale_temporaries(out_dir_);
    } else {
      if (out_) out_->write(sim_);
      crater_row();
      cp_.write_now(sim_, runner_state());
    }
    const auto steps_of = [&](double interval) {
      return interval > 0.0 ? std::max<int64_t>(1, std::lround(interval / sim_.dt())) : 0;
    };
    every_ = steps_of(s_.output.vtu_interval);
    crater_every_ = steps_of(s_.output.crater_interval);
    ff_every_ = std::max<int64_t>(1, steps_of(s_.fast_forward.window / 20.0));
    if (s_.fast_forward.enabled && !sim_.crater())
      common::log_warn("fdem") << "fdem.time.fast_forward does nothing without fdem.fracture";
    else if (s_.fast_forward.enabled && !sim_.crater()->wetted().filling_enabled())
      common::log_warn("fdem") << "fdem.time.fast_forward without crack filling (fdem.fracture.fill_aperture): "
                                  "the clock jumps only to end_time, once the rock is quiet";
    events_ = sim_.crater() ? sim_.crater()->removal_events() : 0;
  }

  // The loading phase; a NumericsError names the newest (finite) checkpoint as the last good state.
  // SIGINT / SIGTERM / SIGHUP are deferred to the end of the step in progress, which is then
  // checkpointed before the run stops (InterruptedError), so --resume loses no work.
  void run() {
    const common::InterruptScope interrupts;
    try {
      if (s_.early_stop.enabled) run_until_converged();
      else sim_.run(s_.end_time, [this](const Simulation&) { after_step(); }, 1);
    } catch (const common::NumericsError& e) {
      const std::string kept = keep_energy_history();
      if (cp_.last().empty()) throw common::NumericsError(cat(e.what(), kept));
      throw common::NumericsError(cat(e.what(), "; last good state: ", cp_.last().string(), " (step ",
                                      cp_.last_step(), ")", kept));
    }
    if (row_step_ != sim_.step_count()) crater_row();  // not twice at the step a jump or stop ended
  }

  // A failed run's audits up to the failure, for its diagnosis (the stage stays incomplete:
  // no manifest, no inputs.sha256). Returns the note for the error message; a failed write is
  // only logged, so the original error is the one reported.
  std::string keep_energy_history() const {
    if (out_dir_.empty()) return "";
    try {
      write_energy_csv(out_dir_ / "energy.csv", sim_.audits());
      return cat("; the energy audits so far: ", (out_dir_ / "energy.csv").string());
    } catch (const std::exception& w) {
      common::log_warn("fdem") << "could not keep the audits of the failed run: " << w.what();
      return "";
    }
  }

  void finish(RunResult& r) {
    r.early_stop_time = early_stop_time_;
    r.fast_forward_jumps = ff_.jumps;
    r.fast_forward_skipped = ff_.skipped;
    if (s_.fast_forward.enabled)
      common::log_info("fdem") << "fast forward: " << ff_.jumps << " jumps skipped " << ff_.skipped << " s of "
                               << sim_.time() << " s simulated";
    if (out_) write_final(out_dir_, sim_, *out_, r);
    r.last_checkpoint = cp_.last();
    r.steps = sim_.step_count();
    if (!sim_.audits().empty()) r.final_audit = sim_.audits().back();
    for (const auto& a : sim_.audits()) r.max_relative_residual = std::max(r.max_relative_residual, a.relative);
    r.timing_table = sim_.timing_table();
    common::log_info("fdem") << sim_.thermo_line();
    common::log_info("fdem") << "timing per kernel:\n" << r.timing_table;
  }

  const Simulation& sim() const { return sim_; }

private:
  // Broken joints (the chain's count, else the last audit's) and removal events so far.
  // Broken joints, removals and wetted faces now.
  std::array<int64_t, 3> progress() const {
    if (const Crater* c = sim_.crater())
      return {c->broken_joints(), c->removal_events(), static_cast<int64_t>(c->active_faces().size())};
    return {sim_.audits().empty() ? 0 : sim_.audits().back().broken_joints, 0, 0};
  }
  // fdem.time.early_stop: the loading phase in chunks of window / 20 of simulated time (the
  // same steps as one run() call); a new broken joint, removal or wetted face restarts the
  // quiet clock, and a quiet window ending after min_time ends the run, unless a filling crack
  // is due to be wetted before end_time at its current rate (fdem.fracture.fill_aperture: the
  // run would still change). A resumed run restarts the clock.
  void run_until_converged() {
    const EarlyStopSettings& es = s_.early_stop;
    const double chunk = std::max(sim_.dt(), es.window / 20.0);
    std::array<int64_t, 3> last = progress();
    double quiet_since = sim_.time();
    while (sim_.time() < s_.end_time - 1e-12 * sim_.dt()) {
      sim_.run(std::min(s_.end_time, sim_.time() + chunk), [this](const Simulation&) { after_step(); }, 1);
      const std::array<int64_t, 3> now = progress();
      // The time the next crack is full, not the time left from the last refresh: after a fast-forward
      // jump that is most of the jump (a wetting due at once looked due after end_time).
      const bool due = sim_.crater() && sim_.crater()->next_wetting_at() < s_.end_time;
      if (now != last || due) {
        last = now;
        quiet_since = sim_.time();
      } else if (sim_.time() >= es.min_time && sim_.time() - quiet_since >= es.window) {
        early_stop_time_ = sim_.time();
        common::log_info("fdem") << "early stop at t = " << sim_.time() << " s (end_time " << s_.end_time
                                 << " s): no new broken joint, removed fragment or wetted face for "
                                 << sim_.time() - quiet_since << " s (window " << es.window << " s)";
        // Under the fast forward the held state is the state at end_time (nothing is due before
        // it): the clock goes there, so the run reports the time it was asked for.
        if (s_.fast_forward.enabled && sim_.crater() && sim_.time() >= steady_from_ &&
            s_.end_time <= s_.load_steady_until)
          jump(s_.end_time, quiet_since);
        return;
      }
    }
  }

  void crater_row() {
    if (Crater* c = sim_.crater()) clog_.add(c->record(sim_.model(), sim_.x(), sim_.joint_state(), sim_.time()));
    row_step_ = sim_.step_count();
  }
  RunnerState runner_state() const {
    return RunnerState{out_ ? out_->times() : std::vector<double>{}, clog_.text, equilibrium_steps_, ff_,
                       wall_earlier_ + omp_get_wtime() - wall_start_};
  }
  // fdem.time.fast_forward (docs/fdem.md "Fast forward"), at every ff_every_-th step (absolute
  // step numbers, and the test's state is checkpointed, so a resumed run jumps where the
  // uninterrupted one does): any new broken joint, removal or wetted face restarts the quiet
  // clock (the early stop's test; softening that breaks nothing is not followed: the undamped
  // rock rings for ever and keeps nudging a few joints on); once it has run for the window
  // with the loads steady, the clock jumps to the time the next filling crack is full (or to
  // end_time / the end of the steady loads, if sooner).
  void fast_forward() {
    const FastForwardSettings& ff = s_.fast_forward;
    const Crater* c = sim_.crater();
    if (!ff.enabled || !c || sim_.step_count() % ff_every_ != 0) return;
    const double t = sim_.time();
    const std::array<int64_t, 3> now = progress();
    if (now != ff_.progress) {
      ff_.progress = now;
      ff_.quiet_since = t;
      return;
    }
    if (t - ff_.quiet_since < ff.window || t < steady_from_ || t >= s_.load_steady_until) return;
    const double target = std::min({c->next_wetting_at(), s_.end_time, s_.load_steady_until});
    if (target - t >= ff.min_jump) jump(target, ff_.quiet_since);
  }
  // The clock to target with the state held: a crater row recording the state it leaves and one
  // the same state at the new time (the depth curve is flat over the jump).
  void jump(double target, double quiet_since) {
    const double t = sim_.time();
    if (!(target > t)) return;
    if (row_step_ != sim_.step_count()) crater_row();
    sim_.advance_clock(target);
    crater_row();
    ++ff_.jumps;
    ff_.skipped += target - t;
    ff_.quiet_since = target;
    common::log_info("fdem") << "fast forward: t " << t << " s -> " << target << " s (quiet since " << quiet_since
                             << " s; jump " << ff_.jumps << ", " << ff_.skipped << " s skipped so far)";
  }
  // Frames, crater rows, then the checkpoint, so a checkpoint includes this step's outputs.
  void after_step() {
    const int64_t n = sim_.step_count();
    if (out_ && every_ > 0 && n % every_ == 0) out_->write(sim_);
    if (Crater* c = sim_.crater()) {
      const bool removal = crater_every_ == 0 && c->removal_events() != events_;
      if (removal || (crater_every_ > 0 && n % crater_every_ == 0)) crater_row();
      events_ = c->removal_events();
    }
    fast_forward();
    if (cp_.due(sim_)) cp_.write_now(sim_, runner_state());
    if (common::interrupt_signal() != 0) {
      cp_.write_now(sim_, runner_state());
      common::throw_if_interrupted(cat("fdem: loading phase at t = ", sim_.time(), " s, step ", n,
                                       cp_.active() ? cat(", checkpoint ", cp_.last().string()) : std::string()));
    }
  }

  const FdemSettings& s_;
  std::filesystem::path out_dir_;
  Simulation sim_;
  Checkpointer cp_;
  std::unique_ptr<Frames> out_;
  CraterLog clog_;
  int64_t every_ = 0, crater_every_ = 0, equilibrium_steps_ = 0, ff_every_ = 1;
  int64_t row_step_ = -1;  // step of the last crater row
  double early_stop_time_ = -1.0;  // [s]
  double steady_from_ = 0.0;       // [s] the loads are steady from here (fast forward)
  FastForwardState ff_;
  int32_t events_ = 0;
  const double wall_start_ = omp_get_wtime();  // [s] of this invocation
  double wall_earlier_ = 0.0;                  // [s] earlier invocations, from the checkpoint
};

}  // namespace

RunResult run_model(const FdemSettings& s, Model model, const std::filesystem::path& out_dir,
                    const std::function<void(const Simulation&)>& inspect, const CheckpointOptions& ck) {
  const double w0 = omp_get_wtime();
  const CraterSettings crater_settings = resolve_crater(s.crater, model.topo);
  RunDriver d(s, std::move(model), out_dir, ck);
  RunResult r;
  d.start(crater_settings, r);
  d.run();
  d.finish(r);
  if (inspect) inspect(d.sim());
  r.wall_s = omp_get_wtime() - w0;
  return r;
}

}  // namespace jetgroove::fdem
