// Command table, help texts and the error-to-exit-code mapping of the jetgroove binary.
#include "pipelines/cli.hpp"

#include <cstdio>
#include <iostream>

#include "bench/bench.hpp"
#include "cfd/cfd_stage.hpp"
#include "common/error.hpp"
#include "common/files.hpp"
#include "common/interrupt.hpp"
#include "common/nozzle.hpp"
#include "coupling/regression.hpp"
#include "fdem/brazilian.hpp"
#include "fdem/stage.hpp"
#include "common/log.hpp"
#include "common/manifest.hpp"
#include "pipelines/calibrate.hpp"
#include "pipelines/case_file.hpp"
#include "pipelines/runner.hpp"
#include "pipelines/stages.hpp"
#include "pipelines/sweep.hpp"
#include "pipelines/threshold_model.hpp"

namespace jetgroove::pipelines {

using common::cat;

namespace {

std::string case_arg(const Args& a, const char* command) {
  if (a.positional().size() > 1)
    throw common::ConfigError(cat("jetgroove ", command, ": expected one CASE, got ", a.positional().size(),
                                  " arguments"));
  return a.positional().empty() ? std::string("cases/demo") : a.positional()[0];
}

int cmd_check(const Args& a) {
  if (a.positional().size() != 1) throw common::ConfigError("jetgroove check: expected one CASE (see --help)");
  const CaseFile c = load_case(a.positional()[0]);
  std::printf("%s: OK (case \"%s\", %zu defaults used)\n", c.path.c_str(), c.name.c_str(),
              c.config.defaults_used().size());
  if (a.flag("resolved")) std::printf("%s", c.config.resolved_yaml().c_str());
  if (a.flag("model")) std::printf("%s", fdem::describe_model(c.config.root().map("fdem")).c_str());
  return 0;
}

int cmd_schema(const Args&) {
  std::printf("%s", common::schema_markdown(case_schema(), "jetgroove case file reference").c_str());
  return 0;
}

int cmd_run(const Args& a) {
  RunOptions o;
  o.from = a.get("from");
  o.to = a.get("to");
  o.only = a.get("only");
  o.force = a.flag("force");
  o.resume = a.flag("resume");
  o.jobs = a.get_int("jobs", 2);
  o.runs_dir = a.get("runs-dir", "runs");
  return run_case(load_case(case_arg(a, "run")), o);
}

int cmd_bench(const Args& a) {
  bench::BenchOptions o;
  o.quick = a.flag("quick");
  o.filter = a.get("filter");
  o.out_dir = a.get("out", o.out_dir);
  bench::run_benchmarks(o);
  return 0;
}

int cmd_sweep(const Args& a) {
  if (a.positional().size() != 1) throw common::ConfigError("jetgroove sweep: expected one SWEEP.yaml (see --help)");
  Sweep s = load_sweep(a.positional()[0], a.get("runs-dir", "runs"));
  expand_sweep(s);
  const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
  const std::string only = a.get("only");
  if (a.flag("only") && (a.flag("emit-snakemake") || a.flag("compare")))
    throw common::ConfigError("jetgroove sweep: --only picks runs to start or show; the comparison and the Snakemake "
                              "workflow cover the whole grid (snakemake takes its own targets)");
  if (a.flag("emit-snakemake")) {
    emit_snakemake(s, a.get("emit-snakemake"), self);
    return 0;
  }
  if (a.flag("status"))
    print_status(s, std::cout, only);
  else if (a.flag("compare"))
    write_comparison(s);
  else
    run_sweep_local(s, a.get_int("jobs", 1), self, only);
  return 0;
}

int cmd_calibrate(const Args& a) {
  if (a.positional().size() != 1)
    throw common::ConfigError("jetgroove calibrate: expected one CALIBRATION.yaml (see --help)");
  const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
  run_calibration(a.positional()[0], a.get("runs-dir", "runs"), a.get_int("jobs", 1), self);
  return 0;
}

// `jetgroove cfd|couple|fdem|report CASE`: one stage of the runner (with its caching).
int run_single_stage(const Args& a, const char* command, const char* stage) {
  RunOptions o;
  o.only = stage;
  o.force = a.flag("force");
  o.resume = a.flag("resume");
  o.jobs = a.get_int("jobs", 2);
  o.runs_dir = a.get("runs-dir", "runs");
  return run_case(load_case(case_arg(a, command)), o);
}

int cmd_cfd(const Args& a) {
  if (!a.positional().empty() && a.positional()[0] == "import") {
    if (a.positional().size() != 2 || !a.flag("out") || !a.flag("case"))
      throw common::ConfigError("jetgroove cfd import: expected FILE --out OUT.h5 --case CASE (see --help)");
    const CaseFile c = load_case(a.get("case"));
    cfd::import_profiles(a.positional()[1], a.get("out"), common::parse_nozzle(c.config.root()));
    return 0;
  }
  return run_single_stage(a, "cfd", "cfd");
}
int cmd_couple(const Args& a) { return run_single_stage(a, "couple", "coupling"); }
int cmd_fdem(const Args& a) {
  // `jetgroove fdem brazilian FILE`: the Brazilian-disc virtual test (fdem/brazilian.hpp).
  if (!a.positional().empty() && a.positional()[0] == "brazilian") {
    if (a.positional().size() != 2) throw common::ConfigError("jetgroove fdem brazilian: expected one FILE.yaml");
    return fdem::brazilian_command(a.positional()[1], a.get("runs-dir", "runs"));
  }
  return run_single_stage(a, "fdem", "fdem");
}
int cmd_report(const Args& a) { return run_single_stage(a, "report", "report"); }

// `jetgroove threshold RUN...`: the threshold-model cross-check of finished runs
// (pipelines/threshold_model.hpp); writes RUN/fdem/threshold.yaml, optionally one CSV row per run.
int cmd_threshold(const Args& a) {
  if (a.positional().empty()) throw common::ConfigError("jetgroove threshold: expected RUN_DIR [RUN_DIR...] (see --help)");
  std::string csv = threshold_csv_header();
  for (const auto& run : a.positional()) {
    const ThresholdCrossCheck c = threshold_cross_check(run);
    std::printf("%s\n", run.c_str());
    for (const auto& row : threshold_summary(c)) std::printf("  %-52s %s\n", row[0].c_str(), row[1].c_str());
    common::write_file_atomic(std::filesystem::path(run) / "fdem" / "threshold.yaml", threshold_yaml(c));
    csv += threshold_csv_row(c);
  }
  if (a.flag("csv")) common::write_file_atomic(a.get("csv"), csv);
  return 0;
}

int cmd_regress(const Args& a) {
  if (a.positional().size() != 2) throw common::ConfigError("jetgroove regress: expected RUN REFERENCE (see --help)");
  const auto r = coupling::regress(a.positional()[0], a.positional()[1], a.flag("update-golden"));
  std::printf("%s", r.text().c_str());
  return r.passed() ? 0 : 2;
}

const std::vector<OptionSpec> kStageOptions = {
    {"force", "", "rerun even when the inputs are unchanged"},
    {"jobs", "N", "concurrent workers (default 2)"},
    {"runs-dir", "DIR", "where run directories go (default runs)"},
};

// The fdem stage alone can also be told to resume (the other stages have nothing to resume).
const std::vector<OptionSpec> kFdemOptions = [] {
  std::vector<OptionSpec> o = kStageOptions;
  o.push_back({"resume", "", "continue an interrupted run from its last checkpoint"});
  return o;
}();

const std::vector<OptionSpec> kRunOptions = {
    {"from", "STAGE", "start at this stage (earlier stages must be complete)"},
    {"to", "STAGE", "stop after this stage"},
    {"only", "STAGE", "run just this stage"},
    {"force", "", "rerun stages even when their inputs are unchanged"},
    {"resume", "", "continue an interrupted FDEM run from its last checkpoint"},
    {"jobs", "N", "concurrent workers within a stage (default 2)"},
    {"runs-dir", "DIR", "where run directories go (default runs)"},
};

}  // namespace

const std::vector<Command>& commands() {
  static const std::vector<Command> c = {
      {"run", "run the pipeline on a case (default cases/demo)", "jetgroove run [CASE] [options]",
       "Runs cfd -> coupling -> fdem -> report, each stage in runs/<case>/<stage>/ with its manifest.yaml.\n"
       "A stage whose inputs are unchanged is skipped.",
       kRunOptions, cmd_run},
      {"check", "validate a case file without running it", "jetgroove check CASE [--resolved] [--model]",
       "Reports every problem in the case file as file:line:col: key.path: message; exit status 1 if any.",
       {{"resolved", "", "also print the resolved configuration with every default filled in"},
        {"model", "", "also build the FDEM model (mesh, microstructure, flaws; no jet, nothing run) and print its "
                      "counts and granite summary, with the flaw network"}},
       cmd_check},
      {"schema", "print the case-file key reference (Markdown)", "jetgroove schema",
       "Generated from the same declarations the parser uses.", {}, cmd_schema},
      {"cfd", "run the CFD stage, or import profiles made elsewhere",
       "jetgroove cfd CASE [options]\n       jetgroove cfd import FILE --out OUT.h5 --case CASE",
       "Runs OpenFOAM for every standoff of the case (runs/<case>/cfd/), or with `import` converts a\n"
       "CSV (header naming columns and units), OpenFOAM raw surface file or VTK .vtp into\n"
       "pressure_profiles.h5 using the nozzle setting of CASE.",
       {{"force", "", "rerun even when the inputs are unchanged"}, {"jobs", "N", "concurrent standoffs (default 2)"},
        {"runs-dir", "DIR", "where run directories go (default runs)"}, {"out", "OUT.h5", "import: output file"},
        {"case", "CASE", "import: case whose nozzle setting the profiles belong to"}},
       cmd_cfd},
      {"couple", "run the coupling stage (fits, decay, boundary table)", "jetgroove couple CASE [options]",
       "Reads runs/<case>/cfd/pressure_profiles.h5, writes runs/<case>/coupling/.", kStageOptions, cmd_couple},
      {"fdem", "run the FDEM stage", "jetgroove fdem CASE [options]",
       "Reads runs/<case>/coupling/boundary_table.h5, writes runs/<case>/fdem/.\n"
       "`jetgroove fdem brazilian FILE.yaml`: Brazilian-disc test (docs/fdem.md), results in runs/brazilian/<file>/.",
       kFdemOptions, cmd_fdem},
      {"report", "write runs/<case>/report/report.{md,html}", "jetgroove report CASE [options]",
       "Collects the outputs of the earlier stages into one report.", kStageOptions, cmd_report},
      {"regress", "compare a run's pressure profiles, fits and maps with a golden set",
       "jetgroove regress RUN REFERENCE [--update-golden]",
       "RUN is runs/<case>; REFERENCE holds reference.yaml (tolerances) and golden/. Prints error\n"
       "statistics per quantity, writes difference .vti files to RUN/regress/, exit status 2 on failure.",
       {{"update-golden", "", "rewrite REFERENCE/golden/ from RUN (review the diff)"}}, cmd_regress},
      {"sweep", "run a parameter grid over a base case", "jetgroove sweep SWEEP.yaml [options]",
       "Expands the grid into runs/<sweep>/cases/<variant>/case.yaml, runs them (cached stages are\n"
       "shared) and writes runs/<sweep>/comparison.{csv,md,png}. With --emit-snakemake DIR it writes\n"
       "DIR/Snakefile instead, whose rules call the stage commands (snakemake --cores 2 runs it).",
       {{"jobs", "N", "concurrent runs (default 1)"},
        {"emit-snakemake", "DIR", "write a Snakemake workflow to DIR instead of running"},
        {"compare", "", "only write the comparison table from the runs already made"},
        {"status", "", "only say where each run stands (done, started: stage and simulated time, pending)"},
        {"only", "GLOBS", "run (with --status: show) only the runs matching these comma-separated globs"},
        {"runs-dir", "DIR", "where run directories go (default runs)"}},
       cmd_sweep},
      {"calibrate", "fit one case input so that a crater output hits a target",
       "jetgroove calibrate CALIBRATION.yaml [options]",
       "Bracketing search (safeguarded regula falsi) over pipeline runs of the base case, each input value\n"
       "run once per seed (cached stages are shared). Writes runs/<name>/calibration.{csv,yaml,png}: the\n"
       "run table, the fitted value with the scatter of the per-seed solutions, and a plot.",
       {{"jobs", "N", "concurrent runs (default 1)"}, {"runs-dir", "DIR", "where run directories go (default runs)"}},
       cmd_calibrate},
      {"threshold", "fit the PHYSICS.md threshold model to finished runs' crater histories",
       "jetgroove threshold RUN_DIR [RUN_DIR...] [--csv OUT]",
       "For each run directory (runs/<case> with coupling/boundary_table.h5 and fdem/crater.csv) fits\n"
       "dh/dt = k (f(t) p(h) - p_th)+ / p_th, p(h) = p_core min(1, (x_c / (S + h))^n) from the table, to the\n"
       "FDEM depth history; prints p_th, k, the rms residual, the static depth and the bracket for S = 3-4 mm,\n"
       "and writes RUN_DIR/fdem/threshold.yaml (docs/validation.md, Threshold-model cross-check).",
       {{"csv", "OUT", "also write one row per run to OUT"}}, cmd_threshold},
      {"bench", "run the benchmarks, results to bench/results/", "jetgroove bench [--quick] [--filter NAME]",
       "Measures kernel throughput against the machine's measured roofline (STREAM triad, peak FMA)\n"
       "and writes bench/results/<date>-<host>.md and .json.",
       {{"quick", "", "smaller sizes, for a smoke run"},
        {"filter", "NAME", "only benchmarks whose name contains NAME"},
        {"out", "DIR", "results directory (default bench/results)"}},
       cmd_bench},
  };
  return c;
}

namespace {

void print_overview() {
  std::printf("jetgroove %s: water-jet grooving of granite, OpenFOAM jet -> boundary table -> FDEM rock\n\n"
              "usage: jetgroove [--verbose|--quiet] <command> [arguments]\n"
              "       jetgroove --version    (version and the git revision it was built from)\n\ncommands:\n",
              JETGROOVE_VERSION);
  for (const auto& c : commands()) std::printf("  %-10s %s\n", c.name.c_str(), c.summary.c_str());
  std::printf("\n'jetgroove <command> --help' describes a command.\n"
              "exit status: 0 success, 1 bad input, 2 numerical or external-tool failure, 3 internal error\n");
}

void print_help(const Command& c) {
  std::printf("usage: %s\n\n%s\n", c.usage.c_str(), c.details.c_str());
  if (!c.options.empty()) std::printf("\noptions:\n");
  for (const auto& o : c.options) {
    const std::string lhs = "--" + o.name + (o.value_name.empty() ? "" : " " + o.value_name);
    std::printf("  %-18s %s\n", lhs.c_str(), o.help.c_str());
  }
}

int dispatch(std::vector<std::string> argv) {
  while (!argv.empty() && (argv[0] == "--verbose" || argv[0] == "--quiet")) {
    common::set_log_level(argv[0] == "--verbose" ? common::LogLevel::Debug : common::LogLevel::Warn);
    argv.erase(argv.begin());
  }
  if (argv.empty() || argv[0] == "--help" || argv[0] == "-h" || argv[0] == "help") {
    print_overview();
    return argv.empty() ? 1 : 0;
  }
  if (argv[0] == "--version") {  // the revision every manifest records ("-dirty": uncommitted changes)
    std::printf("jetgroove %s (git %s)\n", JETGROOVE_VERSION, common::base_versions().at("git_revision").c_str());
    return 0;
  }
  for (const auto& c : commands()) {
    if (c.name != argv[0]) continue;
    std::vector<std::string> rest(argv.begin() + 1, argv.end());
    for (const auto& r : rest)
      if (r == "--help" || r == "-h") return print_help(c), 0;
    return c.run(Args(c.name, rest, c.options));
  }
  std::vector<std::string> names;
  for (const auto& c : commands()) names.push_back(c.name);
  const std::string near = common::closest_match(argv[0], names);
  throw common::ConfigError(cat("unknown command \"", argv[0], "\"",
                                near.empty() ? "" : cat(" (did you mean \"", near, "\"?)"),
                                "; 'jetgroove --help' lists the commands"));
}

}  // namespace

int run_cli(int argc, char** argv) {
  common::install_interrupt_handlers();
  try {
    return dispatch(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const common::Error& e) {
    std::fprintf(stderr, "jetgroove: %s:\n%s\n", e.kind(), e.what());
    return static_cast<int>(e.exit_code());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "jetgroove: internal error: %s\n", e.what());
    return static_cast<int>(common::ExitCode::Internal);
  }
}

}  // namespace jetgroove::pipelines
