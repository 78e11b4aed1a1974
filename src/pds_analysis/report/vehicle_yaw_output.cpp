#include "pds_analysis/report/vehicle_yaw_output.hpp"

#include <cmath>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "pds_analysis/report/before_after.hpp"
#include "pds_common/atomic_file.hpp"
#include "pds_common/child_process.hpp"
#include "pds_common/run_index.hpp"
#include "pds_common/staged_output.hpp"

namespace pds::analysis {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json vehicleYawJson(const VehicleYawRun& run, const std::vector<std::string>& ids) {
  const VehicleYawFit& f = run.fit;
  json j;
  j["format"] = "pds-vehicle-yaw-fit/1";
  j["command_line"] = run.command_line;
  j["window_s"] = {run.options.window_start_s, run.options.window_end_s};
  j["yaw_moment_m3_per_rad"] = {{"fitted", f.yaw_moment_m3_per_rad}, {"std_error", number(f.yaw_moment_se)},
                                {"before", f.yaw_moment_before}};
  j["yaw_damping_m4"] = {{"fitted", f.yaw_damping_m4}, {"std_error", number(f.yaw_damping_se)},
                         {"before", f.yaw_damping_before}};
  j["relative_yaw_weight"] = run.options.relative_yaw_weight;
  j["cost_before"] = f.cost_before;
  j["cost_after"] = f.cost_after;
  j["starts"] = json::array();
  for (std::size_t i = 0; i < f.start_costs.size(); ++i)
    j["starts"].push_back({{"yaw_moment_m3_per_rad_start", run.options.start_yaw_moment_m3_per_rad[i]},
                           {"yaw_moment_m3_per_rad_end", f.start_yaw_moments[i]},
                           {"cost_end", f.start_costs[i]}});
  j["simulations"] = f.simulations;
  j["stop_reason"] = f.stop_reason;
  j["flights"] = json::array();
  for (std::size_t k = 0; k < f.flights.size(); ++k) {
    const VehicleYawFlightFit& ff = f.flights[k];
    j["flights"].push_back({{"name", ff.name},
                            {"id", ids[k]},
                            {"model", run.model_sources[k]},
                            {"overlay", ids[k] + "_vehicle_yaw.yaml"},
                            {"twist_deg", {{"fitted", ff.twist_deg}, {"std_error", number(ff.twist_se_deg)}}},
                            {"twist_rate_dps", {{"fitted", ff.twist_rate_dps}, {"std_error", number(ff.twist_rate_se_dps)}}},
                            {"samples", ff.samples},
                            {"rms_before_deg", ff.rms_before_deg},
                            {"rms_after_deg", ff.rms_after_deg},
                            {"cost_before", ff.cost_before},
                            {"cost_after", ff.cost_after},
                            {"trajectory_cost_before", ff.trajectory_cost_before},
                            {"trajectory_cost_after", ff.trajectory_cost_after},
                            {"flight_period_s", number(ff.flight_period_s)},
                            {"model_period_s", number(ff.model_period_s)}});
  }
  return j;
}

void writeCsv(const VehicleYawFit& fit, const std::vector<std::string>& ids, const fs::path& path) {
  writeFileAtomically(path, [&](std::ostream& o) {
    o << "# relative yaw (deg) over the swing's window: flight, model as given, model fitted; t_rel_s = time since "
         "deployment start\nflight,t_rel_s,flight_deg,before_deg,after_deg\n"
      << std::setprecision(7);
    for (std::size_t k = 0; k < fit.flights.size(); ++k) {
      const VehicleYawFlightFit& f = fit.flights[k];
      for (std::size_t i = 0; i < f.t_rel_s.size(); ++i)
        if (std::isfinite(f.flight_deg[i]))
          o << ids[k] << ',' << f.t_rel_s[i] << ',' << f.flight_deg[i] << ',' << f.before_deg[i] << ',' << f.after_deg[i]
            << '\n';
    }
  });
}

}  // namespace

std::vector<std::string> vehicleYawFlightIds(const VehicleYawFit& fit) {
  std::vector<std::string> ids;
  for (std::size_t k = 0; k < fit.flights.size(); ++k)
    ids.push_back("f" + std::to_string(k + 1) + "_" + fileSafeName(fit.flights[k].name));
  return ids;
}

void writeVehicleYawOutputs(const VehicleYawRun& run, const fs::path& out_dir, const fs::path& plot_script,
                            const std::string& python, const std::function<void(const std::string&)>& progress) {
  StagedOutput out(out_dir);
  const fs::path& dir = out.dir();
  const std::vector<std::string> ids = vehicleYawFlightIds(run.fit);
  writeFileAtomically(dir / "vehicle_yaw.yaml", [&](std::ostream& o) { o << vehicleYawOverlayYaml(run.fit, nullptr); });
  for (std::size_t k = 0; k < ids.size(); ++k)
    writeFileAtomically(dir / (ids[k] + "_vehicle_yaw.yaml"),
                        [&](std::ostream& o) { o << vehicleYawOverlayYaml(run.fit, &run.fit.flights[k]); });
  const std::string j = vehicleYawJson(run, ids).dump(1);
  writeFileAtomically(dir / "vehicle_yaw.json", [&](std::ostream& o) { o << j << '\n'; });
  writeCsv(run.fit, ids, dir / "vehicle_yaw.csv");
  if (!python.empty()) {
    if (progress) progress("plotting (" + plot_script.string() + ")...");
    runPlotScript(python, plot_script.string(), dir.string());
    if (!fs::exists(dir / "plots" / "relative_yaw.png"))
      throw std::runtime_error("the plot script did not write plots/relative_yaw.png");
  }
  writeRunIndex(dir, "pds_yaw_fit: the vehicle's weathercock in yaw and the lines' twist at release",
                "Models: " + [&] {
                  std::string s;
                  for (const auto& m : run.model_sources) s += (s.empty() ? "" : ", ") + m;
                  return s;
                }());
  out.publish();
}

}  // namespace pds::analysis
