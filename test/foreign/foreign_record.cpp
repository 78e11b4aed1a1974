#include "foreign_record.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <algorithm>
#include <random>
#include <sstream>

#include "pds_common/atomic_file.hpp"

namespace pds_foreign {
namespace {
constexpr double kDeg = M_PI / 180.0;
using M3 = std::array<std::array<double, 3>, 3>;

M3 mul(const M3& a, const M3& b) {
  M3 c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) c[i][j] += a[i][k] * b[k][j];
  return c;
}
// Frame rotations (Stevens & Lewis, Aircraft Control and Simulation, 2nd ed., eq. 1.3-20).
M3 rotZ(double a) { return {{{std::cos(a), std::sin(a), 0.0}, {-std::sin(a), std::cos(a), 0.0}, {0.0, 0.0, 1.0}}}; }
M3 rotY(double a) { return {{{std::cos(a), 0.0, -std::sin(a)}, {0.0, 1.0, 0.0}, {std::sin(a), 0.0, std::cos(a)}}}; }

std::string num(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

double logistic(double s) { return 1.0 / (1.0 + std::exp(-s)); }
double wrap360(double deg) {
  const double w = std::fmod(deg, 360.0);
  return w < 0.0 ? w + 360.0 : w;
}
}  // namespace

void writeForeignRecord(const std::filesystem::path& dir, const std::string& name, const std::string& description,
                        const Params& p, const Initial& init, const Run& run, const Sensors& sn, const Nominal& nom,
                        const std::string& truth_extra) {
  std::mt19937_64 rng(sn.seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  auto noisy = [&](double v, double sigma) { return v + sigma * gauss(rng); };
  const double az = init.azimuth_deg * kDeg;
  const Effects& e = p.effects;

  pds::writeFileAtomically(dir / (name + ".csv"), [&](std::ostream& os) {
    os << "# " << name << ": foreign truth model (test/foreign), not flight data\n";
    os << "time_s,alt_m,vel_n_mps,vel_e_mps,vel_d_mps,roll_deg,pitch_deg,yaw_deg,wind_n_mps,wind_e_mps,"
          "ax_mps2,ay_mps2,az_mps2,p_dps,q_dps,r_dps,rho_kgpm3\n";
    for (std::size_t k = 0; k < run.samples.size(); ++k) {
      const Sample& s = run.samples[k];
      const double t_stamp = s.t - sn.skew_s;  // the sensors lead their stamps by the skew
      const double thV = s.y[10], qV = s.y[11], psi = s.rel_yaw_rad;
      // Vehicle attitude: azimuth yaw, pitch, then the relative yaw about its own z (line twist).
      const M3 C = mul(rotZ(psi), mul(rotY(thV), rotZ(az)));
      const double pitch = -std::asin(std::clamp(C[0][2], -1.0, 1.0));
      const double roll = std::atan2(C[1][2], C[2][2]);
      const double yaw = std::atan2(C[0][1], C[0][0]);
      const double vx = s.y[8], vz = s.y[9];
      // The air data system's wind: the wind flown plus its bias at high vehicle alpha.
      const double w_rec = s.wind_mps + e.fads_wind_bias_mps * logistic((s.vehicle_alpha_rad / kDeg - e.fads_alpha_deg) / 3.0);
      const double cps = std::cos(psi), sps = std::sin(psi);
      std::vector<std::string> f = {
          num(t_stamp, 3),
          num(noisy(-s.y[7] + sn.alt_bias_m, sn.alt_m), 2),
          num(noisy(vx * std::cos(az), sn.vel_mps), 3),
          num(noisy(vx * std::sin(az), sn.vel_mps), 3),
          num(noisy(vz, sn.vel_mps), 3),
          num(noisy(roll / kDeg + sn.roll_bias_deg, sn.angle_deg), 3),
          num(noisy(pitch / kDeg + sn.pitch_bias_deg, sn.angle_deg), 3),
          num(wrap360(noisy(yaw / kDeg, sn.angle_deg)), 3),
          num(noisy(w_rec * std::cos(az), sn.wind_mps), 3),
          num(noisy(w_rec * std::sin(az), sn.wind_mps), 3),
          num(noisy(cps * s.ax_body, sn.accel_mps2), 4),
          num(noisy(-sps * s.ax_body, sn.accel_mps2), 4),
          num(noisy(s.az_body + sn.az_bias_mps2, sn.accel_mps2), 4),
          num(noisy(sps * qV / kDeg, sn.rate_dps), 3),
          num(noisy(cps * qV / kDeg + sn.q_bias_dps, sn.rate_dps), 3),
          num(noisy(s.rel_yaw_rate / kDeg, sn.rate_dps), 3),
          num(s.rho, 6)};
      for (std::size_t i = 0; i < f.size(); ++i) os << (i ? "," : "") << f[i];
      os << "\n";
    }
  });

  pds::writeFileAtomically(dir / (name + ".yaml"), [&](std::ostream& os) {
    os << "format: pds-drop-record/1\n"
       << "name: " << name << "\n"
       << "description: " << description << "\n"
       << "release_time_s: " << num(init.time_s, 3) << "\n"
       << "gravity_mps2: 9.80665\n"
       << "vehicle:\n"
       << "  mass_kg: " << num(nom.vehicle_mass_kg, 1) << "\n"
       << "  inertia_kgm2: [" << num(nom.ixx, 1) << ", " << num(nom.iyy, 1) << ", " << num(nom.izz, 1) << "]\n"
       << "  drag_area_m2: " << num(nom.drag_area_m2, 2) << "\n"
       << "  confluence_to_cg_m: " << num(nom.confluence_to_cg_m, 2) << "\n"
       << "parafoil:\n"
       << "  mass_kg: " << num(nom.parafoil_mass_kg, 1) << "\n"
       << "  final_area_m2: " << num(nom.final_area_m2, 1) << "\n"
       << "  span_m: " << num(nom.span_m, 2) << "\n"
       << "  chord_m: " << num(nom.chord_m, 2) << "\n"
       << "  line_length_m: " << num(nom.line_length_m, 2) << "\n"
       << "  rigging_angle_deg: " << num(nom.rigging_deg, 2) << "\n"
       << "  hanging_angle_deg: " << num(nom.hanging_deg, 2) << "\n"
       << "stages:\n";
    for (const Stage& st : p.stages)
      os << "  - {start_s: " << num(st.start_s, 2) << ", area_m2: " << num(st.area_m2, 1)
         << ", inflate_s: " << num(st.inflate_s, 2) << "}\n";
    os << "atmosphere:\n  model: us1976\n";
  });

  pds::writeFileAtomically(dir / (name + "_truth.yaml"), [&](std::ostream& os) {
    os.precision(10);
    os << "format: pds-foreign-truth/1\n"
       << "name: " << name << "\n"
       << "settled_canopy_alpha_deg: " << num(run.settled_alpha_deg, 3) << "\n"
       << "model:\n"
       << "  vehicle_mass_kg: " << p.vehicle_mass_kg << "\n"
       << "  vehicle_iyy_kgm2: " << p.vehicle_iyy_kgm2 << "\n"
       << "  vehicle_drag_area_m2: " << p.vehicle_drag_area_m2 << "\n"
       << "  confluence_to_cg_m: " << p.confluence_to_cg_m << "\n"
       << "  canopy_mass_kg: " << p.canopy_mass_kg << "\n"
       << "  line_length_m: " << p.line_length_m << "\n"
       << "  canopy_cm_q: " << p.canopy_cm_q << "\n"
       << "  riser: {stiffness_npm: " << p.riser_stiffness_npm << ", damping_nspm: " << p.riser_damping_nspm
       << ", pitch_stiffness: " << p.riser_pitch_stiffness << ", pitch_damping: " << p.riser_pitch_damping << "}\n"
       << "  wind: {w0_mps: " << p.wind0_mps << ", shear_per_s: " << p.wind_shear_per_s
       << ", ref_alt_m: " << p.wind_ref_alt_m << ", azimuth_deg: " << init.azimuth_deg << "}\n"
       << "  initial_vehicle_pitch_deg: " << init.vehicle_pitch_deg << "\n"
       << "sensors: {seed: " << sn.seed << ", skew_s: " << sn.skew_s << ", alt_bias_m: " << sn.alt_bias_m
       << ", pitch_bias_deg: " << sn.pitch_bias_deg << ", roll_bias_deg: " << sn.roll_bias_deg
       << ", az_bias_mps2: " << sn.az_bias_mps2 << ", q_bias_dps: " << sn.q_bias_dps << "}\n"
       << truth_extra;
  });
}

}  // namespace pds_foreign
