// stage_drag_spike: the canopy structure deforms as lift builds during a stage and drag rises
// for a while (the study: "during second stage, a drag increase was hard coded into the program").
#include "pds_dynamics/effect.hpp"

namespace pds::dynamics {
namespace {
class StageDragSpike final : public Effect {
 public:
  StageDragSpike() {
    declare({"stage", 2.0, 1.0, 9.0, "stage number", true});
    declare({"delta_CD", 0.2, 0.0, 1.5, "C_D"});
    declare({"duration_s", 4.0, 0.2, 15.0, "s", false, 0.0, false, false});
    parametersChanged();
  }
  std::string id() const override { return "stage_drag_spike"; }
  std::string description() const override {
    return "C_D raised by `delta_CD` for the first `duration_s` of stage `stage` (canopy deformation at high C_L)";
  }
  std::unique_ptr<Effect> clone() const override { return std::make_unique<StageDragSpike>(*this); }
  void modifyCanopyAero(const EffectContext& ctx, aero::AeroCoefficients& c) const override {
    if (ctx.stage == stage_index_ && ctx.t_s - ctx.stage_start_s < duration_s_) c.CD += delta_CD_;
  }
  std::vector<double> switchTimes(const staging::StageSchedule& realised) const override {
    if (stage_index_ < 0 || static_cast<std::size_t>(stage_index_) >= realised.stages.size()) return {};
    return {realised.stages[static_cast<std::size_t>(stage_index_)].start_s + duration_s_};
  }
  bool mayActWithin(const staging::StageSchedule& planned, double t0_s, double t1_s) const override {
    if (!staging::allTimeTriggered(planned)) return true;
    if (stage_index_ < 0 || static_cast<std::size_t>(stage_index_) >= planned.stages.size()) return false;
    const staging::StageSpan s = staging::stageSpan(planned, static_cast<std::size_t>(stage_index_));
    // Active from the stage's start for duration_s (or until the next stage); its switch time is
    // the end of that, inside the same closed interval.
    return t1_s >= s.start_s && t0_s <= s.start_s + duration_s_;
  }

 private:
  void parametersChanged() override {
    stage_index_ = static_cast<int>(value(0)) - 1;
    delta_CD_ = value(1);
    duration_s_ = value(2);
  }
  int stage_index_ = 1;
  double delta_CD_ = 0.0, duration_s_ = 0.0;
};
}  // namespace

std::unique_ptr<Effect> makeEffect_stage_drag_spike() { return std::make_unique<StageDragSpike>(); }
}  // namespace pds::dynamics
