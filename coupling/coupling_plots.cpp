// PNG plots of the coupling stage.
#include "coupling/coupling_plots.hpp"

#include <cstdio>

#include "common/log.hpp"
#include "common/plot.hpp"
#include "coupling/coupling_stage.hpp"

namespace jetgroove::coupling {

using common::cat;
using common::PlotSeries;
using common::PlotSpec;

namespace {

PlotSpec profile_plot(const StandoffResult& sr) {
  PlotSpec spec;
  spec.title = cat("wall pressure increment at standoff ", sr.profile.standoff * 1e3, " mm");
  spec.xlabel = "r [mm]";
  spec.ylabel = "p - Pb [MPa]";
  PlotSeries data{"CFD profile", {}, {}, "o"};
  for (std::size_t i = 0; i < sr.profile.r.size(); ++i) {
    data.x.push_back(sr.profile.r[i] * 1e3);
    data.y.push_back(sr.profile.dp[i] / 1e6);
  }
  spec.series.push_back(data);
  const double r_max = sr.profile.r.back();
  for (std::size_t k = 0; k < sr.all_fits.size(); ++k) {
    const ShapeFit& f = sr.all_fits[k];
    char label[96];
    std::snprintf(label, sizeof label, "%s (RMS %.2f %%)", f.shape.c_str(), sr.all_quality[k].rms * 100);
    PlotSeries s{label, {}, {}, "-"};
    for (int j = 0; j <= 300; ++j) {
      const double r = r_max * j / 300.0;
      s.x.push_back(r * 1e3);
      s.y.push_back(f.value(r) / 1e6);
    }
    spec.series.push_back(s);
  }
  return spec;
}

std::vector<double> s_range(const CouplingResult& res) {
  const double lo = res.table.s.front(), hi = res.table.s.back();
  std::vector<double> s;
  for (int j = 0; j <= 200; ++j) s.push_back(lo + (hi - lo) * j / 200.0);
  return s;
}

PlotSpec decay_plot(const CouplingResult& res) {
  PlotSpec spec;
  const DecayFit& d = res.model.decay;
  spec.title = "peak increment vs standoff";
  spec.xlabel = "standoff s [mm]";
  spec.ylabel = "p0 [MPa]";
  spec.logx = spec.logy = true;
  char label[128];
  std::snprintf(label, sizeof label, "p_core %.1f MPa, x_c %.2f mm%s, n %.2f%s", d.p_core / 1e6,
                d.x_c * 1e3, d.x_c_fitted ? "" : " (default)", d.n, d.n_fitted ? "" : " (default)");
  PlotSeries pts{"fitted p0 per standoff", {}, {}, "o"}, law{label, {}, {}, "-"};
  for (std::size_t i = 0; i < res.model.s_fit.size(); ++i) {
    pts.x.push_back(res.model.s_fit[i] * 1e3);
    pts.y.push_back(res.model.p0_fit[i] / 1e6);
  }
  for (double s : s_range(res)) {
    law.x.push_back(s * 1e3);
    law.y.push_back(res.model.decay.p0(s) / 1e6);
  }
  spec.series = {pts, law};
  return spec;
}

PlotSpec width_plot(const CouplingResult& res) {
  PlotSpec spec;
  spec.title = "width parameter vs standoff";
  spec.xlabel = "standoff s [mm]";
  spec.ylabel = cat(res.model.kind == ShapeKind::Quadratic ? "a" : "r_half", " [mm]");
  const WidthLaw& w = res.model.width;
  char label[128];
  std::snprintf(label, sizeof label, "w_core %.3f mm, m %.2f%s beyond x_c %.2f mm", w.w_core * 1e3,
                w.m, w.m_fitted ? "" : " (n/2)", w.x_c * 1e3);
  PlotSeries pts{"fitted width per standoff", {}, {}, "o"}, law{label, {}, {}, "-"};
  for (std::size_t i = 0; i < res.model.s_fit.size(); ++i) {
    pts.x.push_back(res.model.s_fit[i] * 1e3);
    pts.y.push_back(res.model.width_fit[i] * 1e3);
  }
  for (double s : s_range(res)) {
    law.x.push_back(s * 1e3);
    law.y.push_back(res.model.width.width(s) * 1e3);
  }
  spec.series = {pts, law};
  return spec;
}

}  // namespace

std::map<std::string, std::string> write_coupling_plots(const CouplingResult& res,
                                                        const CouplingSettings&,
                                                        const std::filesystem::path& out_dir) {
  std::map<std::string, std::string> out;
  for (std::size_t i = 0; i < res.standoffs.size(); ++i) {
    char name[40];
    std::snprintf(name, sizeof name, "plots/profile_s%03zu.png", i);
    common::plot_png(out_dir / name, profile_plot(res.standoffs[i]));
    out[name] = name;
  }
  common::plot_png(out_dir / "plots/decay.png", decay_plot(res));
  out["plots/decay.png"] = "plots/decay.png";
  common::plot_png(out_dir / "plots/width.png", width_plot(res));
  out["plots/width.png"] = "plots/width.png";
  return out;
}

}  // namespace jetgroove::coupling
