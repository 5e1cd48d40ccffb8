// Sweep expansion, local execution, Snakemake emission and the comparison table.
#include "pipelines/sweep.hpp"

#include <fnmatch.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <iomanip>
#include <map>
#include <optional>
#include <sstream>

#include "common/error.hpp"
#include "common/files.hpp"
#include "common/interrupt.hpp"
#include "common/log.hpp"
#include "common/plot.hpp"
#include "common/units.hpp"
#include "fdem/checkpoint.hpp"
#include "pipelines/case_file.hpp"
#include "pipelines/stages.hpp"
#include "pipelines/threshold_model.hpp"

namespace jetgroove::pipelines {

namespace fs = std::filesystem;
using common::cat;
using common::KeySpec;

KeySpec sweep_schema() {
  KeySpec root = KeySpec::map("", "A parameter sweep over a base case");
  root.add(KeySpec::map(
      "sweep", "The grid",
      {KeySpec::string("name", "sweep name: runs go to runs/<name>/<variant>/"),
       KeySpec::string("base", "base case: a case directory or case.yaml, relative to this file"),
       KeySpec::map_list("parameters", "grid axes; the runs are their Cartesian product",
                         {KeySpec::string("key", "dotted case-file key, e.g. fdem.granite.defect_intensity"),
                          KeySpec::string_list("values", "values to substitute (YAML scalars or [lists])").at_least(1),
                          KeySpec::map_list("linked", "keys set together with this one, value by value",
                                            {KeySpec::string("key", "dotted case-file key"),
                                             KeySpec::string_list("values", "as many values as the axis has")})
                              .optional()})
           .at_least(1),
       KeySpec::string_list("metrics", "crater.yaml keys to tabulate (default: all), plus fdem_wall_s and fdem_steps from the fdem manifest when listed").def("[]")}));
  return root;
}

namespace {

// The declared scalar (leaf) key at a dotted path, or null.
const KeySpec* leaf_key(const KeySpec& root, const std::string& path) {
  const KeySpec* k = &root;
  std::stringstream ss(path);
  std::string part;
  while (std::getline(ss, part, '.')) {
    k = k->find(part);
    if (!k) return nullptr;
  }
  return k->kind != common::KeyKind::Map && k->kind != common::KeyKind::MapList ? k : nullptr;
}

// The case schema's key at a swept path (null if undeclared).
const KeySpec* case_key(const std::string& path) {
  static const KeySpec schema = case_schema();
  return leaf_key(schema, path);
}

// A swept value as a number for the plots: in the key's SI unit ("0.28 mm" of a length key
// -> 0.00028), a bare number as written; nullopt if neither (a jet target name).
std::optional<double> axis_number(const std::string& key, const std::string& text) {
  const KeySpec* k = case_key(key);
  std::string error;
  if (k && k->kind == common::KeyKind::Number) return common::parse_quantity(text, k->unit, error);
  size_t used = 0;
  try {
    const double x = std::stod(text, &used);
    if (text.find_first_not_of(' ', used) == std::string::npos) return x;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

// The plots' axis label: the key and its SI unit, if it has one.
std::string axis_label(const std::string& key) {
  const KeySpec* k = case_key(key);
  return k && !k->unit.empty() ? cat(key, " [", k->unit, "]") : key;
}

void set_path(YAML::Node node, const std::string& path, const std::string& value) {
  const auto dot = path.find('.');
  if (dot == std::string::npos) {
    node[path] = YAML::Load(value);
    return;
  }
  const std::string head = path.substr(0, dot);
  if (!node[head]) node[head] = YAML::Node(YAML::NodeType::Map);
  set_path(node[head], path.substr(dot + 1), value);
}

// File paths in a case are relative to its own directory; the generated variants live
// elsewhere, so each stage's file keys are rewritten to absolute paths.
void absolutize_file_keys(YAML::Node doc, const fs::path& base_dir) {
  for (const auto& st : stages())
    for (const auto& key : st.file_keys) {
      YAML::Node n = YAML::Clone(doc);  // walked with reset(): Node assignment would rebind doc's nodes
      std::stringstream ss(key);
      for (std::string part; n.IsDefined() && std::getline(ss, part, '.');)
        n.reset(n.IsMap() ? n[part] : YAML::Node(YAML::NodeType::Undefined));
      if (!n.IsDefined() || !n.IsScalar()) continue;
      const fs::path p(n.as<std::string>());
      if (p.is_relative()) set_path(doc, key, fs::absolute(base_dir / p).lexically_normal().string());
    }
}

std::string sanitize(const std::string& s) {
  std::string o;
  for (char c : s) o += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-') ? c : '_';
  return o;
}

// The values an axis sets at position i: its own and its linked keys'.
std::vector<std::string> axis_point(const SweepParameter& axis, size_t i) {
  std::vector<std::string> v{axis.values[i]};
  for (const auto& l : axis.linked) v.push_back(l.second[i]);
  return v;
}

}  // namespace

Sweep load_sweep(const fs::path& file, const fs::path& runs_dir) {
  const common::Config cfg = common::Config::load(file, sweep_schema());
  const auto sw = cfg.root().map("sweep");
  Sweep s;
  s.name = sw.string("name");
  s.file = file;
  s.runs_dir = runs_dir;
  s.base_case = resolve_case_path((file.parent_path() / sw.string("base")).string());
  s.metrics = sw.strings("metrics");
  for (const auto& p : sw.maps("parameters")) {
    if (!case_key(p.string("key")))
      p.fail("key", cat("\"", p.string("key"), "\" is not a key of the case file (see `jetgroove schema`)"));
    SweepParameter axis{p.string("key"), p.strings("values"), {}};
    if (p.has("linked"))
      for (const auto& l : p.maps("linked")) {
        if (!case_key(l.string("key")))
          l.fail("key", cat("\"", l.string("key"), "\" is not a key of the case file (see `jetgroove schema`)"));
        if (l.strings("values").size() != axis.values.size())
          l.fail("values", cat("expected ", axis.values.size(), " values (one per value of ", axis.key, "), got ",
                               l.strings("values").size()));
        axis.linked.emplace_back(l.string("key"), l.strings("values"));
      }
    // A value may repeat when its linked values tell the runs apart (their names then carry the
    // linked values); a repeat with the same linked values would be the same run twice.
    for (size_t i = 0; i < axis.values.size(); ++i)
      for (size_t j = i + 1; j < axis.values.size(); ++j)
        if (axis_point(axis, i) == axis_point(axis, j))
          p.fail("values", cat("values ", i + 1, " and ", j + 1, " (", axis.values[i],
                               ") and their linked values are the same: the two runs would be identical"));
    s.parameters.push_back(axis);
  }
  return s;
}

void expand_sweep(Sweep& s) {
  const YAML::Node base = YAML::LoadFile(s.base_case.string());
  std::vector<size_t> idx(s.parameters.size(), 0);
  s.variants.clear();
  while (true) {
    SweepVariant v;
    YAML::Node doc = YAML::Clone(base);
    absolutize_file_keys(doc, s.base_case.parent_path());
    for (size_t i = 0; i < s.parameters.size(); ++i) {
      const auto& p = s.parameters[i];
      const std::string& val = p.values[idx[i]];
      set_path(doc, p.key, val);
      for (const auto& [key, vals] : p.linked) {
        set_path(doc, key, vals[idx[i]]);
        v.linked.emplace_back(key, vals[idx[i]]);
      }
      v.values.emplace_back(p.key, val);
      const std::string leaf = p.key.substr(p.key.rfind('.') + 1);
      v.name += (v.name.empty() ? "" : "_") + leaf + "-" + sanitize(val);
      if (std::count(p.values.begin(), p.values.end(), val) > 1)
        for (const auto& [key, vals] : p.linked) v.name += cat("_", key.substr(key.rfind('.') + 1), "-", sanitize(vals[idx[i]]));
    }
    doc["case"]["name"] = s.name + "/" + v.name;
    v.case_file = s.runs_dir / s.name / "cases" / v.name / "case.yaml";
    YAML::Emitter out;
    out << doc;
    common::write_file_atomic(v.case_file, cat("# generated by jetgroove sweep from ", s.file.string(), "\n",
                                               out.c_str(), "\n"));
    load_case(v.case_file.string());  // validates the substituted values
    s.variants.push_back(v);
    size_t k = 0;  // odometer over the grid
    while (k < idx.size() && ++idx[k] == s.parameters[k].values.size()) idx[k++] = 0;
    if (k == idx.size()) break;
  }
  common::log_info("sweep") << s.name << ": " << s.variants.size() << " runs";
}

// Threads per run when the user did not choose (OMP_NUM_THREADS unset): the cores shared out
// over the concurrent runs, at least one. More threads than cores makes OpenMP's spinning
// barriers wait for descheduled threads (a 2-thread run next to another one ran several times
// slower here); the results do not depend on the thread count.
std::string threads_per_run(int jobs) {
  const char* user = std::getenv("OMP_NUM_THREADS");
  if (user && *user) return user;
  const long cores = ::sysconf(_SC_NPROCESSORS_ONLN);
  return std::to_string(std::max<long>(1, (cores > 0 ? cores : 1) / std::max(1, jobs)));
}

std::vector<size_t> select_variants(const Sweep& s, const std::string& only) {
  std::vector<bool> in(s.variants.size(), false);
  std::stringstream globs(only.empty() ? "*" : only);
  std::string glob;
  while (std::getline(globs, glob, ',')) {
    bool matched = false;
    for (size_t i = 0; i < s.variants.size(); ++i)
      if (::fnmatch(glob.c_str(), s.variants[i].name.c_str(), 0) == 0) in[i] = matched = true;
    if (!matched)
      throw common::ConfigError(cat(s.file.string(), ": --only '", glob, "' matches none of the sweep's ",
                                    s.variants.size(), " run names (`jetgroove sweep ", s.file.string(),
                                    " --status` lists them)"));
  }
  std::vector<size_t> picked;
  for (size_t i = 0; i < s.variants.size(); ++i)
    if (in[i]) picked.push_back(i);
  return picked;
}

void run_sweep_local(const Sweep& s, int jobs, const std::string& bin, const std::string& only) {
  const std::vector<size_t> picked = select_variants(s, only);
  const std::string threads = threads_per_run(jobs);
  common::log_info("sweep") << jobs << " run(s) at a time, " << threads << " thread(s) each"
                            << (std::getenv("OMP_NUM_THREADS") ? " (OMP_NUM_THREADS)" : " (cores / jobs)");
  // SIGINT / SIGTERM / SIGHUP stop the sweep cleanly, whether sent to the group (the runs got it
  // too) or to this process alone: it is passed on to the running runs (an fdem run checkpoints
  // the step it is in), no further run starts, and the sweep ends after them with
  // InterruptedError; the next `jetgroove sweep` resumes the cut runs and caches the done ones.
  common::InterruptScope interruptible;
  std::map<pid_t, std::string> running;
  size_t next = 0, failed = 0, stopped = 0;
  int passed_on = 0;  // the signal already sent to the running runs
  auto reap = [&](pid_t pid, int status) {
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    const bool cut = passed_on != 0 && ((WIFEXITED(status) && WEXITSTATUS(status) == 128 + passed_on) ||
                                        (WIFSIGNALED(status) && WTERMSIG(status) == passed_on));  // resumable
    common::log_info("sweep") << running[pid] << (ok ? ": done" : cut ? ": stopped (resumes when the sweep is run again)"
                                                                       : ": FAILED (see its log)");
    failed += !ok && !cut;
    stopped += cut;
    running.erase(pid);
  };
  auto wait_one = [&]() {  // polls, so that a signal to this process alone is seen at once
    for (;;) {
      const int sig = common::interrupt_signal();
      if (sig != 0 && passed_on == 0) {
        passed_on = sig;
        common::log_info("sweep") << "signal " << sig << " (" << strsignal(sig) << "): stopping " << running.size()
                                  << " running run(s), starting no more";
        for (const auto& [child, name] : running) ::kill(child, sig);
      }
      int status = 0;
      const pid_t pid = ::waitpid(-1, &status, WNOHANG);
      if (pid > 0) return reap(pid, status);
      if (pid < 0) return;  // no child left
      ::usleep(100000);
    }
  };
  while ((next < picked.size() && passed_on == 0) || !running.empty()) {
    if (next < picked.size() && int(running.size()) < jobs && common::interrupt_signal() == 0) {
      const SweepVariant& v = s.variants[picked[next++]];
      const fs::path log = s.runs_dir / s.name / v.name / "run.log";
      fs::create_directories(log.parent_path());
      const pid_t pid = ::fork();
      if (pid == 0) {
        // Appended: a run cut and resumed over several invocations keeps the log of each.
        std::freopen(log.c_str(), "a", stderr);
        std::freopen(log.c_str(), "a", stdout);
        const std::time_t now = std::time(nullptr);
        char date[32];
        std::strftime(date, sizeof date, "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&now));
        std::fprintf(stderr, "=== %s: jetgroove sweep %s starts this run ===\n", date, s.name.c_str());
        std::fflush(stderr);  // exec drops unwritten buffers
        ::setenv("OMP_NUM_THREADS", threads.c_str(), 1);
        const std::string to = s.last_stage.empty() ? stages().back().name : s.last_stage;
        ::execl(bin.c_str(), bin.c_str(), "run", v.case_file.c_str(), "--jobs", "1", "--runs-dir",
                s.runs_dir.c_str(), "--to", to.c_str(), static_cast<char*>(nullptr));
        ::_exit(127);
      }
      running[pid] = v.name;
      common::log_info("sweep") << v.name << ": started (log " << log.string() << ")";
    } else {
      wait_one();
    }
  }
  if (const int sig = passed_on ? passed_on : common::interrupt_signal())
    throw common::InterruptedError(cat("sweep ", s.name, ": stopped by signal ", sig, " (", strsignal(sig), "): ",
                                       picked.size() - next + stopped, " of ", picked.size(),
                                       " runs not finished (", stopped, " cut, they resume; ", picked.size() - next,
                                       " not started); run the same command again to go on"),
                                   sig);
  write_comparison(s);  // the whole grid, with failed and unselected runs too: their rows are empty
  if (failed) throw common::NumericsError(cat("sweep ", s.name, ": ", failed, " of ", picked.size(), " runs failed"));
}

void emit_snakemake(const Sweep& s, const fs::path& dir, const std::string& bin) {
  std::ostringstream os;
  const std::string last = stages().back().name + "/" + stages().back().output;
  os << "# Snakemake workflow for sweep " << s.name << ", generated by jetgroove sweep --emit-snakemake.\n"
     << "# Run locally with `snakemake --cores 2 -s " << (dir / "Snakefile").string()
     << "`, or with a cluster profile.\nJG = \"" << fs::absolute(bin).string() << "\"\nRUNS = \""
     << fs::absolute(s.runs_dir).string() << "\"\nSWEEP = \"" << fs::absolute(s.file).string()
     << "\"\nCASES = {\n";
  for (const auto& v : s.variants) os << "    \"" << v.name << "\": \"" << fs::absolute(v.case_file).string() << "\",\n";
  os << "}\n\nrule all:\n    input: RUNS + \"/" << s.name << "/comparison.csv\"\n\n"
     << "rule comparison:\n    input: expand(RUNS + \"/" << s.name << "/{v}/" << last << "\", v=CASES)\n"
     << "    output: RUNS + \"/" << s.name << "/comparison.csv\"\n"
     << "    shell: \"{JG} sweep {SWEEP} --compare --runs-dir {RUNS}\"\n\n";
  std::string previous;  // each rule's input is the previous stage's main output
  for (const auto& st : stages()) {
    const std::string output = st.name + "/" + st.output;
    os << "rule " << st.name << ":\n";
    if (!previous.empty()) os << "    input: RUNS + \"/" << s.name << "/{v}/" << previous << "\"\n";
    os << "    output: RUNS + \"/" << s.name << "/{v}/" << output << "\"\n"
       << "    params: case=lambda w: CASES[w.v]\n"
       << "    shell: \"{JG} run {params.case} --only " << st.name << " --jobs 1 --runs-dir {RUNS}\"\n\n";
    previous = output;
  }
  common::write_file_atomic(dir / "Snakefile", os.str());
  common::log_info("sweep") << "wrote " << (dir / "Snakefile").string();
}

namespace {
// Plot of the first metric against the first grid axis (one line per value of the others).
void plot_first_metric(const Sweep& s, const std::vector<std::string>& cols,
                       const std::vector<std::map<std::string, double>>& rows, const fs::path& dir) {
  if (cols.empty()) return;
  std::map<std::string, common::PlotSeries> lines;
  for (size_t i = 0; i < s.variants.size(); ++i) {
    const auto it = rows[i].find(cols[0]);
    if (it == rows[i].end()) continue;
    const std::optional<double> x = axis_number(s.parameters[0].key, s.variants[i].values[0].second);
    if (!x) return;  // first axis is not numeric (e.g. a jet target name): the table says it all
    std::string rest;
    for (size_t k = 1; k < s.variants[i].values.size(); ++k)
      rest += (rest.empty() ? "" : ", ") + s.variants[i].values[k].first + "=" + s.variants[i].values[k].second;
    for (const auto& [key, val] : s.variants[i].linked) rest += (rest.empty() ? "" : ", ") + key + "=" + val;
    auto& line = lines[rest];
    line.label = rest;
    line.style = "o-";
    line.x.push_back(*x);
    line.y.push_back(it->second);
  }
  common::PlotSpec spec{cat(s.name, ": ", cols[0], " vs ", s.parameters[0].key), axis_label(s.parameters[0].key), cols[0],
                        false, false, {}};
  for (auto& [k, l] : lines) spec.series.push_back(l);
  if (!spec.series.empty()) common::plot_png(dir / "comparison.png", spec);
}
// With a seed axis (a key ending in ".seed", two values or more): per point of the other axes,
// mean, sample standard deviation, min and max of each metric over the seeds, as
// comparison_by_seed.{csv,md} and, against the first other axis when it is numeric, a plot
// with scatter bars (comparison_by_seed.png).
void write_seed_summary(const Sweep& s, const std::vector<std::string>& cols,
                        const std::vector<std::map<std::string, double>>& rows, const fs::path& dir) {
  size_t seed_axis = s.parameters.size();
  for (size_t k = 0; k < s.parameters.size(); ++k)
    if (s.parameters[k].key.ends_with(".seed") && s.parameters[k].values.size() > 1) seed_axis = k;
  if (seed_axis == s.parameters.size() || cols.empty()) return;
  std::map<std::string, std::vector<size_t>> groups;  // other axes' values -> variants
  for (size_t i = 0; i < s.variants.size(); ++i) {
    std::string g;
    for (size_t k = 0; k < s.variants[i].values.size(); ++k)
      if (k != seed_axis) g += (g.empty() ? "" : ",") + s.variants[i].values[k].second;
    for (const auto& kv : s.variants[i].linked) g += (g.empty() ? "" : ",") + kv.second;
    groups[g].push_back(i);
  }
  std::ostringstream csv, md, plot;
  csv.precision(8);
  md.precision(4);
  plot.precision(8);
  csv << "point,metric,mean,std,min,max,n\n";
  md << "| point | metric | mean | std | min | max | seeds |\n|---|---|---|---|---|---|---|\n";
  const size_t x_axis = seed_axis == 0 ? 1 : 0;
  bool numeric_x = x_axis < s.parameters.size();
  for (size_t i = 0; i < s.variants.size() && numeric_x; ++i)
    numeric_x = axis_number(s.parameters[x_axis].key, s.variants[i].values[x_axis].second).has_value();
  plot << s.name << ": mean +- std over " << s.parameters[seed_axis].values.size() << " seeds\n"
       << (numeric_x ? axis_label(s.parameters[x_axis].key) : std::string("point")) << "\n";
  size_t points = 0;
  for (const auto& [g, members] : groups)
    for (const auto& c : cols) {
      std::vector<double> v;
      for (size_t i : members)
        if (const auto it = rows[i].find(c); it != rows[i].end()) v.push_back(it->second);
      if (v.empty()) continue;
      ++points;
      double mean = 0, var = 0;
      for (double x : v) mean += x / static_cast<double>(v.size());
      for (double x : v) var += (x - mean) * (x - mean) / std::max<double>(1.0, static_cast<double>(v.size() - 1));
      const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
      csv << "\"" << g << "\"," << c << "," << mean << "," << std::sqrt(var) << "," << *lo << "," << *hi << "," << v.size() << "\n";
      md << "| " << g << " | " << c << " | " << mean << " | " << std::sqrt(var) << " | " << *lo << " | " << *hi << " | " << v.size() << " |\n";
      if (numeric_x)
        plot << c << "," << *axis_number(s.parameters[x_axis].key, s.variants[members.front()].values[x_axis].second)
             << "," << mean << "," << std::sqrt(var)
             << "," << *lo << "," << *hi << "," << v.size() << "\n";
    }
  common::write_file_atomic(dir / "comparison_by_seed.csv", csv.str());
  common::write_file_atomic(dir / "comparison_by_seed.md", md.str());
  // A named axis (e.g. a jet target): the table says it all; no run finished yet: nothing to plot.
  if (!numeric_x || points == 0) return;
  common::write_file_atomic(dir / "comparison_by_seed_plot.csv", plot.str());
  common::run_plot_script("pipelines/plot/seed_scatter.py", dir / "comparison_by_seed_plot.csv",
                          dir / "comparison_by_seed.png", "the sweep's seed scatter plot");
}
}  // namespace

void print_status(const Sweep& s, std::ostream& os, const std::string& only) {
  const std::string last = s.last_stage.empty() ? stages().back().name : s.last_stage;
  const std::vector<size_t> picked = select_variants(s, only);
  std::ostringstream rows;
  size_t done = 0, started = 0;
  for (const size_t i : picked) {
    const SweepVariant& v = s.variants[i];
    const fs::path dir = s.runs_dir / s.name / v.name;
    // The first stage up to the last not complete is the one it is in: a stage that reruns
    // (after a rebuild, say) drops its marker while the later stages still hold theirs.
    std::string state = "pending", detail, in;
    for (const auto& st : stages()) {
      if (!fs::exists(dir / st.name / "inputs.sha256")) {
        in = st.name;
        break;
      }
      if (st.name == last) break;
    }
    if (in.empty()) {
      state = "done", ++done;
    } else if (fs::exists(dir / "run.log")) {
      state = "started", ++started;
      detail = in;
      try {
        const DepthSeries d = read_depth_series(dir / "fdem" / "crater.csv");
        if (!d.t.empty()) {
          std::ostringstream at;
          at << std::setprecision(4) << ": t " << d.t.back() << " s, depth " << d.h.back() * 1e3 << " mm";
          detail += at.str();
        }
      } catch (const common::IoError&) {  // none yet, or unreadable: the status says nothing of it
      }
      // fdem/stage.cpp writes them to fdem/checkpoints as checkpoint_<step>.h5.
      const std::vector<fs::path> cps = fdem::list_checkpoints(dir / "fdem" / "checkpoints");
      if (!cps.empty()) {
        const std::string n = cps.front().stem().string();
        detail += cat(", newest checkpoint step ", std::stoll(n.substr(n.find('_') + 1)));
      }
    }
    rows << "| " << v.name << " | " << state << " | " << (detail.empty() ? "-" : detail) << " |\n";
  }
  os << "sweep " << s.name << " (" << (s.runs_dir / s.name).string() << "): " << picked.size() << " runs"
     << (picked.size() < s.variants.size() ? cat(" of ", s.variants.size(), " (--only)") : "") << ", " << done
     << " done, " << started << " started (running or cut: the next `jetgroove sweep` resumes them), "
     << picked.size() - done - started << " pending\n\n| variant | state | where |\n|---|---|---|\n"
     << rows.str();
}

void write_comparison(const Sweep& s) {
  std::vector<std::string> cols = s.metrics;
  std::vector<std::map<std::string, double>> rows;
  for (const auto& v : s.variants) {
    const fs::path f = s.runs_dir / s.name / v.name / "fdem" / "crater.yaml";
    std::map<std::string, double> r;
    if (fs::exists(f))
      for (const auto& kv : YAML::LoadFile(f.string()))
        if (kv.second.IsScalar()) {
          try {
            r[kv.first.as<std::string>()] = kv.second.as<double>();
          } catch (const YAML::Exception&) {
          }
        }
    // Cost columns from the fdem manifest when listed in `metrics` (never by default: wall time
    // differs between runs of the same case): fdem_wall_s (stage wall time), fdem_steps.
    const fs::path man = s.runs_dir / s.name / v.name / "fdem" / "manifest.yaml";
    const auto listed = [&](const char* k) { return std::find(s.metrics.begin(), s.metrics.end(), k) != s.metrics.end(); };
    if ((listed("fdem_wall_s") || listed("fdem_steps")) && fs::exists(man)) {
      const YAML::Node m = YAML::LoadFile(man.string());
      if (m["timings_s"] && m["timings_s"]["total"]) r["fdem_wall_s"] = m["timings_s"]["total"].as<double>();
      if (m["notes"] && m["notes"]["steps"]) r["fdem_steps"] = m["notes"]["steps"].as<double>();
    }
    if (s.metrics.empty())
      for (const auto& [k, x] : r)
        if (std::find(cols.begin(), cols.end(), k) == cols.end()) cols.push_back(k);
    rows.push_back(r);
  }
  std::ostringstream csv, md;
  csv.precision(8);
  md.precision(4);
  csv << "variant";
  md << "| variant |";
  // Each axis's key, then its linked keys (SweepVariant::linked holds them in that order).
  size_t key_cols = 0;
  for (const auto& p : s.parameters) {
    csv << "," << p.key, md << " " << p.key << " |", ++key_cols;
    for (const auto& l : p.linked) csv << "," << l.first, md << " " << l.first << " |", ++key_cols;
  }
  for (const auto& c : cols) csv << "," << c, md << " " << c << " |";
  csv << "\n";
  md << "\n|---|";
  for (size_t i = 0; i < key_cols + cols.size(); ++i) md << "---|";
  md << "\n";
  for (size_t i = 0; i < s.variants.size(); ++i) {
    csv << s.variants[i].name;
    md << "| " << s.variants[i].name << " |";
    for (size_t k = 0, l = 0; k < s.parameters.size(); ++k) {
      const std::string& own = s.variants[i].values[k].second;
      csv << "," << own, md << " " << own << " |";
      for (size_t n = 0; n < s.parameters[k].linked.size(); ++n, ++l)
        csv << "," << s.variants[i].linked[l].second, md << " " << s.variants[i].linked[l].second << " |";
    }
    for (const auto& c : cols) {
      const auto it = rows[i].find(c);
      if (it != rows[i].end()) csv << "," << it->second, md << " " << it->second << " |";
      else csv << ",", md << " - |";
    }
    csv << "\n";
    md << "\n";
  }
  const fs::path dir = s.runs_dir / s.name;
  common::write_file_atomic(dir / "comparison.csv", csv.str());
  common::write_file_atomic(dir / "comparison.md", md.str());
  common::log_info("sweep") << "comparison table: " << (dir / "comparison.md").string();
  plot_first_metric(s, cols, rows, dir);
  write_seed_summary(s, cols, rows, dir);
}

}  // namespace jetgroove::pipelines
