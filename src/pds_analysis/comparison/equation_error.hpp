// The equation-error view of a flight (Jategaonkar 2006, Flight Vehicle System Identification,
// ch. 6 "Equation error methods"; the study's own loop: C_L and C_D from F = Ma against the table
// at the flight's alpha). The model is not integrated: it is evaluated along the measured flight,
// so a model whose trim differs from the flight's cannot flip to the other trim and swamp the
// residual. Each sample predicts what the study's reduction would report as C_L and C_D:
//   C_L,red = C_L S/S' - m_x V dgamma/dt / (q S')
//   C_D,red = C_D S/S' + (CdS_v - CdS_v,meta)/S' + (m_x dV/dt + dm_a/dt V) / (q S')
// (the reduction's M is vehicle and parafoil without air; m_x = enclosed + added air moving with
// the canopy, the model's pds_model.cpp), with S the area after effects, S' the record's schedule,
// then passes the predicted forces through the reduction's own smoothing. Residuals are force
// errors over the weight: (C_flight - C_pred) q S' / (M g) / kEquationErrorScale.
// Sensor effects (a wrong recorded wind) change the flight's own reduction instead: the record's
// wind is corrected by the effect's bias and reduced again.
#pragma once

#include <vector>

#include "pds_analysis/comparison/comparison.hpp"

namespace pds::analysis {

inline constexpr double kEquationErrorScale = 0.01;  // 1 % of the weight

struct EquationErrorFlight {
  std::string name;
  replay::DropRecord record;
  dynamics::Scenario scenario;  // the record's scenario (clock and schedule in record time, as the simulator's)
  CompareOptions compare;
  double release_time_s = 0.0;  // deployment start, in record time
  double weight_n = 0.0;  // M g of the reduction
  // The flight's reduction and the samples that enter (S' >= compare.coefficient_min_area_m2 and
  // C_L, C_D, alpha finite), in time order.
  replay::FlightReduction reduction;
  std::vector<std::size_t> used;
  std::vector<double> t_rel_s;  // of every record sample
  double noise_cost = 0.0;      // the cost between the flight and its smoothed self
  std::size_t stage_count = 0;
  std::vector<double> pitch_rate_radps;  // d(true parafoil pitch)/dt, for effects that read it
};

EquationErrorFlight prepareEquationErrorFlight(const replay::DropRecord& record, const dynamics::Scenario& scenario,
                                               const CompareOptions& o);

// What the reduction of this flight would report with `table` and `effects` (the scenario's own
// effects are not added: pass them in `effects`). Entries 2i (lift) and 2i+1 (drag) for used sample i.
struct EquationErrorPrediction {
  std::vector<double> CL, CD;      // predicted, per used sample
  std::vector<double> CL_flight, CD_flight;
  std::vector<double> q_area_n;    // q S' per used sample (of the flight's reduction, possibly re-reduced)
  std::vector<double> alpha_rad;   // the flight's parafoil alpha
};

EquationErrorPrediction predictEquationError(const EquationErrorFlight& f, const aero::AeroTable& table,
                                             const dynamics::EffectList& effects);

// Residuals (size 2 x used); returns false when a prediction is not finite.
bool equationErrorResiduals(const EquationErrorFlight& f, const aero::AeroTable& table,
                            const dynamics::EffectList& effects, std::vector<double>& r);

}  // namespace pds::analysis
