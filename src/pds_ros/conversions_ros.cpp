#include "pds_ros/conversions_ros.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "pds_common/angles.hpp"
#include "pds_common/input_error.hpp"

namespace pds::rosio {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// The degree constants are pds_common/angles.hpp's, as the batch writer's (simulated_record.cpp): conversions agree bit for bit.

// NED -> ENU swaps x and y and negates z; FRD -> FLU negates y and z.
const Eigen::Matrix3d& nedToEnu() {
  static const Eigen::Matrix3d T = (Eigen::Matrix3d() << 0, 1, 0, 1, 0, 0, 0, 0, -1).finished();
  return T;
}
const Eigen::Matrix3d& frdToFlu() {
  static const Eigen::Matrix3d F = Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
  return F;
}

const Eigen::Vector3d kNaN3(kNaN, kNaN, kNaN);

void toArray(const Eigen::Matrix3d& R, boost::array<double, 9>& out) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out[static_cast<std::size_t>(3 * r + c)] = R(r, c);
}
Eigen::Matrix3d fromArray(const boost::array<double, 9>& a) {
  Eigen::Matrix3d R;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R(r, c) = a[static_cast<std::size_t>(3 * r + c)];
  return R;
}

double at(const replay::Column& c, std::size_t i) { return c.empty() ? kNaN : c[i]; }

void dropIfAllNaN(replay::Column& c) {
  for (const double v : c)
    if (!std::isnan(v)) return;
  c.clear();
}

aero::PiecewiseLinearTable coefficientFromMsg(const std::string& name, const std::vector<double>& alpha_rad,
                                              const std::vector<double>& values, const std::string& source) {
  try {
    return aero::PiecewiseLinearTable(name, alpha_rad, values);
  } catch (const std::invalid_argument& e) {
    throw InputError(source, "field " + name + " / " + name + "_alpha_rad", e.what());
  }
}
}  // namespace

Eigen::Vector3d enuFromNed(const Eigen::Vector3d& v) { return {v.y(), v.x(), -v.z()}; }
Eigen::Vector3d nedFromEnu(const Eigen::Vector3d& v) { return {v.y(), v.x(), -v.z()}; }
Eigen::Vector3d fluFromFrd(const Eigen::Vector3d& v) { return {v.x(), -v.y(), -v.z()}; }
Eigen::Matrix3d enuFluFromNedFrd(const Eigen::Matrix3d& R) { return nedToEnu() * R * frdToFlu(); }
Eigen::Matrix3d fluFromFrdRelative(const Eigen::Matrix3d& R) { return frdToFlu() * R * frdToFlu(); }

geometry_msgs::Vector3 toVector3(const Eigen::Vector3d& v) {
  geometry_msgs::Vector3 m;
  m.x = v.x();
  m.y = v.y();
  m.z = v.z();
  return m;
}
Eigen::Vector3d fromVector3(const geometry_msgs::Vector3& v) { return {v.x, v.y, v.z}; }

geometry_msgs::Quaternion toQuaternion(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  geometry_msgs::Quaternion m;
  m.w = q.w();
  m.x = q.x();
  m.y = q.y();
  m.z = q.z();
  return m;
}

ros::Time stampOf(double t_s) {
  if (!std::isfinite(t_s) || t_s < 0.0)
    throw std::invalid_argument("sim time " + std::to_string(t_s) + " s cannot be a ROS stamp (expected >= 0)");
  return ros::Time(t_s);
}

// ---- State ----

