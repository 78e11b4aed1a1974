// wind_estimate_error (a measurement effect, not physics): at high angle of attack the flush air
// data system's inlets do not face the wind, and its wind estimate is off by a bias (the study,
// "Identifying Flight Data and PDS Analysis Problems"). The default threshold, 70 deg of vehicle
// alpha, is the first stage's attitude (about 90 deg) rather than the 30 deg above which the
// reduction stops trusting the estimate. When the drop replays a record, the vehicle alpha that
// switches the bias is the flight's (FlightInputs: reduced against the steady wind the model flies),
// not the model's: the error belongs to the sensor that flew, and a model wrong in form leaves the
// first stage's attitude at another time (doc/foreign_bench.md: 0.6 s earlier on the foreign bench).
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
  void bindFlightInputs(std::shared_ptr<const FlightInputs> inputs) override { flight_ = std::move(inputs); }
  void modifySensedWind(const EffectContext& ctx, Eigen::Vector3d& wind) const override {
    const bool from_flight = flight_ && !flight_->vehicle_alpha_rad.empty();
    const double alpha_rad = from_flight ? flight_->vehicle_alpha_rad.at(ctx.t_s) : ctx.vehicle_alpha_rad;
    if (alpha_rad > threshold_rad_) {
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
  std::shared_ptr<const FlightInputs> flight_;
};
}  // namespace

std::unique_ptr<Effect> makeEffect_wind_estimate_error() { return std::make_unique<WindEstimateError>(); }
}  // namespace pds::dynamics
