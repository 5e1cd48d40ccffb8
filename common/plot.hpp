// PNG line plots through Debian's python3-matplotlib (common/plot/plot.py): C++ writes the
// data as CSV, the script draws it. Used by every stage for its diagnostic plots.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace jetgroove::common {

struct PlotSeries {
  std::string label;
  std::vector<double> x, y;
  std::string style = "-";  // matplotlib format: "-", "--", "o", "o-", ...
};

struct PlotSpec {
  std::string title, xlabel, ylabel;
  bool logx = false, logy = false;
  std::vector<PlotSeries> series;
};

// The Python interpreter that has matplotlib (Debian's /usr/bin/python3 when present).
std::string python3();

// Writes `png` atomically; throws ExternalToolError if python3/matplotlib fails.
void plot_png(const std::filesystem::path& png, const PlotSpec& spec);

// Runs a matplotlib script of the source tree (`script` relative to it) as
// `python3 SCRIPT DATA PNG`, the PNG appearing atomically; `what` names the plot in the
// ExternalToolError if the script fails. Every plot of the project goes through here.
void run_plot_script(const std::string& script, const std::filesystem::path& data,
                     const std::filesystem::path& png, const std::string& what);

}  // namespace jetgroove::common
