// An effect: a named, parameterised change to the model (aero coefficients, forces, masses, the
// area schedule, or what the sensors report). Every hook defaults to "no change"; an effect
// overrides the hooks it needs. Hooks run inside the right-hand side: keep them cheap and pure.
// Adding one: see doc/diagnosis.md "Adding an effect" (one file effect_<id>.cpp + one line in
// effect_registry.cpp).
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
  double relative_yaw_rad = 0.0;  // vehicle yaw relative to the parafoil (the model's state)
  double airspeed_mps = 0.0;
  double pitch_rate_radps = 0.0;  // parafoil body pitch rate
  double rho_kgpm3 = 0.0;
  double area_m2 = 0.0;
  double chord_m = 0.0;
};

// Quantities reduced from a recorded flight that an effect may take as inputs: the study takes
// the vehicle's yaw relative to the parafoil from the vehicle data (beta = 0), and a sensor error
// depends on the state of the vehicle that flew, which the record tells better than a model that is
// wrong in form.
struct FlightInputs {
  // One reduced quantity's finite samples against the record's time_s.
  struct Series {
    std::vector<double> t_s, value;
    bool empty() const { return t_s.empty(); }
    // Linear interpolation, held at the ends.
    double at(double t_s) const;
  };
  Series relative_yaw_rad;
  Series vehicle_alpha_rad;  // against the steady wind the model flies, not the recorded wind
};

struct EffectParameter {
  std::string name;
  double value;
  double lower;  // bounds the diagnosis and the fit stay within
  double upper;
  std::string unit;
  bool discrete = false;  // an integer choice (e.g. which stage), enumerated rather than fitted
  double null_value = 0.0;  // the value at which the effect changes nothing (for significance)
  bool fixed = false;       // kept at its value by the diagnosis (a setting, not a fitted quantity)
  bool tests_presence = true;  // its distance from null_value says whether the effect is there
};

class Effect {
 public:
  virtual ~Effect() = default;
  virtual std::string id() const = 0;
  virtual std::string description() const = 0;  // one line, physical
  virtual std::unique_ptr<Effect> clone() const = 0;

  const std::vector<EffectParameter>& parameters() const { return params_; }
  // Throws std::invalid_argument naming the parameter when it is unknown or out of its bounds.
  void setParameter(const std::string& name, double value);
  double parameter(const std::string& name) const;
  // A flight's reduced quantities, for effects driven by them; default: ignored.
  virtual void bindFlightInputs(std::shared_ptr<const FlightInputs> /*inputs*/) {}

  // The inflated area S' and its rate at t_s, given the realised schedule.
  virtual void modifyArea(double /*t_s*/, const staging::StageSchedule& /*realised*/, double& /*area_m2*/,
                          double& /*area_rate_m2ps*/) const {}
  virtual void modifyCanopyAero(const EffectContext& /*ctx*/, aero::AeroCoefficients& /*c*/) const {}
  virtual void modifyVehicleDragArea(const EffectContext& /*ctx*/, double& /*drag_area_m2*/) const {}
  // Air mass moving with the canopy beyond the enclosed air, and its rate of change.
  virtual void addedMass(const EffectContext& /*ctx*/, double /*area_rate_m2ps*/, double& /*mass_kg*/,
                         double& /*mass_rate_kgps*/) const {}
  // A multiple of Lissaman and Brown's apparent-mass tensor (apparent_mass.hpp) the effect adds to
  // the canopy's (parafoil.apparent_mass_tensor on counts as 1); default none.
  virtual double apparentMassTensorScale() const { return 0.0; }
  // What the air data system reports as wind, given the true wind at the vehicle.
  virtual void modifySensedWind(const EffectContext& /*ctx*/, Eigen::Vector3d& /*wind_ned_mps*/) const {}
  // Times where the effect switches abruptly (the integrator is restarted there), given the
  // realised schedule; default none.
  virtual std::vector<double> switchTimes(const staging::StageSchedule& /*realised*/) const { return {}; }
  // False only when the effect changes nothing at all (not a force, not a sensor, not a switch
  // time) over the run [t0_s, t1_s] of a scenario with schedule `planned`: a run there is the run
  // without it, to the bit. Default true (it may act anywhere).
  virtual bool mayActWithin(const staging::StageSchedule& /*planned*/, double /*t0_s*/, double /*t1_s*/) const {
    return true;
  }

 protected:
  void declare(EffectParameter p) { params_.push_back(std::move(p)); }
  // Parameter values by declaration index, for the hooks (no lookup by name in the RHS).
  double value(std::size_t i) const { return params_[i].value; }
  // Called after any parameter changed, to refresh cached values.
  virtual void parametersChanged() {}

 private:
  std::vector<EffectParameter> params_;
};

using EffectList = std::vector<std::shared_ptr<const Effect>>;

}  // namespace pds::dynamics