pds::PdsState toMsg(const dynamics::ModelSnapshot& s) {
  pds::PdsState m;
  m.header.stamp = stampOf(s.t_s);
  m.header.frame_id = "ned";
  m.t_s = s.t_s;
  m.stage = s.stage;
  m.area_m2 = s.area_m2;
  m.rho_kgpm3 = s.rho_kgpm3;
  m.parafoil_mass_kg = s.parafoil_mass_kg;
  m.added_mass_kg = s.added_mass_kg;
  toArray(s.R_np, m.parafoil_R_ned_from_frd);
  m.parafoil_euler_rad = toVector3(dynamics::eulerZyxFromRotation(s.R_np));
  m.canopy_pos_ned_m = toVector3(s.canopy_pos_ned);
  m.canopy_vel_ned_mps = toVector3(s.canopy_vel_ned);
  m.parafoil_rates_frd_radps = toVector3(s.omega_p_radps);
  m.parafoil_inertia_frd_kgm2 = toVector3(s.parafoil_inertia_kgm2);
  m.alpha_rad = s.alpha_rad;
  m.beta_rad = s.beta_rad;
  m.airspeed_mps = s.airspeed_mps;
  m.q_pa = s.q_pa;
  m.CL = s.coeffs.CL;
  m.CD = s.coeffs.CD;
  m.CM = s.coeffs.CM;
  m.cm_conf = s.cm_conf;
  m.aero_out_of_range = s.aero_out_of_range;
  m.confluence_pos_ned_m = toVector3(s.confluence_pos_ned);
  m.confluence_vel_ned_mps = toVector3(s.confluence_vel_ned);
  toArray(s.R_nv, m.vehicle_R_ned_from_frd);
  m.vehicle_euler_rad = toVector3(dynamics::eulerZyxFromRotation(s.R_nv));
  m.vehicle_pos_ned_m = toVector3(s.vehicle_pos_ned);
  m.vehicle_vel_ned_mps = toVector3(s.vehicle_vel_ned);
  m.vehicle_acc_ned_mps2 = toVector3(s.vehicle_acc_ned);
  m.vehicle_specific_force_frd_mps2 = toVector3(s.vehicle_specific_force_body);
  m.vehicle_rates_frd_radps = toVector3(s.vehicle_rates_body_radps);
  m.vehicle_alpha_rad = s.vehicle_alpha_rad;
  m.vehicle_drag_area_m2 = s.vehicle_drag_area_m2;
  m.rel_yaw_rad = s.rel_yaw_rad;
  m.rel_pitch_rad = s.rel_pitch_rad;
  m.wind_ned_mps = toVector3(s.wind_ned_mps);
  m.sensed_wind_ned_mps = toVector3(s.sensed_wind_ned_mps);
  m.line_force_ned_n = toVector3(s.line_force_ned);
  return m;
}

dynamics::ModelSnapshot snapshotFromMsg(const pds::PdsState& m) {
  dynamics::ModelSnapshot s;
  s.t_s = m.t_s;
  s.stage = m.stage;
  s.area_m2 = m.area_m2;
  s.rho_kgpm3 = m.rho_kgpm3;
  s.parafoil_mass_kg = m.parafoil_mass_kg;
  s.added_mass_kg = m.added_mass_kg;
  s.R_np = fromArray(m.parafoil_R_ned_from_frd);
  s.canopy_pos_ned = fromVector3(m.canopy_pos_ned_m);
  s.canopy_vel_ned = fromVector3(m.canopy_vel_ned_mps);
  s.omega_p_radps = fromVector3(m.parafoil_rates_frd_radps);
  s.parafoil_inertia_kgm2 = fromVector3(m.parafoil_inertia_frd_kgm2);
  s.alpha_rad = m.alpha_rad;
  s.beta_rad = m.beta_rad;
  s.airspeed_mps = m.airspeed_mps;
  s.q_pa = m.q_pa;
  s.coeffs = {m.CL, m.CD, m.CM};
  s.cm_conf = m.cm_conf;
  s.aero_out_of_range = m.aero_out_of_range;
  s.confluence_pos_ned = fromVector3(m.confluence_pos_ned_m);
  s.confluence_vel_ned = fromVector3(m.confluence_vel_ned_mps);
  s.R_nv = fromArray(m.vehicle_R_ned_from_frd);
  s.vehicle_pos_ned = fromVector3(m.vehicle_pos_ned_m);
  s.vehicle_vel_ned = fromVector3(m.vehicle_vel_ned_mps);
  s.vehicle_acc_ned = fromVector3(m.vehicle_acc_ned_mps2);
  s.vehicle_specific_force_body = fromVector3(m.vehicle_specific_force_frd_mps2);
  s.vehicle_rates_body_radps = fromVector3(m.vehicle_rates_frd_radps);
  s.vehicle_alpha_rad = m.vehicle_alpha_rad;
  s.vehicle_drag_area_m2 = m.vehicle_drag_area_m2;
  s.rel_yaw_rad = m.rel_yaw_rad;
  s.rel_pitch_rad = m.rel_pitch_rad;
  s.wind_ned_mps = fromVector3(m.wind_ned_mps);
  s.sensed_wind_ned_mps = fromVector3(m.sensed_wind_ned_mps);
  s.line_force_ned = fromVector3(m.line_force_ned_n);
  return s;
}

