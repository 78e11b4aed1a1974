// pitch_damping: aerodynamic pitch damping of the canopy beyond the base model's Cm_q:
// C_M += delta_Cm_q q c / (2 V) (the usual nondimensional rate derivative, Etkin, Dynamics of
// Atmospheric Flight, ch. 5).
#include <algorithm>

#include "pds_dynamics/effect.hpp"

namespace pds::dynamics {
namespace {
constexpr double kMinAirspeed_mps = 1.0;

class PitchDamping final : public Effect {
 public:
  PitchDamping() {
    declare({"delta_Cm_q", -2.0, -30.0, 5.0, "per rad"});
    parametersChanged();
  }
  std::string id() const override { return "pitch_damping"; }
  std::string description() const override { return "extra canopy pitch damping: C_M += delta_Cm_q q c / 2V"; }
  std::unique_ptr<Effect> clone() const override { return std::make_unique<PitchDamping>(*this); }
  void modifyCanopyAero(const EffectContext& ctx, aero::AeroCoefficients& c) const override {
    c.CM += delta_ * ctx.pitch_rate_radps * ctx.chord_m / (2.0 * std::max(ctx.airspeed_mps, kMinAirspeed_mps));
  }

 private:
  void parametersChanged() override { delta_ = value(0); }
  double delta_ = 0.0;
};
}  // namespace

std::unique_ptr<Effect> makeEffect_pitch_damping() { return std::make_unique<PitchDamping>(); }
}  // namespace pds::dynamics
