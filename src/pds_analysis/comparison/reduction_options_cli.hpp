// The reduction's choices on the command line, the same flags in pds_compare, pds_fit and
// pds_diagnose: which pitch enters the parafoil alpha, what fills a gap in the wind columns.
#pragma once

#include <CLI/CLI.hpp>

#include "pds_analysis/comparison/comparison.hpp"

namespace pds::analysis {

// --parafoil-pitch {vehicle_pitch,true_parafoil_pitch,line_axis_pitch} and
// --wind-gaps {interpolate,ground_velocity}, each refused (exit 2) outside its names.
void addReductionOptions(CLI::App& app, CompareOptions& o);

}  // namespace pds::analysis