nav_msgs::Odometry toOdometry(double t_s, const std::string& world_frame, const std::string& child_frame,
                              const Eigen::Vector3d& pos_ned, const Eigen::Vector3d& vel_ned,
                              const Eigen::Matrix3d& R_ned_frd, const Eigen::Vector3d& rates_frd_radps) {
  nav_msgs::Odometry o;
  o.header.stamp = stampOf(t_s);
  o.header.frame_id = world_frame;
  o.child_frame_id = child_frame;
  const Eigen::Vector3d p = enuFromNed(pos_ned);
  o.pose.pose.position.x = p.x();
  o.pose.pose.position.y = p.y();
  o.pose.pose.position.z = p.z();
  o.pose.pose.orientation = toQuaternion(enuFluFromNedFrd(R_ned_frd));
  o.twist.twist.linear = toVector3(fluFromFrd(R_ned_frd.transpose() * vel_ned));
  o.twist.twist.angular = toVector3(fluFromFrd(rates_frd_radps));
  return o;
}

sensor_msgs::Imu toImu(double t_s, const std::string& body_frame, const Eigen::Matrix3d& R_ned_frd,
                       const Eigen::Vector3d& rates_frd_radps, const Eigen::Vector3d& specific_force_frd_mps2) {
  sensor_msgs::Imu m;
  m.header.stamp = stampOf(t_s);
  m.header.frame_id = body_frame;
  m.orientation = toQuaternion(enuFluFromNedFrd(R_ned_frd));
  m.angular_velocity = toVector3(fluFromFrd(rates_frd_radps));
  m.linear_acceleration = toVector3(fluFromFrd(specific_force_frd_mps2));
  return m;
}

// ---- tf frames ----

namespace {
geometry_msgs::TransformStamped transform(double t_s, const std::string& parent, const std::string& child,
                                          const Eigen::Vector3d& t, const Eigen::Matrix3d& R) {
  geometry_msgs::TransformStamped m;
  m.header.stamp = stampOf(t_s);
  m.header.frame_id = parent;
  m.child_frame_id = child;
  m.transform.translation = toVector3(t);
  m.transform.rotation = toQuaternion(R);
  return m;
}
// The model's line frame is the parafoil body pitched up by the rigging angle (pds_model.cpp R_pl).
Eigen::Matrix3d lineFromParafoil(const dynamics::Scenario& sc) { return dynamics::rotY(sc.parafoil.rigging_angle_rad); }
// The vehicle body is the hang frame pitched by the hanging angle (pds_model.cpp R_hv).
Eigen::Matrix3d hangFromVehicle(const dynamics::Scenario& sc) { return dynamics::rotY(sc.vehicle.hanging_angle_rad); }

// The canopy's frame up the lines, line_length_m plus the stretch of elastic lines.
geometry_msgs::TransformStamped linesToParafoil(const dynamics::Scenario& sc, const FrameNames& f, double t_s,
                                                double stretch_m) {
  return transform(t_s, f.lines, f.parafoil, fluFromFrd({0.0, 0.0, -(sc.parafoil.line_length_m + stretch_m)}),
                   fluFromFrdRelative(lineFromParafoil(sc).transpose()));
}
}  // namespace

FrameNames frameNames(const std::string& world_frame, const std::string& prefix) {
  return {world_frame,          prefix + "confluence", prefix + "lines",
          prefix + "parafoil", prefix + "hang",       prefix + "vehicle"};
}

