// yaw_vehicle_drag: a vehicle yawed relative to the parafoil shows the airflow a larger cross
// section, so its drag area grows (the study: "increased vehicle drag was inputted into PDS").
// The relative yaw comes from the flight (vehicle yaw less the heading of its velocity, beta = 0
// as the study assumes) when the drop replays a record, else from the model's own state.
#include <cmath>

#include "pds_dynamics/effect.hpp"

namespace pds::dynamics {
namespace {
class YawVehicleDrag final : public Effect {
 public:
  YawVehicleDrag() {
    declare({"gain", 1.0, 0.0, 6.0, "x CD*S at 90 deg"});
    parametersChanged();
  }
  std::string id() const override { return "yaw_vehicle_drag"; }
  std::string description() const override {
    return "vehicle drag area times (1 + gain sin^2(relative yaw)): a yawed vehicle shows a larger cross section";
  }
  std::unique_ptr<Effect> clone() const override { return std::make_unique<YawVehicleDrag>(*this); }
  void bindFlightInputs(std::shared_ptr<const FlightInputs> inputs) override { flight_ = std::move(inputs); }
  void modifyVehicleDragArea(const EffectContext& ctx, double& cda) const override {
    const double yaw = flight_ && !flight_->relative_yaw_rad.empty() ? flight_->relative_yaw_rad.at(ctx.t_s) : ctx.relative_yaw_rad;
    const double s = std::sin(yaw);
    cda *= 1.0 + gain_ * s * s;
  }

 private:
  void parametersChanged() override { gain_ = value(0); }
  double gain_ = 0.0;
  std::shared_ptr<const FlightInputs> flight_;
};
}  // namespace

std::unique_ptr<Effect> makeEffect_yaw_vehicle_drag() { return std::make_unique<YawVehicleDrag>(); }
}  // namespace pds::dynamics
