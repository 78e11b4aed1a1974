#include "pds_analysis/comparison/simulated_record.hpp"

#include <cmath>
#include <cstdio>

#include "pds_common/angles.hpp"
#include "pds_common/atomic_file.hpp"
#include "pds_dynamics/line_tension.hpp"

namespace pds::analysis {


replay::DropRecordMeta metaFromScenario(const dynamics::Scenario& sc) {
  replay::DropRecordMeta m;
  m.name = sc.name;
  m.description = "simulated by pds_sim from scenario " + sc.source;
  m.release_time_s = sc.release_time_s;
  m.gravity_mps2 = sc.gravity_mps2;
  m.vehicle_mass_kg = sc.vehicle.mass_kg;
  m.vehicle_inertia_kgm2 = {sc.vehicle.inertia_kgm2.x(), sc.vehicle.inertia_kgm2.y(), sc.vehicle.inertia_kgm2.z()};
  m.vehicle_drag_area_m2 = sc.vehicle.drag_area_m2;
  m.confluence_to_cg_m = sc.vehicle.confluence_to_cg_m;
  m.parafoil_mass_kg = sc.parafoil.structural_mass_kg;
  m.final_area_m2 = sc.parafoil.final_area_m2;
  m.span_m = sc.parafoil.span_m;
  m.chord_m = sc.parafoil.chord_m;
  m.line_length_m = sc.parafoil.line_length_m;
  m.rigging_angle_deg = sc.parafoil.rigging_angle_rad * kRadToDeg;
  m.hanging_angle_deg = sc.vehicle.hanging_angle_rad * kRadToDeg;
  m.stages = sc.schedule.stages;
  if (sc.atmosphere.model == dynamics::AtmosphereSpec::Model::kTable) {
    m.atmosphere_model = "table";
    m.atmosphere_table = {sc.atmosphere.alt_m, sc.atmosphere.rho_kgpm3};
  } else {
    m.atmosphere_model = "us1976";
  }
  return m;
}

replay::DropRecord recordFromSimulation(const dynamics::Scenario& sc, const dynamics::SimulationResult& result) {
  replay::DropRecord r;
  recordFromSimulation(sc, result, r);
  return r;
}

void recordFromSimulation(const dynamics::Scenario& sc, const dynamics::SimulationResult& result, replay::DropRecord& r) {
  r.meta = metaFromScenario(sc);
  // Stages as they actually fired (a condition trigger may have moved a start).
  for (const auto& e : result.summary.stage_events)
    if (static_cast<std::size_t>(e.stage_index) < r.meta.stages.size())
      r.meta.stages[static_cast<std::size_t>(e.stage_index)].start_s = e.fired_s;
  const std::size_t n = result.samples.size();
  for (replay::Column* c : {&r.time_s, &r.alt_m, &r.vel_n_mps, &r.vel_e_mps, &r.vel_d_mps, &r.roll_deg, &r.pitch_deg,
                            &r.yaw_deg, &r.wind_n_mps, &r.wind_e_mps, &r.ax_mps2, &r.ay_mps2, &r.az_mps2, &r.p_dps,
                            &r.q_dps, &r.r_dps, &r.rho_kgpm3}) {
    c->clear();
    c->reserve(n);
  }
  for (const dynamics::ModelSnapshot& s : result.samples) {
    const Eigen::Vector3d euler = dynamics::eulerZyxFromRotation(s.R_nv);
    r.time_s.push_back(s.t_s);
    r.alt_m.push_back(-s.vehicle_pos_ned.z());
    r.vel_n_mps.push_back(s.vehicle_vel_ned.x());
    r.vel_e_mps.push_back(s.vehicle_vel_ned.y());
    r.vel_d_mps.push_back(s.vehicle_vel_ned.z());
    r.roll_deg.push_back(euler.x() * kRadToDeg);
    r.pitch_deg.push_back(euler.y() * kRadToDeg);
    r.yaw_deg.push_back(euler.z() * kRadToDeg);
    r.wind_n_mps.push_back(s.sensed_wind_ned_mps.x());
    r.wind_e_mps.push_back(s.sensed_wind_ned_mps.y());
    r.ax_mps2.push_back(s.vehicle_specific_force_body.x());
    r.ay_mps2.push_back(s.vehicle_specific_force_body.y());
    r.az_mps2.push_back(s.vehicle_specific_force_body.z());
    r.p_dps.push_back(s.vehicle_rates_body_radps.x() * kRadToDeg);
    r.q_dps.push_back(s.vehicle_rates_body_radps.y() * kRadToDeg);
    r.r_dps.push_back(s.vehicle_rates_body_radps.z() * kRadToDeg);
    r.rho_kgpm3.push_back(s.rho_kgpm3);
  }
}

void writeParafoilStates(const dynamics::SimulationResult& result, const std::filesystem::path& path) {
  writeFileAtomically(path, [&](std::ostream& out) {
    out << "# parafoil states of a pds simulation (angles in deg, SI otherwise; stage is 1-based, 0 before stage 1)\n";
    out << "time_s,stage,area_m2,alpha_deg,beta_deg,roll_deg,pitch_deg,yaw_deg,airspeed_mps,q_pa,CL,CD,CM,"
           "Cm_conf,rel_yaw_deg,rel_pitch_deg,line_force_n,vehicle_alpha_deg,parafoil_mass_kg,line_tension_n,"
           "line_stretch_m,rel_roll_deg\n";
    char buf[512];
    for (const dynamics::ModelSnapshot& s : result.samples) {
      const Eigen::Vector3d e = dynamics::eulerZyxFromRotation(s.R_np);
      std::snprintf(buf, sizeof buf,
                    "%.6f,%d,%.6f,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n",
                    s.t_s, s.stage + 1, s.area_m2, s.alpha_rad * kRadToDeg, s.beta_rad * kRadToDeg, e.x() * kRadToDeg,
                    e.y() * kRadToDeg, e.z() * kRadToDeg, s.airspeed_mps, s.q_pa, s.coeffs.CL, s.coeffs.CD, s.coeffs.CM,
                    s.cm_conf, s.rel_yaw_rad * kRadToDeg, s.rel_pitch_rad * kRadToDeg, s.line_force_ned.norm(),
                    s.vehicle_alpha_rad * kRadToDeg, s.parafoil_mass_kg, dynamics::lineTension_n(s), s.line_stretch_m,
                    s.rel_roll_rad * kRadToDeg);
      out << buf;
    }
  });
}

}  // namespace pds::analysis
