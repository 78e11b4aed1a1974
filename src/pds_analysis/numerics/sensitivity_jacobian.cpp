#include "pds_analysis/numerics/sensitivity_jacobian.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "pds_dynamics/simulator.hpp"

namespace pds::analysis {

namespace {
// Scale of a table value for CVODES's sensitivity tolerances: coefficients are O(0.1-1).
constexpr double kMinValueScale = 0.05;
}  // namespace

SensitivityResiduals sensitivityResiduals(const dynamics::Scenario& scenario, const FlightTarget& target,
                                          const CompareOptions& o, const std::vector<aero::TableEntry>& entries,
                                          const std::vector<double>& steps) {
  if (steps.size() != entries.size() || entries.empty())
    throw std::invalid_argument("sensitivityResiduals: one step per entry, at least one entry");
  std::vector<double> scales;
  for (const aero::TableEntry& e : entries) scales.push_back(std::max(kMinValueScale, std::abs(scenario.aero.value(e))));
  dynamics::Simulator sim(scenario, {}, nullptr, target.inputs);
  sim.enableTableSensitivities(entries, scales);
  const dynamics::SimulationResult nominal = sim.run();

  SensitivityResiduals out;
  ResidualWorkspace ws;
  WeightedResiduals w;
  modelResiduals(scenario, nominal, target, o, ws, w);
  out.r = w.r;
  out.rhs_evaluations = nominal.summary.rhs_evaluations;
  out.sensitivity_rhs_evaluations = nominal.summary.sensitivity_rhs_evaluations;
  const Eigen::Index m = static_cast<Eigen::Index>(out.r.size());
  out.J.resize(m, static_cast<Eigen::Index>(entries.size()));
  // One-sided: the output map is smooth and nearly linear over a step of `steps[j]` (these columns
  // agree with differences of re-run fits to 0.07-0.44 % in test_table_sensitivities).
  dynamics::SimulationResult moved;  // the nominal run's summary, each column's samples
  moved.summary = nominal.summary;
  for (std::size_t j = 0; j < entries.size(); ++j) {
    const double h = steps[j];
    sim.linearisedSamples(j, h, moved.samples);
    modelResiduals(scenario, moved, target, o, ws, w);
    const std::vector<double>& r_up = w.r;
    if (static_cast<Eigen::Index>(r_up.size()) != m)
      throw std::logic_error("sensitivityResiduals: the residual layout changed with the table");
    for (Eigen::Index i = 0; i < m; ++i) out.J(i, static_cast<Eigen::Index>(j)) = (r_up[i] - out.r[i]) / h;
  }
  return out;
}

}  // namespace pds::analysis
