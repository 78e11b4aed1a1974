// The summary a simulated drop prints and writes: table trims, settled trim, stage times.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "pds_aero/confluence_moment.hpp"
#include "pds_dynamics/simulator.hpp"

namespace pds::analysis {

aero::CanopyGeometry canopyGeometry(const dynamics::Scenario& scenario);
std::vector<aero::Trim> tableTrims(const dynamics::Scenario& scenario);

// No wall time in it (pds_sim prints that): the same scenario gives the same bytes.
nlohmann::json summaryJson(const dynamics::Scenario& scenario, const dynamics::SimulationResult& result);
// Human-readable lines: trims of the table, stage times, settled trim.
std::string summaryText(const dynamics::Scenario& scenario, const dynamics::SimulationResult& result);

}  // namespace pds::analysis
