#include "pds_replay/replay_samples_ros.hpp"

#include <cmath>

#include "pds_common/input_error.hpp"
#include "pds_ros/conversions_ros.hpp"

namespace pds::rosio {

namespace {
replay::FlightReduction reduce(const replay::DropRecord& r) {
  replay::FlightReductionOptions o;
  o.total_mass_kg = replay::vehicleAndParafoilMass_kg(r.meta);
  try {
    return replay::reduceFlight(r, o);
  } catch (const std::invalid_argument& e) {
    throw InputError(r.yaml_path.string(), "", std::string("cannot reduce the record: ") + e.what());
  }
}

std::vector<Eigen::Vector2d> integratePosition(const replay::DropRecord& r) {
  std::vector<Eigen::Vector2d> p(r.size(), Eigen::Vector2d::Zero());
  for (std::size_t i = 1; i < r.size(); ++i) {
    const Eigen::Vector2d v0(r.vel_n_mps[i - 1], r.vel_e_mps[i - 1]), v1(r.vel_n_mps[i], r.vel_e_mps[i]);
    const Eigen::Vector2d step = 0.5 * (v0 + v1) * (r.time_s[i] - r.time_s[i - 1]);
    p[i] = p[i - 1] + (step.allFinite() ? step : Eigen::Vector2d::Zero());  // a missing velocity holds the position
  }
  return p;
}
}  // namespace

ReplaySamples::ReplaySamples(replay::DropRecord record, std::string world_frame, const std::string& frame_prefix)
    : record_(std::move(record)),
      reduction_(reduce(record_)),
      pos_ne_m_(integratePosition(record_)),
      world_frame_(std::move(world_frame)),
      vehicle_frame_(frame_prefix + "vehicle") {}

pds::PdsState ReplaySamples::state(std::size_t i) const { return stateFromRecord(record_, reduction_, i, pos_ne_m_[i]); }

pds::FlightDerived ReplaySamples::derived(std::size_t i) const { return toDerivedMsg(reduction_, i); }

nav_msgs::Odometry ReplaySamples::odometry(std::size_t i) const {
  const pds::PdsState s = state(i);
  return toOdometry(s.t_s, world_frame_, vehicle_frame_, fromVector3(s.vehicle_pos_ned_m),
                    fromVector3(s.vehicle_vel_ned_mps), snapshotFromMsg(s).R_nv, fromVector3(s.vehicle_rates_frd_radps));
}

std::optional<geometry_msgs::TransformStamped> ReplaySamples::vehicleFrame(std::size_t i) const {
  const pds::PdsState s = state(i);
  const dynamics::ModelSnapshot snap = snapshotFromMsg(s);
  if (!snap.vehicle_pos_ned.allFinite() || !snap.R_nv.allFinite()) return std::nullopt;
  return bodyFrame(s.t_s, world_frame_, vehicle_frame_, snap.vehicle_pos_ned, snap.R_nv);
}

}  // namespace pds::rosio