std::vector<geometry_msgs::TransformStamped> staticFrames(const dynamics::Scenario& sc, const FrameNames& f,
                                                          double t_s) {
  // The vehicle CG sits confluence_to_cg_m below the hang point; the canopy line_length_m up the lines
  // unless they stretch (then movingFrames has it).
  std::vector<geometry_msgs::TransformStamped> out;
  if (!sc.lines.elastic()) out.push_back(linesToParafoil(sc, f, t_s, 0.0));
  out.push_back(transform(t_s, f.hang, f.vehicle, fluFromFrd({0.0, 0.0, sc.vehicle.confluence_to_cg_m}),
                          fluFromFrdRelative(hangFromVehicle(sc))));
  return out;
}

std::vector<geometry_msgs::TransformStamped> movingFrames(const dynamics::ModelSnapshot& s,
                                                          const dynamics::Scenario& sc, const FrameNames& f) {
  const Eigen::Matrix3d R_ned_lines = s.R_np * lineFromParafoil(sc);
  const Eigen::Matrix3d R_lines_hang = dynamics::linesFromHang(s.rel_yaw_rad, s.rel_pitch_rad, s.rel_roll_rad);
  std::vector<geometry_msgs::TransformStamped> out{
      transform(s.t_s, f.world, f.confluence, enuFromNed(s.confluence_pos_ned), Eigen::Matrix3d::Identity()),
      transform(s.t_s, f.confluence, f.lines, Eigen::Vector3d::Zero(), enuFluFromNedFrd(R_ned_lines)),
      transform(s.t_s, f.lines, f.hang, Eigen::Vector3d::Zero(), fluFromFrdRelative(R_lines_hang))};
  if (sc.lines.elastic()) out.push_back(linesToParafoil(sc, f, s.t_s, s.line_stretch_m));
  return out;
}

geometry_msgs::TransformStamped bodyFrame(double t_s, const std::string& world_frame, const std::string& child_frame,
                                          const Eigen::Vector3d& pos_ned, const Eigen::Matrix3d& R_ned_frd) {
  return transform(t_s, world_frame, child_frame, enuFromNed(pos_ned), enuFluFromNedFrd(R_ned_frd));
}

// ---- Staging ----

pds::Stage toMsg(const staging::Stage& s) {
  pds::Stage m;
  m.start_s = s.start_s;
  m.area_m2 = s.area_m2;
  m.inflate_s = s.inflate_s;
  return m;
}

staging::Stage stageFromMsg(const pds::Stage& m) { return {m.start_s, m.area_m2, m.inflate_s}; }

const char* triggerName(const staging::StageSchedule& planned, int stage_index) {
  const auto k = static_cast<std::size_t>(stage_index);
  if (planned.triggers.empty() || k >= planned.triggers.size() ||
      planned.triggers[k].kind == staging::TriggerKind::kTime)
    return "time";
  return "dynamic_pressure_below";
}

pds::StageEvent toMsg(const staging::StageEvent& e, const staging::StageSchedule& planned) {
  pds::StageEvent m;
  m.header.stamp = stampOf(e.fired_s);
  m.stage_index = e.stage_index;
  m.fired_s = e.fired_s;
  const auto k = static_cast<std::size_t>(e.stage_index);
  if (k < planned.stages.size()) {
    m.area_m2 = planned.stages[k].area_m2;
    m.inflate_s = planned.stages[k].inflate_s;
  }
  m.trigger = triggerName(planned, e.stage_index);
  return m;
}

pds::StagingStatus toStatusMsg(const staging::StagingSequencer& sq, std::uint64_t seq, double t_s,
                               const std::vector<staging::StageEvent>& fired) {
  pds::StagingStatus m;
  m.header.stamp = stampOf(t_s);
  m.seq = seq;
  m.t_s = t_s;
  for (const auto& e : fired) m.fired.push_back(toMsg(e, sq.planned()));
  const auto next = sq.nextTimedStart();
  m.has_next_timed_start = next.has_value();
  m.next_timed_start_s = next.value_or(0.0);
  m.current_stage = sq.currentStage();
  m.area_m2 = sq.areaAt(t_s);
  m.state = staging::sequencerStateName(sq.state());
  m.initial_area_m2 = sq.realised().initial_area_m2;
  for (const auto& s : sq.realised().stages) m.realised.push_back(toMsg(s));
  m.planned_stages = static_cast<int>(sq.planned().stages.size());
  return m;
}

