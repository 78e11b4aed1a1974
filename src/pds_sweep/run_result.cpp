#include "pds_sweep/run_result.hpp"

#include <cmath>
#include <stdexcept>

namespace pds::sweep {

const char* statusName(RunStatus s) {
  switch (s) {
    case RunStatus::kOk: return "ok";
    case RunStatus::kDiverged: return "diverged";
    case RunStatus::kInvalid: return "invalid";
  }
  return "?";
}

bool parseStatus(const std::string& text, RunStatus& out) {
  for (RunStatus s : {RunStatus::kOk, RunStatus::kDiverged, RunStatus::kInvalid})
    if (text == statusName(s)) {
      out = s;
      return true;
    }
  return false;
}

namespace {
nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }
double number(const nlohmann::json& j, const char* key) {
  const auto& v = j.at(key);
  return v.is_null() ? RunResult::kNaN : v.get<double>();
}
}  // namespace

nlohmann::json toJson(const RunResult& r) {
  return {{"run", r.index},
          {"status", statusName(r.status)},
          {"reason", r.reason},
          {"settled_alpha_deg", number(r.settled_alpha_deg)},
          {"min_alpha_deg", number(r.min_alpha_deg)},
          {"min_alpha_t_s", number(r.min_alpha_t_s)},
          {"alpha_spread_deg", number(r.alpha_spread_deg)},
          {"high_trim", r.high_trim},
          {"peak_line_load_n", number(r.peak_line_load_n)},
          {"peak_line_load_t_s", number(r.peak_line_load_t_s)},
          {"peak_line_load_stage", r.peak_line_load_stage},
          {"peak_line_load_stage1_n", number(r.peak_line_load_stage1_n)},
          {"min_line_tension_n", number(r.min_line_tension_n)},
          {"line_slack_s", number(r.line_slack_s)},
          {"peak_q_area_n", number(r.peak_q_area_n)},
          {"peak_vehicle_accel_mps2", number(r.peak_vehicle_accel_mps2)},
          {"peak_load_factor_g", number(r.peak_load_factor_g)},
          {"ended_by", r.ended_by},
          {"end_t_s", number(r.end_t_s)},
          {"diverged_stage", r.diverged_stage}};
}

RunResult resultFromJson(const nlohmann::json& j) {
  try {
    RunResult r;
    r.index = j.at("run").get<long>();
    if (!parseStatus(j.at("status").get<std::string>(), r.status))
      throw std::runtime_error("unknown status '" + j.at("status").get<std::string>() + "'");
    r.reason = j.at("reason").get<std::string>();
    r.settled_alpha_deg = number(j, "settled_alpha_deg");
    r.min_alpha_deg = number(j, "min_alpha_deg");
    r.min_alpha_t_s = number(j, "min_alpha_t_s");
    r.alpha_spread_deg = number(j, "alpha_spread_deg");
    r.high_trim = j.at("high_trim").get<bool>();
    r.peak_line_load_n = number(j, "peak_line_load_n");
    r.peak_line_load_t_s = number(j, "peak_line_load_t_s");
    r.peak_line_load_stage = j.at("peak_line_load_stage").get<int>();
    r.peak_line_load_stage1_n = number(j, "peak_line_load_stage1_n");
    r.min_line_tension_n = number(j, "min_line_tension_n");
    r.line_slack_s = number(j, "line_slack_s");
    r.peak_q_area_n = number(j, "peak_q_area_n");
    r.peak_vehicle_accel_mps2 = number(j, "peak_vehicle_accel_mps2");
    r.peak_load_factor_g = number(j, "peak_load_factor_g");
    r.ended_by = j.at("ended_by").get<std::string>();
    r.end_t_s = number(j, "end_t_s");
    r.diverged_stage = j.at("diverged_stage").get<int>();
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("bad run result: ") + e.what());
  }
}

}  // namespace pds::sweep
