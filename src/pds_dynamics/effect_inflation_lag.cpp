// inflation_lag: the canopy's area follows the linear S' ramp with a first-order lag (air has to
// flow in before the cells open). Exact response of tau dy/dt = u - y to the piecewise-linear
// ramp: each slope change r at t_k adds r [x - tau (1 - exp(-x / tau))], x = t - t_k.
#include <cmath>

#include "pds_dynamics/effect.hpp"

namespace pds::dynamics {
namespace {
class InflationLag final : public Effect {
 public:
  InflationLag() {
    declare({"tau_s", 1.0, 0.02, 6.0, "s"});
    parametersChanged();
  }
  std::string id() const override { return "inflation_lag"; }
  std::string description() const override { return "the inflated area lags the linear S' ramp with time constant tau_s"; }
  std::unique_ptr<Effect> clone() const override { return std::make_unique<InflationLag>(*this); }
  void modifyArea(double t_s, const staging::StageSchedule& realised, double& area_m2, double& rate_m2ps) const override {
    double y = realised.initial_area_m2, dy = 0.0;
    double prev = realised.initial_area_m2;
    for (const staging::Stage& s : realised.stages) {
      const double jump = s.area_m2 - prev;
      prev = s.area_m2;
      if (s.inflate_s <= 0.0) {  // a step: first-order step response
        const double x = t_s - s.start_s;
        if (x > 0.0) {
          const double e = std::exp(-x / tau_);
          y += jump * (1.0 - e);
          dy += jump * e / tau_;
        }
        continue;
      }
      const double r = jump / s.inflate_s;
      for (const auto& [t_k, slope] : {std::pair{s.start_s, r}, std::pair{s.start_s + s.inflate_s, -r}}) {
        const double x = t_s - t_k;
        if (x <= 0.0) continue;
        const double e = std::exp(-x / tau_);
        y += slope * (x - tau_ * (1.0 - e));
        dy += slope * (1.0 - e);
      }
    }
    area_m2 = y;
    rate_m2ps = dy;
  }

 private:
  void parametersChanged() override { tau_ = value(0); }
  double tau_ = 1.0;
};
}  // namespace

std::unique_ptr<Effect> makeEffect_inflation_lag() { return std::make_unique<InflationLag>(); }
}  // namespace pds::dynamics