staging::StageSchedule realisedFromMsg(const pds::StagingStatus& m) {
  staging::StageSchedule s;
  s.initial_area_m2 = m.initial_area_m2;
  for (const auto& st : m.realised) s.stages.push_back(stageFromMsg(st));
  return s;
}

std::vector<staging::StageEvent> firedFromMsg(const pds::StagingStatus& m) {
  std::vector<staging::StageEvent> out;
  for (const auto& e : m.fired) out.push_back({e.stage_index, e.fired_s});
  return out;
}

// ---- Aero ----

pds::AeroTable toMsg(const aero::AeroTable& table, const aero::CanopyGeometry& g,
                     const std::vector<dynamics::EffectSpec>& effects, const std::string& source,
                     std::uint32_t revision) {
  using aero::Coefficient;
  pds::AeroTable m;
  m.revision = revision;
  m.name = table.name();
  m.source = source;
  m.out_of_range = table.policy() == aero::OutOfRangePolicy::kError ? "error" : "hold";
  m.CL_alpha_rad = table.table(Coefficient::kCL).alphaRad();
  m.CL = table.table(Coefficient::kCL).values();
  m.CD_alpha_rad = table.table(Coefficient::kCD).alphaRad();
  m.CD = table.table(Coefficient::kCD).values();
  m.CM_alpha_rad = table.table(Coefficient::kCM).alphaRad();
  m.CM = table.table(Coefficient::kCM).values();
  m.line_length_m = g.line_length_m;
  m.chord_m = g.chord_m;
  m.rigging_angle_rad = g.rigging_angle_rad;
  for (const auto& e : effects) {
    pds::EffectSpec em;
    em.id = e.id;
    for (const auto& [name, value] : e.params) {
      em.param_names.push_back(name);
      em.param_values.push_back(value);
    }
    m.effects.push_back(em);
  }
  return m;
}

aero::AeroTable tableFromMsg(const pds::AeroTable& m, const std::string& source) {
  aero::OutOfRangePolicy policy = aero::OutOfRangePolicy::kHold;
  if (m.out_of_range == "error")
    policy = aero::OutOfRangePolicy::kError;
  else if (m.out_of_range != "hold")
    throw InputError(source, "field out_of_range", "expected 'hold' or 'error', got '" + m.out_of_range + "'");
  return aero::AeroTable(m.name, coefficientFromMsg("CL", m.CL_alpha_rad, m.CL, source),
                         coefficientFromMsg("CD", m.CD_alpha_rad, m.CD, source),
                         coefficientFromMsg("CM", m.CM_alpha_rad, m.CM, source), policy);
}

aero::CanopyGeometry geometryFromMsg(const pds::AeroTable& m) {
  return {m.line_length_m, m.chord_m, m.rigging_angle_rad};
}

std::vector<dynamics::EffectSpec> effectsFromMsg(const pds::AeroTable& m) {
  std::vector<dynamics::EffectSpec> out;
  for (const auto& em : m.effects) {
    dynamics::EffectSpec e;
    e.id = em.id;
    for (std::size_t i = 0; i < em.param_names.size() && i < em.param_values.size(); ++i)
      e.params.emplace_back(em.param_names[i], em.param_values[i]);
    out.push_back(std::move(e));
  }
  return out;
}

// ---- Drop records ----

pds::DropRecordMeta toMsg(const replay::DropRecordMeta& d) {
  pds::DropRecordMeta m;
  m.name = d.name;
  m.description = d.description;
  m.release_time_s = d.release_time_s;
  m.gravity_mps2 = d.gravity_mps2;
  m.vehicle_mass_kg = d.vehicle_mass_kg;
  for (std::size_t i = 0; i < 3; ++i) m.vehicle_inertia_kgm2[i] = d.vehicle_inertia_kgm2[i];
  m.vehicle_drag_area_m2 = d.vehicle_drag_area_m2;
  m.confluence_to_cg_m = d.confluence_to_cg_m;
  m.parafoil_mass_kg = d.parafoil_mass_kg;
  m.final_area_m2 = d.final_area_m2;
  m.span_m = d.span_m;
  m.chord_m = d.chord_m;
  m.line_length_m = d.line_length_m;
  m.rigging_angle_deg = d.rigging_angle_deg;
  m.hanging_angle_deg = d.hanging_angle_deg;
  for (const auto& s : d.stages) m.stages.push_back(toMsg(s));
  m.atmosphere_model = d.atmosphere_model;
  m.atmosphere_alt_m = d.atmosphere_table.alt_m;
  m.atmosphere_rho_kgpm3 = d.atmosphere_table.rho_kgpm3;
  return m;
}

