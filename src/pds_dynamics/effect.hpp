// An effect: a named, parameterised change to the model (aero coefficients, forces, masses, the
// area schedule, or what the sensors report). Every hook defaults to "no change"; an effect
// overrides the hooks it needs. Hooks run inside the right-hand side: keep them cheap and pure.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "pds_aero/aero_table.hpp"
#include "pds_staging/stage_schedule.hpp"

namespace pds::dynamics {

// What an effect may look at when it acts.
struct EffectContext {
  double t_s = 0.0;
  int stage = -1;               // 0-based current stage, -1 before stage 1
  double stage_start_s = 0.0;   // when the current stage fired
  double alpha_rad = 0.0;       // parafoil alpha
  double vehicle_alpha_rad = 0.0;
  double relative_yaw_rad = 0.0;  // vehicle yaw relative to the parafoil
  double airspeed_mps = 0.0;
  double pitch_rate_radps = 0.0;  // parafoil body pitch rate
  double rho_kgpm3 = 0.0;
  double area_m2 = 0.0;
  double chord_m = 0.0;
};

struct EffectParameter {
  std::string name;
  double value;
  double lower;  // bounds the diagnosis fits within
  double upper;
  std::string unit;
};

class Effect {
 public:
  virtual ~Effect() = default;
  virtual std::string id() const = 0;
  virtual std::string description() const = 0;  // one line, physical
  virtual std::vector<EffectParameter> parameters() const = 0;
  virtual void setParameter(const std::string& name, double value) = 0;
  virtual std::unique_ptr<Effect> clone() const = 0;

  // The inflated area S' and its rate at t_s, given the realised schedule.
  virtual void modifyArea(double /*t_s*/, const staging::StageSchedule& /*realised*/, double& /*area_m2*/,
                          double& /*area_rate_m2ps*/) const {}
  virtual void modifyCanopyAero(const EffectContext& /*ctx*/, aero::AeroCoefficients& /*c*/) const {}
  virtual void modifyVehicleDragArea(const EffectContext& /*ctx*/, double& /*drag_area_m2*/) const {}
  // Air mass moving with the canopy beyond the enclosed air, and its rate of change.
  virtual void addedMass(const EffectContext& /*ctx*/, double /*area_rate_m2ps*/, double& /*mass_kg*/,
                         double& /*mass_rate_kgps*/) const {}
  // What the air data system reports as wind, given the true wind at the vehicle.
  virtual void modifySensedWind(const EffectContext& /*ctx*/, Eigen::Vector3d& /*wind_ned_mps*/) const {}
};

using EffectList = std::vector<std::shared_ptr<const Effect>>;

}  // namespace pds::dynamics
