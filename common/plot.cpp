// Writes plot data as CSV and runs common/plot/plot.py (matplotlib) to draw the PNG.
#include "common/plot.hpp"

#include <sys/wait.h>

#include <cstdlib>
#include <sstream>

#include "common/error.hpp"
#include "common/files.hpp"
#include "common/log.hpp"

namespace jetgroove::common {

namespace {
std::string quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}
}  // namespace

std::string python3() {
  // Debian's interpreter carries python3-matplotlib; a python3 earlier on PATH (pyenv) may not.
  return std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
}

void plot_png(const std::filesystem::path& png, const PlotSpec& spec) {
  // Data file: header lines "#key=value", then "series,label,style" and "x,y" rows.
  std::ostringstream os;
  os.precision(12);
  os << "#title=" << spec.title << "\n#xlabel=" << spec.xlabel << "\n#ylabel=" << spec.ylabel
     << "\n#logx=" << spec.logx << "\n#logy=" << spec.logy << "\n";
  for (const auto& s : spec.series) {
    os << "@series\t" << s.label << "\t" << s.style << "\n";
    for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) os << s.x[i] << "," << s.y[i] << "\n";
  }
  const std::filesystem::path data = png.string() + ".data.csv";
  write_file_atomic(data, os.str());
  try {
    run_plot_script("common/plot/plot.py", data, png, "plotting");
  } catch (...) {
    std::filesystem::remove(data);
    throw;
  }
  std::filesystem::remove(data);
}

void run_plot_script(const std::string& script, const std::filesystem::path& data,
                     const std::filesystem::path& png, const std::string& what) {
  AtomicPath out(png);
  const std::string cmd = cat(python3(), " ", quote(std::string(JETGROOVE_SOURCE_DIR) + "/" + script), " ",
                              quote(data.string()), " ", quote(out.tmp().string()), " 2>&1");
  const int rc = std::system(cmd.c_str());
  if (rc != 0)
    throw ExternalToolError(cat(png.string(), ": ", what, " failed (python3 with matplotlib, Debian package "
                                "python3-matplotlib; exit status ", WEXITSTATUS(rc), ")"));
  out.commit();
}

}  // namespace jetgroove::common
