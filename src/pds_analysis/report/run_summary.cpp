#include "pds_analysis/report/run_summary.hpp"

#include <cmath>
#include <sstream>
#include "pds_common/angles.hpp"

namespace pds::analysis {


aero::CanopyGeometry canopyGeometry(const dynamics::Scenario& s) {
  return {s.parafoil.line_length_m, s.parafoil.chord_m, s.parafoil.rigging_angle_rad};
}

std::vector<aero::Trim> tableTrims(const dynamics::Scenario& s) {
  return aero::findTrims(s.aero, canopyGeometry(s), s.trim_search_lo_rad, s.trim_search_hi_rad);
}

nlohmann::json summaryJson(const dynamics::Scenario& sc, const dynamics::SimulationResult& r) {
  nlohmann::json j;
  j["scenario"] = sc.name;
  j["source"] = sc.source;
  j["release_time_s"] = sc.release_time_s;
  j["duration_s"] = r.samples.empty() ? 0.0 : r.samples.back().t_s - sc.release_time_s;
  j["ended_by"] = r.summary.ended_by;
  nlohmann::json trims = nlohmann::json::array();
  for (const aero::Trim& t : tableTrims(sc))
    trims.push_back({{"alpha_deg", t.alpha_rad * kRadToDeg}, {"stable", t.stable()},
                     {"dCm_conf_dalpha_per_rad", t.slope_per_rad}});
  j["table_trims"] = trims;
  const dynamics::TrimOutcome& t = r.summary.trim;
  j["settled"] = {{"alpha_deg", t.settled_alpha_rad * kRadToDeg},
                  {"spread_deg", t.alpha_spread_rad * kRadToDeg},
                  {"trim", t.high_trim ? "high" : "low"},
                  {"window_s", {t.window_start_s, t.window_end_s}}};
  nlohmann::json stages = nlohmann::json::array();
  for (const auto& e : r.summary.stage_events) {
    const auto& st = sc.schedule.stages[static_cast<std::size_t>(e.stage_index)];
    stages.push_back({{"stage", e.stage_index + 1}, {"fired_s", e.fired_s}, {"inflated_s", e.fired_s + st.inflate_s},
                      {"area_m2", st.area_m2}});
  }
  j["stages"] = stages;
  j["rhs_evaluations"] = r.summary.rhs_evaluations;
  j["integrator_steps"] = r.summary.steps;
  j["aero_out_of_range_samples"] = r.summary.aero_out_of_range_samples;
  return j;
}

std::string summaryText(const dynamics::Scenario& sc, const dynamics::SimulationResult& r) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(2);
  o << "scenario " << sc.name << ": " << r.samples.size() << " samples, ended by " << r.summary.ended_by << "\n";
  o << "table trims (Cm_conf = 0):";
  for (const aero::Trim& t : tableTrims(sc)) o << "  " << t.alpha_rad * kRadToDeg << " deg " << (t.stable() ? "stable" : "unstable");
  o << "\nstages:";
  for (const auto& e : r.summary.stage_events) o << "  " << e.stage_index + 1 << "@" << e.fired_s << "s";
  const dynamics::TrimOutcome& t = r.summary.trim;
  o << "\nsettled parafoil alpha " << t.settled_alpha_rad * kRadToDeg << " deg (" << (t.high_trim ? "high" : "low")
    << " trim; spread " << t.alpha_spread_rad * kRadToDeg << " deg over t = " << t.window_start_s << ".."
    << t.window_end_s << " s)\n";
  if (r.summary.aero_out_of_range_samples > 0)
    o << "warning: " << r.summary.aero_out_of_range_samples
      << " samples looked up the aero table outside its breakpoints (held at the end values)\n";
  return o.str();
}

}  // namespace pds::analysis
