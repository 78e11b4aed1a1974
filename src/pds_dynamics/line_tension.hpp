// The lines' tension from a model sample: the component of the confluence force on the vehicle
// along the line axis (confluence point -> canopy). Rigid lines (the default) can push, so this goes
// negative whenever the canopy pushes the vehicle: real lines would then be slack, and a peak line
// load must not count it as load. Elastic lines (scenario key lines) only pull: it is their spring's
// tension, never negative.
#pragma once

#include "pds_dynamics/pds_model.hpp"

namespace pds::dynamics {

inline double lineTension_n(const ModelSnapshot& s) {
  return s.line_force_ned.dot((s.canopy_pos_ned - s.confluence_pos_ned).normalized());
}

}  // namespace pds::dynamics
