// Runs the selected stages in order, each in runs/<case>/<stage>/; skips a stage whose inputs
// (case blocks, upstream files, the code of its modules) are unchanged and restores shareable stages
// (cfd, coupling) from runs/.cache/ by input hash. This is the only result cache.
#include "pipelines/runner.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <optional>
#include <sstream>

#include "common/error.hpp"
#include "common/files.hpp"
#include "common/log.hpp"
#include "common/manifest.hpp"
#include "common/progress.hpp"
#include "pipelines/stages.hpp"

namespace jetgroove::pipelines {

namespace fs = std::filesystem;
using common::cat;

namespace {

std::vector<const Stage*> selected(const RunOptions& o) {
  if (!o.only.empty()) return {&find_stage(o.only)};
  std::vector<const Stage*> out;
  bool on = o.from.empty();
  if (!on) find_stage(o.from);  // validates the name
  if (!o.to.empty()) find_stage(o.to);
  for (const auto& s : stages()) {
    on = on || s.name == o.from;
    if (on) out.push_back(&s);
    if (s.name == o.to) break;
  }
  if (out.empty()) throw common::ConfigError(cat("--from ", o.from, " comes after --to ", o.to, ": no stage to run"));
  return out;
}

// Value of a dotted key if present and a string, else "".
std::string string_at(const common::Value& root, const std::string& dotted) {
  const common::Value* v = &root;
  std::stringstream ss(dotted);
  for (std::string part; std::getline(ss, part, '.');) {
    const auto it = v->members.find(part);
    if (it == v->members.end() || !it->second.present) return "";
    v = &it->second;
  }
  return v->kind == common::KeyKind::String ? v->text : "";
}

// What decides a stage's result: its case blocks, upstream files and referenced files.
std::string stage_inputs(const Stage& s, const common::StageContext& ctx) {
  std::ostringstream os;
  os << "stage " << s.name << "\n";
  // The code that makes the result is an input too: a change in the stage's source modules
  // (or the build flags) invalidates the cache; a change elsewhere does not.
  const auto versions = common::base_versions();
  os << "jetgroove " << versions.at("jetgroove") << " " << versions.at("compiler") << " hdf5 " << versions.at("hdf5")
     << " code " << common::code_fingerprint(s.code) << "\n";
  for (const auto& b : s.blocks) os << "[" << b << "]\n" << ctx.config->resolved_yaml(b);
  for (const auto& in : s.inputs) {
    const fs::path p = ctx.run_dir / in;
    os << in << " " << (fs::exists(p) ? common::sha256_file(p) : "missing") << "\n";
  }
  for (const auto& k : s.file_keys) {
    const std::string v = string_at(ctx.config->root().self(), k);
    if (!v.empty()) os << k << " " << common::sha256_file(ctx.input_path(v)) << "\n";
  }
  return os.str();
}

bool up_to_date(const fs::path& dir, const Stage& s, const std::string& key) {
  const fs::path marker = dir / "inputs.sha256";
  if (!fs::exists(marker) || !fs::exists(dir / "manifest.yaml") || !fs::exists(dir / s.output)) return false;
  return common::read_file(marker).rfind(key, 0) == 0;
}

// Publishes a finished stage directory under runs/.cache/<stage>/<key>/: copied to a private
// temporary name, then renamed, so a concurrent run (sweep workers, Snakemake jobs) never
// restores a half-copied entry. If another run published the same key first, ours is dropped.
void publish_to_cache(const fs::path& dir, const fs::path& cached) {
  const fs::path tmp = cached.parent_path() / cat(".tmp-", cached.filename().string(), "-", ::getpid());
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  fs::copy(dir, tmp, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  std::error_code ec;
  fs::rename(tmp, cached, ec);
  if (ec) fs::remove_all(tmp);
}

// A complete result of other inputs (or the same, with --force) that a run is about to replace
// is moved to <dir>.previous (one generation: an older one there is dropped), so a rerun after
// a rebuild or an edit never deletes hours of results; anything else in dir is removed.
void clear_stage_dir(const fs::path& dir) {
  if (fs::exists(dir / "inputs.sha256")) {
    const fs::path previous = dir.string() + ".previous";
    fs::remove_all(previous);
    fs::rename(dir, previous);
    common::log_info("run") << dir.string() << ": the complete result it held (other inputs or --force) moved to "
                            << previous.string();
  } else {
    fs::remove_all(dir);
  }
}

void restore_from_cache(const fs::path& cached, const fs::path& dir) {
  const fs::path tmp = dir.parent_path() / cat(".tmp-", dir.filename().string(), "-", ::getpid());
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  fs::copy(cached, tmp, fs::copy_options::recursive);
  clear_stage_dir(dir);
  fs::rename(tmp, dir);
}

// Before running: an interrupted run with the same inputs (inputs.pending holds its key) keeps
// its directory, so a stage that checkpoints (fdem) continues from there; anything else
// (changed inputs, --force) starts from an empty directory (a complete result moved aside,
// clear_stage_dir), so no stale output or checkpoint of other inputs survives. Returns true
// when resuming.
bool prepare_stage_dir(const fs::path& dir, const std::string& key, bool force) {
  const fs::path pending = dir / "inputs.pending";
  const bool resume = !force && fs::exists(pending) && common::read_file(pending).rfind(key, 0) == 0;
  try {
    if (!resume) clear_stage_dir(dir);
    fs::create_directories(dir);
    fs::remove(dir / "inputs.sha256");  // an interrupted rerun must not look complete
  } catch (const fs::filesystem_error& e) {
    throw common::IoError(cat(dir.string(), ": cannot prepare the stage directory (", e.code().message(),
                              "); is the runs directory writable?"));
  }
  common::write_file_atomic(pending, key + "\n");
  return resume;
}

// Exclusive lock on runs/.cache/<stage>/<key>.lock while a shareable stage is looked up, run
// and published, so concurrent runs with the same inputs (a sweep with --jobs 2) compute it
// once: the second waits and then reuses the cached result. The kernel drops the lock when
// the holder ends, however it ends.
class CacheLock {
public:
  explicit CacheLock(const fs::path& lock_file) {
    fs::create_directories(lock_file.parent_path());
    fd_ = ::open(lock_file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0)
      throw common::IoError(cat(lock_file.string(), ": cannot open the cache lock (", std::strerror(errno), ")"));
    if (::flock(fd_, LOCK_EX | LOCK_NB) == 0) return;
    common::log_info("run") << "waiting for another run computing the same inputs (" << lock_file.string() << ")";
    while (::flock(fd_, LOCK_EX) != 0)
      if (errno != EINTR)
        throw common::IoError(cat(lock_file.string(), ": cannot lock (", std::strerror(errno), ")"));
  }
  ~CacheLock() { ::close(fd_); }
  CacheLock(const CacheLock&) = delete;
  CacheLock& operator=(const CacheLock&) = delete;

private:
  int fd_ = -1;
};

// A stage that throws leaves manifest.failed.yaml beside its partial outputs (manifest.yaml
// stays the mark of a complete stage): its configuration, the defaults it took, the upstream
// files' hashes, versions, wall time, status failed and the error. A stage that wrote a richer
// record of its own (fdem: the model it built) keeps it. Best effort: the stage's error is what
// the caller must see, so a failure to write the record is only logged.
void record_failure(const Stage& s, const common::StageContext& ctx, const fs::path& dir, const std::string& error,
                    double seconds) {
  const fs::path file = dir / "manifest.failed.yaml";
  if (fs::exists(file)) return;
  try {
    common::Manifest man;
    man.stage = s.name;
    man.status = "failed";
    man.config_yaml = ctx.config->resolved_yaml();
    for (const auto& d : ctx.config->defaults_used())
      for (const auto& b : s.blocks)
        if (d.rfind(b + ".", 0) == 0) man.defaults_used.push_back(d);
    std::vector<fs::path> files;  // upstream files and the files the stage's keys name
    for (const auto& in : s.inputs) files.push_back(ctx.run_dir / in);
    for (const auto& k : s.file_keys)
      if (const std::string v = string_at(ctx.config->root().self(), k); !v.empty()) files.push_back(ctx.input_path(v));
    for (const auto& f : files)
      if (fs::exists(f)) man.input_hashes[f.filename().string()] = common::sha256_file(f);
    man.versions = common::base_versions();
    man.timings_s["total"] = seconds;
    man.notes["error"] = error;
    common::write_file_atomic(file, man.to_yaml());
  } catch (const std::exception& e) {
    common::log_warn("run") << file.string() << ": could not record the failure (" << e.what() << ")";
  }
}

void run_one(const Stage& s, common::StageContext ctx, const fs::path& cache_root, bool force) {
  const fs::path dir = ctx.stage_dir(s.name);
  const std::string inputs = stage_inputs(s, ctx);
  const std::string key = common::sha256_hex(inputs);
  if (!force && up_to_date(dir, s, key)) {
    common::log_info("run") << "stage " << s.name << ": inputs unchanged, skipped (--force reruns it)";
    return;
  }
  const fs::path cached = cache_root / s.name / key;
  std::optional<CacheLock> lock;
  if (s.shared_cache) lock.emplace(cache_root / s.name / (key + ".lock"));
  if (!force && s.shared_cache && fs::exists(cached / "inputs.sha256")) {
    restore_from_cache(cached, dir);
    common::log_info("run") << "stage " << s.name << ": same inputs as a cached run, reused " << cached.string();
    return;
  }
  const bool resume = prepare_stage_dir(dir, key, force);
  ctx.resume = ctx.resume || resume;
  const auto t0 = std::chrono::steady_clock::now();
  const auto seconds = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  common::log_info("run") << "stage " << s.name << ": " << s.summary
                          << (resume ? " (interrupted run with the same inputs: its directory is kept)" : "");
  fs::remove(dir / "manifest.failed.yaml");  // an earlier attempt's record
  try {
    s.run(ctx);
  } catch (const std::exception& e) {
    record_failure(s, ctx, dir, e.what(), seconds());
    throw;
  }
  if (!fs::exists(dir / s.output))
    throw common::InternalError(cat("stage ", s.name, " finished without writing ", (dir / s.output).string()));
  common::write_file_atomic(dir / "inputs.sha256", key + "\n" + inputs);
  fs::remove(dir / "inputs.pending");
  if (s.shared_cache) {
    fs::create_directories(cache_root / s.name);
    publish_to_cache(dir, cached);
  }
  common::log_info("run") << "stage " << s.name << " done in " << common::format_duration(seconds());
}

}  // namespace

int run_case(const CaseFile& c, const RunOptions& o) {
  const auto chosen = selected(o);
  std::string missing;
  for (const Stage* s : chosen)
    if (!s->run) missing += (missing.empty() ? "" : ", ") + s->name;
  if (!missing.empty())
    throw common::InternalError(cat("case ", c.name, ": stage(s) not yet available in this build: ", missing,
                                    ". Nothing was run."));
  common::StageContext ctx;
  ctx.case_name = c.name;
  ctx.case_file = c.path;
  ctx.run_dir = fs::path(o.runs_dir) / c.name;
  ctx.config = &c.config;
  ctx.jobs = o.jobs;
  ctx.force = o.force;
  ctx.resume = o.resume;
  for (const auto& s : stages()) {  // stages before the selection must already be complete
    if (&s == chosen.front()) break;
    if (!fs::exists(ctx.stage_dir(s.name) / "inputs.sha256"))
      throw common::ConfigError(cat("case ", c.name, ": stage ", s.name, " has not completed in ",
                                    ctx.stage_dir(s.name).string(), "; run it first (or drop --from/--only)"));
  }
  const std::string rev = common::base_versions().at("git_revision");
  if (rev.ends_with("-dirty"))
    common::log_warn("run") << "this jetgroove was built from a tree with uncommitted changes (" << rev
                            << "): its results cannot be reproduced from the revision alone";
  for (const Stage* s : chosen) run_one(*s, ctx, fs::path(o.runs_dir) / ".cache", o.force);
  common::log_info("run") << "results in " << ctx.run_dir.string();
  return 0;
}

}  // namespace jetgroove::pipelines