replay::DropRecordMeta metaFromMsg(const pds::DropRecordMeta& m) {
  replay::DropRecordMeta d;
  d.name = m.name;
  d.description = m.description;
  d.release_time_s = m.release_time_s;
  d.gravity_mps2 = m.gravity_mps2;
  d.vehicle_mass_kg = m.vehicle_mass_kg;
  for (std::size_t i = 0; i < 3; ++i) d.vehicle_inertia_kgm2[i] = m.vehicle_inertia_kgm2[i];
  d.vehicle_drag_area_m2 = m.vehicle_drag_area_m2;
  d.confluence_to_cg_m = m.confluence_to_cg_m;
  d.parafoil_mass_kg = m.parafoil_mass_kg;
  d.final_area_m2 = m.final_area_m2;
  d.span_m = m.span_m;
  d.chord_m = m.chord_m;
  d.line_length_m = m.line_length_m;
  d.rigging_angle_deg = m.rigging_angle_deg;
  d.hanging_angle_deg = m.hanging_angle_deg;
  for (const auto& s : m.stages) d.stages.push_back(stageFromMsg(s));
  d.atmosphere_model = m.atmosphere_model;
  d.atmosphere_table.alt_m = m.atmosphere_alt_m;
  d.atmosphere_table.rho_kgpm3 = m.atmosphere_rho_kgpm3;
  return d;
}

pds::PdsState stateFromRecord(const replay::DropRecord& r, const replay::FlightReduction& red, std::size_t i,
                              const Eigen::Vector2d& pos_ne_m) {
  pds::PdsState m;
  const double t = r.time_s[i];
  m.header.stamp = stampOf(t);
  m.header.frame_id = "ned";
  m.t_s = t;
  m.stage = red.stage_index[i];
  m.area_m2 = red.area_m2[i];
  m.rho_kgpm3 = at(r.rho_kgpm3, i);  // the column only, so a record round-trips through a bag
  m.parafoil_mass_kg = kNaN;
  m.added_mass_kg = kNaN;
  m.parafoil_R_ned_from_frd.fill(kNaN);
  m.parafoil_euler_rad = toVector3({kNaN, red.true_parafoil_pitch_rad[i], kNaN});
  m.canopy_pos_ned_m = m.canopy_vel_ned_mps = m.parafoil_rates_frd_radps = m.parafoil_inertia_frd_kgm2 =
      toVector3(kNaN3);
  m.alpha_rad = red.alpha_parafoil_rad[i];
  m.beta_rad = kNaN;
  m.airspeed_mps = red.V_r_mps[i];
  m.q_pa = red.q_pa[i];
  m.CL = red.CL[i];
  m.CD = red.CD[i];
  m.CM = kNaN;
  m.cm_conf = kNaN;
  m.aero_out_of_range = false;
  m.confluence_pos_ned_m = m.confluence_vel_ned_mps = toVector3(kNaN3);
  const Eigen::Vector3d euler(r.roll_deg[i] * kDegToRad, r.pitch_deg[i] * kDegToRad, r.yaw_deg[i] * kDegToRad);
  toArray(dynamics::rotationFromEulerZyx(euler.x(), euler.y(), euler.z()), m.vehicle_R_ned_from_frd);
  m.vehicle_euler_rad = toVector3(euler);
  m.vehicle_pos_ned_m = toVector3({pos_ne_m.x(), pos_ne_m.y(), -r.alt_m[i]});
  m.vehicle_vel_ned_mps = toVector3({r.vel_n_mps[i], r.vel_e_mps[i], r.vel_d_mps[i]});
  m.vehicle_acc_ned_mps2 = toVector3(kNaN3);
  m.vehicle_specific_force_frd_mps2 = toVector3({at(r.ax_mps2, i), at(r.ay_mps2, i), at(r.az_mps2, i)});
  m.vehicle_rates_frd_radps =
      toVector3(Eigen::Vector3d(at(r.p_dps, i), at(r.q_dps, i), at(r.r_dps, i)) * kDegToRad);
  m.vehicle_alpha_rad = red.alpha_vehicle_rad[i];
  m.vehicle_drag_area_m2 = r.meta.vehicle_drag_area_m2;
  m.rel_yaw_rad = red.relative_yaw_rad[i];
  m.rel_pitch_rad = kNaN;
  m.wind_ned_mps = toVector3(kNaN3);
  m.sensed_wind_ned_mps = toVector3({at(r.wind_n_mps, i), at(r.wind_e_mps, i), kNaN});
  m.line_force_ned_n = toVector3(kNaN3);
  return m;
}

