// What one run of a study produced: its trim, its peak loads, or why it did not finish.
#pragma once

#include <limits>
#include <nlohmann/json.hpp>
#include <string>

namespace pds::sweep {

enum class RunStatus {
  kOk,        // ran to the end (duration or ground)
  kDiverged,  // the simulation failed (dynamics::SimulationError): reason says when, where, which state
  kInvalid,   // the parameters make no usable scenario (e.g. a stage start after the next one's)
};
const char* statusName(RunStatus s);
bool parseStatus(const std::string& text, RunStatus& out);

struct RunResult {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  long index = -1;
  RunStatus status = RunStatus::kInvalid;
  std::string reason;  // empty when ok
  // Settled trim over the last 10 s (ok runs only).
  double settled_alpha_deg = kNaN, alpha_spread_deg = kNaN;
  bool high_trim = false;
  // The lowest parafoil alpha after deployment start: below the low trim in a run that settles
  // high, the canopy swung down past it and back up (the study's P3D3).
  double min_alpha_deg = kNaN, min_alpha_t_s = kNaN;  // time since deployment start
  // Peaks over the output samples up to the end (or up to the divergence).
  double peak_line_load_n = kNaN;   // peak line tension (line_tension.hpp); compression is not load
  double peak_line_load_t_s = kNaN;  // since deployment start (release_time_s)
  int peak_line_load_stage = 0;     // 1-based stage at the peak, 0 before stage 1
  // Peak line load while stage 1 inflates and holds (until stage 2 fires): with stages combined,
  // the load of the larger first opening the study asks to examine.
  double peak_line_load_stage1_n = kNaN;
  // Where the rigid lines push instead of pull: real lines would be slack (snatch loads follow).
  double min_line_tension_n = kNaN;  // negative: the largest compression
  double line_slack_s = 0.0;         // time in compression, over the output samples
  double peak_q_area_n = kNaN;      // q * S'
  double peak_vehicle_accel_mps2 = kNaN;  // |inertial acceleration of the vehicle CG|
  double peak_load_factor_g = kNaN;       // |specific force at the CG| / g (what an accelerometer feels)
  std::string ended_by;  // duration, ground, diverged, invalid
  double end_t_s = kNaN;  // since deployment start: last sample, or the divergence time
  int diverged_stage = 0;  // 1-based stage the divergence happened in
};

// One result as a JSON object and back, exactly (doubles round-trip; NaN is null). Used by the
// resume log and to move results between MPI ranks. fromJson throws std::runtime_error.
nlohmann::json toJson(const RunResult& r);
RunResult resultFromJson(const nlohmann::json& j);

}  // namespace pds::sweep
