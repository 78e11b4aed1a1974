// A simulated drop written as a drop record (spec drop-record.md), so simulated and recorded
// drops are interchangeable in every later tool; plus the parafoil states a record cannot hold.
#pragma once

#include <filesystem>
#include <string>

#include "pds_dynamics/simulator.hpp"
#include "pds_replay/drop_record.hpp"

namespace pds::analysis {

// The record's metadata as the scenario states it.
replay::DropRecordMeta metaFromScenario(const dynamics::Scenario& scenario);

// What the vehicle's sensors would have recorded: INS velocity, attitude, accelerometer, rates,
// air-data wind (after any sensor effect) and density, one row per sample.
replay::DropRecord recordFromSimulation(const dynamics::Scenario& scenario, const dynamics::SimulationResult& result);
// The same into `out`, reusing the storage of its columns.
void recordFromSimulation(const dynamics::Scenario& scenario, const dynamics::SimulationResult& result,
                          replay::DropRecord& out);

// DIR/STEM_parafoil.csv: time, stage, area, parafoil alpha/beta, attitude, airspeed, q, C_L, C_D,
// C_M, Cm_conf, relative yaw/pitch, line force. Written atomically.
void writeParafoilStates(const dynamics::SimulationResult& result, const std::filesystem::path& path);

}  // namespace pds::analysis