pds::FlightDerived toDerivedMsg(const replay::FlightReduction& f, std::size_t i) {
  pds::FlightDerived m;
  m.header.stamp = stampOf(f.time_s[i]);
  m.t_s = f.time_s[i];
  m.stage = f.stage_index[i];
  m.Vz_mps = f.Vz_mps[i];
  m.Vh_mps = f.wind_used[i] ? f.Vh_mps[i] : f.Vh_nowind_mps[i];
  m.gamma_rad = f.gamma_rad[i];
  m.gamma_smooth_rad = f.gamma_smooth_rad[i];
  m.V_r_mps = f.V_r_mps[i];
  m.V_r_smooth_mps = f.V_r_smooth_mps[i];
  m.rho_kgpm3 = f.rho_kgpm3[i];
  m.q_pa = f.q_pa[i];
  m.area_m2 = f.area_m2[i];
  m.CL = f.CL[i];
  m.CD = f.CD[i];
  m.CD_system = f.CD_system[i];
  m.vehicle_alpha_rad = f.alpha_vehicle_rad[i];
  m.parafoil_alpha_rad = f.alpha_parafoil_rad[i];
  m.true_parafoil_pitch_rad = f.true_parafoil_pitch_rad[i];
  m.relative_yaw_rad = f.relative_yaw_rad[i];
  m.wind_used = f.wind_used[i];
  m.wind_unreliable = f.wind_unreliable[i];
  return m;
}

replay::DropRecord recordFromStates(const std::vector<pds::PdsState>& states, const replay::DropRecordMeta& meta) {
  replay::DropRecord r;
  r.meta = meta;
  for (const pds::PdsState& s : states) {
    r.time_s.push_back(s.t_s);
    r.alt_m.push_back(-s.vehicle_pos_ned_m.z);
    r.vel_n_mps.push_back(s.vehicle_vel_ned_mps.x);
    r.vel_e_mps.push_back(s.vehicle_vel_ned_mps.y);
    r.vel_d_mps.push_back(s.vehicle_vel_ned_mps.z);
    r.roll_deg.push_back(s.vehicle_euler_rad.x * kRadToDeg);
    r.pitch_deg.push_back(s.vehicle_euler_rad.y * kRadToDeg);
    r.yaw_deg.push_back(s.vehicle_euler_rad.z * kRadToDeg);
    r.wind_n_mps.push_back(s.sensed_wind_ned_mps.x);
    r.wind_e_mps.push_back(s.sensed_wind_ned_mps.y);
    r.ax_mps2.push_back(s.vehicle_specific_force_frd_mps2.x);
    r.ay_mps2.push_back(s.vehicle_specific_force_frd_mps2.y);
    r.az_mps2.push_back(s.vehicle_specific_force_frd_mps2.z);
    r.p_dps.push_back(s.vehicle_rates_frd_radps.x * kRadToDeg);
    r.q_dps.push_back(s.vehicle_rates_frd_radps.y * kRadToDeg);
    r.r_dps.push_back(s.vehicle_rates_frd_radps.z * kRadToDeg);
    r.rho_kgpm3.push_back(s.rho_kgpm3);
  }
  for (replay::Column* c : {&r.wind_n_mps, &r.wind_e_mps, &r.ax_mps2, &r.ay_mps2, &r.az_mps2, &r.p_dps, &r.q_dps,
                            &r.r_dps, &r.rho_kgpm3})
    dropIfAllNaN(*c);
  return r;
}

}  // namespace pds::rosio
