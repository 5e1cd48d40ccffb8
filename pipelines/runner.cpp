// Runs the selected stages in order, each in runs/<case>/<stage>/, and times them.
#include "pipelines/runner.hpp"

#include <chrono>

#include "common/error.hpp"
#include "common/log.hpp"
#include "common/progress.hpp"
#include "pipelines/stages.hpp"

namespace jetgroove::pipelines {

using common::cat;

namespace {
std::vector<const Stage*> selected(const RunOptions& o) {
  if (!o.only.empty()) return {&find_stage(o.only)};
  std::vector<const Stage*> out;
  bool on = o.from.empty();
  if (!on) find_stage(o.from);  // validates the name
  for (const auto& s : stages()) {
    on = on || s.name == o.from;
    if (on) out.push_back(&s);
  }
  return out;
}
}  // namespace

int run_case(const CaseFile& c, const RunOptions& o) {
  const auto todo = selected(o);
  std::string missing;
  for (const Stage* s : todo)
    if (!s->run) missing += (missing.empty() ? "" : ", ") + s->name;
  if (!missing.empty())
    throw common::InternalError(cat("case ", c.name, ": stage(s) not yet available in this build: ", missing,
                                    ". Nothing was run."));
  common::StageContext ctx;
  ctx.case_name = c.name;
  ctx.case_file = c.path;
  ctx.run_dir = std::filesystem::path(o.runs_dir) / c.name;
  ctx.config = &c.config;
  ctx.jobs = o.jobs;
  ctx.force = o.force;
  ctx.resume = o.resume;
  for (const Stage* s : todo) {
    const auto t0 = std::chrono::steady_clock::now();
    common::log_info("run") << "stage " << s->name << ": " << s->summary;
    s->run(ctx);
    const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    common::log_info("run") << "stage " << s->name << " done in " << common::format_duration(dt);
  }
  common::log_info("run") << "results in " << ctx.run_dir.string();
  return 0;
}

}  // namespace jetgroove::pipelines
