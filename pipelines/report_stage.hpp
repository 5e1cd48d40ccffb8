// The report stage: reads what the earlier stages wrote under runs/<case>/ and renders
// runs/<case>/report/report.md and a self-contained report.html. No physics here.
#pragma once
#include "common/stage.hpp"

namespace jetgroove::pipelines {

void run_report(const common::StageContext& ctx);

}  // namespace jetgroove::pipelines
