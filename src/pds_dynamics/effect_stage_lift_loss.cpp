// stage_lift_loss: during one stage the canopy has not yet formed its airfoil shape and lifts
// less (the study: "the lift of the parafoil for the first stage was hard coded in as a lower value").
#include "pds_dynamics/effect.hpp"

namespace pds::dynamics {
namespace {
class StageLiftLoss final : public Effect {
 public:
  StageLiftLoss() {
    declare({"stage", 1.0, 1.0, 9.0, "stage number", true});
    declare({"factor", 0.6, 0.1, 1.5, "x C_L", false, 1.0});
    parametersChanged();
  }
  std::string id() const override { return "stage_lift_loss"; }
  std::string description() const override { return "C_L scaled by `factor` during stage `stage` (unformed canopy)"; }
  std::unique_ptr<Effect> clone() const override { return std::make_unique<StageLiftLoss>(*this); }
  void modifyCanopyAero(const EffectContext& ctx, aero::AeroCoefficients& c) const override {
    if (ctx.stage == stage_index_) c.CL *= factor_;
  }
  bool mayActWithin(const staging::StageSchedule& planned, double t0_s, double t1_s) const override {
    if (!staging::allTimeTriggered(planned)) return true;
    if (stage_index_ < 0 || static_cast<std::size_t>(stage_index_) >= planned.stages.size()) return false;
    const staging::StageSpan s = staging::stageSpan(planned, static_cast<std::size_t>(stage_index_));
    return t1_s >= s.start_s && t0_s <= s.end_s;
  }

 private:
  void parametersChanged() override {
    stage_index_ = static_cast<int>(value(0)) - 1;
    factor_ = value(1);
  }
  int stage_index_ = 0;
  double factor_ = 1.0;
};
}  // namespace

std::unique_ptr<Effect> makeEffect_stage_lift_loss() { return std::make_unique<StageLiftLoss>(); }
}  // namespace pds::dynamics
