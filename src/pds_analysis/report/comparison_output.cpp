#include "pds_analysis/report/comparison_output.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "pds_common/angles.hpp"
#include "pds_common/atomic_file.hpp"
#include "pds_common/child_process.hpp"
#include "pds_common/staged_output.hpp"

namespace pds::analysis {

namespace fs = std::filesystem;

namespace {
constexpr double kTableStep_rad = 0.5 * M_PI / 180.0;

void put(std::ostream& o, double v) {
  if (!std::isfinite(v)) return;  // empty field: no value
  char b[32];
  std::snprintf(b, sizeof b, "%.7g", v);
  o << b;
}

void checkPlotter(const fs::path& plot_script, const std::string& python) {
  if (!fs::exists(plot_script)) throw std::runtime_error("plot script " + plot_script.string() + " does not exist");
  if (::access(python.c_str(), X_OK) != 0)
    throw std::runtime_error("the plots need " + python + " with matplotlib (Debian: apt-get install python3-matplotlib)"
                             ", and " + python + " is not there");
}
}  // namespace

std::string alignedCsvName(const FlightComparison& f) { return f.id + "_aligned.csv"; }
std::string tableCsvName(const FlightComparison& f) { return f.id + "_table.csv"; }

std::vector<PlotSpec> plotSpecs(const FlightComparison& f) {
  const std::string time = kTimeAxisLabel;
  const std::string alpha = axisLabel(channelInfo(Channel::kAlphaParafoil));
  std::vector<PlotSpec> p;
  for (const ChannelInfo& i : channelInfos())
    p.push_back({"plots/" + f.id + "_" + i.name + ".png", "channel", i.name, f.target.name + ": " + i.label, time,
                 axisLabel(i)});
  p.push_back({"plots/" + f.id + "_CL_alpha.png", "coefficient", "CL", f.target.name + ": C_L against parafoil alpha",
               alpha, axisLabel(channelInfo(Channel::kCL))});
  p.push_back({"plots/" + f.id + "_CD_alpha.png", "coefficient", "CD", f.target.name + ": C_D against parafoil alpha",
               alpha, axisLabel(channelInfo(Channel::kCD))});
  p.push_back({"plots/" + f.id + "_cm_conf_alpha.png", "cm_conf", "cm_conf",
               f.target.name + ": Cm_conf against parafoil alpha", alpha, aero::kCmConfLabel});
  p.push_back({"plots/" + f.id + "_alpha_sources.png", "alpha_sources", "alpha_parafoil",
               f.target.name + ": parafoil alpha from the true parafoil pitch and from the vehicle pitch", time,
               axisLabel(channelInfo(Channel::kAlphaParafoil))});
  return p;
}

void writeAlignedCsv(const FlightComparison& f, const fs::path& path) {
  const FlightTarget& t = f.target;
  writeFileAtomically(path, [&](std::ostream& o) {
    o << "# aligned channels of " << t.name << " (display units: deg for angles); model index m = 0 base";
    if (f.models.size() > 1) o << ", 1 with overlay";
    o << "; residual = model - flight; <ch>_used = 1 where the sample enters the comparison; time_s = time since "
         "vehicle release, t_rel_s = time since deployment start (" << t.release_time_s << " s)\n";
    o << "time_s,t_rel_s,stage,area_m2,wind_unreliable,wind_filled";
    for (const ChannelInfo& i : channelInfos()) {
      o << ',' << i.name << "_flight," << i.name << "_used";
      for (std::size_t m = 0; m < f.models.size(); ++m) o << ',' << i.name << "_model" << m << ',' << i.name << "_residual" << m;
    }
    o << ",table_CL,table_CD,table_cm_conf,flight_cm_conf\n";
    const ComparisonReport& r0 = f.reports.front();
    for (std::size_t k = 0; k < t.t_rel_s.size(); ++k) {
      put(o, t.record.time_s[k]);
      o << ',';
      put(o, t.t_rel_s[k]);
      o << ',' << stageBucket(t.stage[k]) << ',';
      put(o, t.reduction.area_m2[k]);
      o << ',' << (t.reduction.wind_unreliable[k] ? 1 : 0) << ',' << (t.reduction.wind_filled[k] ? 1 : 0);
      for (const ChannelInfo& i : channelInfos()) {
        const std::size_t c = index(i.id);
        o << ',';
        put(o, t.values[c][k] * i.display_per_si);
        o << ',' << (std::isfinite(t.compared[c][k]) ? 1 : 0);
        for (const ModelTrack& m : f.models) {
          o << ',';
          put(o, m.values[c][k] * i.display_per_si);
          o << ',';
          put(o, residual(i.id, m.values[c][k], t.compared[c][k]) * i.display_per_si);
        }
      }
      for (const auto* v : {&r0.table_CL, &r0.table_CD, &r0.table_cm_conf, &r0.flight_cm_conf}) {
        o << ',';
        put(o, (*v)[k]);
      }
      o << '\n';
    }
  });
}

void writeTableCsv(const FlightComparison& f, const fs::path& path) {
  const aero::AeroTable& tab = *f.table;
  // The range where all three coefficients are defined (a kError table refuses anything else).
  double lo = -INFINITY, hi = INFINITY;
  for (aero::Coefficient c : {aero::Coefficient::kCL, aero::Coefficient::kCD, aero::Coefficient::kCM}) {
    lo = std::max(lo, tab.table(c).minAlphaRad());
    hi = std::min(hi, tab.table(c).maxAlphaRad());
  }
  writeFileAtomically(path, [&](std::ostream& o) {
    o << "# the model's aero table " << tab.name() << " and its Cm_conf for this flight's geometry\n";
    o << "alpha_deg,CL,CD,CM,cm_conf\n";
    for (double a = lo; a <= hi + 1e-12; a += kTableStep_rad) {
      bool out_of_range = false;
      const aero::AeroCoefficients c = tab.at(a, out_of_range);
      put(o, a * kRadToDeg);
      for (double v : {c.CL, c.CD, c.CM, aero::cmConfluence(c, a, f.geometry)}) {
        o << ',';
        put(o, v);
      }
      o << '\n';
    }
  });
}

void writeComparisonFiles(const ComparisonRun& run, const fs::path& dir, const fs::path& plot_script,
                          const std::string& python, const std::function<void(const std::string&)>& progress) {
  auto say = [&](const std::string& s) {
    if (progress) progress(s);
  };
  const bool plots = !python.empty();  // no python: comparison.json and the aligned channels only
  if (plots) checkPlotter(plot_script, python);
  fs::create_directories(dir);
  for (const FlightComparison& f : run.flights) {
    writeAlignedCsv(f, dir / alignedCsvName(f));
    if (f.table) writeTableCsv(f, dir / tableCsvName(f));
  }
  const std::string json = comparisonJson(run).dump(1);
  writeFileAtomically(dir / "comparison.json", [&](std::ostream& o) { o << json << '\n'; });
  if (!plots) return;
  fs::create_directories(dir / "plots");
  say("plotting (" + plot_script.string() + ")...");
  pds::runPlotScript(python, plot_script.string(), dir.string());
  for (const FlightComparison& f : run.flights)
    for (const PlotSpec& p : plotSpecs(f))
      if (!fs::exists(dir / p.file)) throw std::runtime_error("the plot script did not write " + p.file);
  const std::string html = comparisonHtml(run);
  writeFileAtomically(dir / "report.html", [&](std::ostream& o) { o << html; });
}

void writeComparisonReport(const ComparisonRun& run, const fs::path& out_dir, const fs::path& plot_script,
                           const std::string& python, const std::function<void(const std::string&)>& progress) {
  if (!python.empty()) checkPlotter(plot_script, python);
  StagedOutput out(out_dir);
  writeComparisonFiles(run, out.dir(), plot_script, python, progress);
  writeRunIndex(out.dir(), "pds_compare: " + comparisonTitle(run), "Model: " + run.model_source);
  out.publish();
}

}  // namespace pds::analysis
