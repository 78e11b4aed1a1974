// wind_estimate_error (a measurement effect, not physics): at high angle of attack the flush air
// data system's inlets do not face the wind, and its wind estimate is off by a bias (the study,
// "Identifying Flight Data and PDS Analysis Problems"). The default threshold, 70 deg of vehicle
// alpha, is the first stage's attitude (about 90 deg) rather than the 30 deg above which the
// reduction stops trusting the estimate.
#include <cmath>

#include "pds_common/angles.hpp"
#include "pds_dynamics/effect.hpp"

namespace pds::dynamics {
namespace {

class WindEstimateError final : public Effect {
 public:
  WindEstimateError() {
    declare({"bias_n_mps", 3.0, -15.0, 15.0, "m/s"});
    declare({"bias_e_mps", 0.0, -15.0, 15.0, "m/s"});
    declare({"alpha_threshold_deg", 70.0, 10.0, 85.0, "deg vehicle alpha", false, 0.0, true, false});
    parametersChanged();
  }
  std::string id() const override { return "wind_estimate_error"; }
  std::string description() const override {
    return "the recorded wind estimate is off by (bias_n, bias_e) while the vehicle alpha exceeds the threshold";
  }
  std::unique_ptr<Effect> clone() const override { return std::make_unique<WindEstimateError>(*this); }
  void modifySensedWind(const EffectContext& ctx, Eigen::Vector3d& wind) const override {
    if (ctx.vehicle_alpha_rad > threshold_rad_) {
      wind.x() += bias_n_;
      wind.y() += bias_e_;
    }
  }

 private:
  void parametersChanged() override {
    bias_n_ = value(0);
    bias_e_ = value(1);
    threshold_rad_ = value(2) * kDegToRad;
  }
  double bias_n_ = 0.0, bias_e_ = 0.0, threshold_rad_ = 0.0;
};
}  // namespace

std::unique_ptr<Effect> makeEffect_wind_estimate_error() { return std::make_unique<WindEstimateError>(); }
}  // namespace pds::dynamics
