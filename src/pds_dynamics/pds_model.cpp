#include "pds_dynamics/pds_model.hpp"

#include <Eigen/Cholesky>
#include <cmath>

#include "pds_aero/confluence_moment.hpp"
#include "pds_dynamics/apparent_mass.hpp"
#include "pds_dynamics/canopy_mass.hpp"

namespace pds::dynamics {

namespace {
using Eigen::Matrix3d;
using Eigen::Vector3d;
using SpeedVector = Eigen::Matrix<double, Speed::kSize, 1>;

// Gain of the term that pulls the integrated quaternion back to unit norm.
constexpr double kQuatNormGain = 1.0;
// Below this airspeed the rate-damping terms use this value, so a canopy at rest stays finite.
constexpr double kMinAirspeedForDamping_mps = 1.0;

// The lift direction for an air velocity u in body axes: normal to u within the body's x-z plane,
// upward (-z) at zero alpha; zero when u has no x-z part.
Vector3d liftDirection(const Vector3d& u) {
  const double xz = std::hypot(u.x(), u.z());
  return xz > 0.0 ? Vector3d(u.z() / xz, 0.0, -u.x() / xz) : Vector3d::Zero();
}

Matrix3d skew(const Vector3d& v) {
  Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

// The vehicle's yaw and pitch axes relative to the parafoil in hang axes, at relative pitch th and
// roll phi (R_lh = Rz(psi) Ry(th) Rx(phi), so yaw = Rx^T Ry^T e_z, the line axis, and
// pitch = Rx^T e_y; the roll axis is e_x), and the rates they turn at in hang axes.
struct JointAxes {
  Vector3d yaw, pitch, yaw_rate, pitch_rate;
};
JointAxes jointAxes(double th, double phi, double th_d, double phi_d, bool roll) {
  const Vector3d c_th(-std::sin(th), 0.0, std::cos(th));
  const Vector3d c_th_d(-std::cos(th), 0.0, -std::sin(th));  // d c_th / d th
  const Vector3d e_y = Vector3d::UnitY();
  if (!roll) return {c_th, e_y, c_th_d * th_d, Vector3d::Zero()};
  const double cp = std::cos(phi), sp = std::sin(phi);
  Matrix3d Rx_t, dRx_t;  // Rx(phi)^T and its derivative in phi
  Rx_t << 1, 0, 0, 0, cp, sp, 0, -sp, cp;
  dRx_t << 0, 0, 0, 0, -sp, cp, 0, -cp, -sp;
  return {Rx_t * c_th, Rx_t * e_y, Rx_t * c_th_d * th_d + dRx_t * c_th * phi_d, dRx_t * e_y * phi_d};
}

// Solves S x = b for a symmetric positive definite N x N S by Cholesky (Golub & Van Loan, Alg.
// 4.2.1), written out: Eigen's LLT costs several times more at this size.
template <int N>
Eigen::Matrix<double, N, 1> solveSpd(const Eigen::Matrix<double, N, N>& S, const Eigen::Matrix<double, N, 1>& b) {
  double L[N][N] = {};
  for (int j = 0; j < N; ++j) {
    double d = S(j, j);
    for (int k = 0; k < j; ++k) d -= L[j][k] * L[j][k];
    L[j][j] = std::sqrt(d);
    for (int i = j + 1; i < N; ++i) {
      double v = S(i, j);
      for (int k = 0; k < j; ++k) v -= L[i][k] * L[j][k];
      L[i][j] = v / L[j][j];
    }
  }
  double y[N];
  for (int i = 0; i < N; ++i) {
    double v = b(i);
    for (int k = 0; k < i; ++k) v -= L[i][k] * y[k];
    y[i] = v / L[i][i];
  }
  Eigen::Matrix<double, N, 1> x;
  for (int i = N - 1; i >= 0; --i) {
    double v = y[i];
    for (int k = i + 1; k < N; ++k) v -= L[k][i] * x(k);
    x(i) = v / L[i][i];
  }
  return x;
}

// The mass matrix M = [A, B; B^T, C] over the speeds (v_C, then N more: omega_P, the relative yaw
// and pitch rates and, N = 7, the stretch and roll rates), A = m I3 without the apparent mass and
// m I3 + M_a (NED, still SPD) with it. M u = f goes through the Schur complement
// S = C - B^T A^-1 B, N x N and SPD as M is: a quarter of the work of the whole Cholesky.
template <int N>
class MassMatrix {
 public:
  MassMatrix(double m_tot, const Matrix3d* apparent, const Eigen::Matrix<double, 3, N>& B,
             const Eigen::Matrix<double, N, N>& C)
      : m_tot_(m_tot), apparent_(apparent != nullptr), B_(B) {
    if (!apparent_) {
      S_ = C - B.transpose() * B / m_tot;
    } else {
      top_.compute(m_tot * Matrix3d::Identity() + *apparent);
      const Eigen::Matrix<double, 3, N> top_B = top_.solve(B);
      S_ = C - B.transpose() * top_B;
    }
  }
  SpeedVector solve(const SpeedVector& rhs) const {
    SpeedVector u = SpeedVector::Zero();
    if (!apparent_) {
      u.template segment<N>(3) = solveSpd<N>(S_, rhs.template segment<N>(3) - B_.transpose() * rhs.template head<3>() / m_tot_);
      u.template head<3>() = (rhs.template head<3>() - B_ * u.template segment<N>(3)) / m_tot_;
    } else {
      u.template segment<N>(3) =
          solveSpd<N>(S_, rhs.template segment<N>(3) - B_.transpose() * top_.solve(rhs.template head<3>()));
      u.template head<3>() = top_.solve(rhs.template head<3>() - B_ * u.template segment<N>(3));
    }
    return u;
  }

 private:
  double m_tot_;
  bool apparent_;
  Eigen::Matrix<double, 3, N> B_;
  Eigen::Matrix<double, N, N> S_;
  Eigen::LLT<Matrix3d> top_;
};

}  // namespace

PdsModel::PdsModel(const Scenario& scenario, EffectList effects)
    : scenario_(scenario), effects_(std::move(effects)), environment_(scenario.atmosphere, scenario.wind) {
  const VehicleParams& v = scenario_.vehicle;
  const ParafoilParams& p = scenario_.parafoil;
  R_pl_ = rotY(p.rigging_angle_rad);
  R_hv_ = rotY(v.hanging_angle_rad);
  vehicle_inertia_h_ = R_hv_ * v.inertia_kgm2.asDiagonal() * R_hv_.transpose();
  line_axis_p_ = R_pl_ * Vector3d(0.0, 0.0, -1.0);
  s_p_ = p.line_length_m * line_axis_p_;
  d_h_ = Vector3d(0.0, 0.0, v.confluence_to_cg_m);
  lever_arm_sq_p_ = skew(s_p_).transpose() * skew(s_p_);
  vehicle_inertia_hinge_h_ = vehicle_inertia_h_ + v.mass_kg * skew(d_h_).transpose() * skew(d_h_);  // parallel axes
  apparent_mass_scale_ = apparentMassTensorScale(p, effects_);
}

void PdsModel::derivatives(double t_s, const double* x, const StagingInputs& st, double* xdot) const {
  compute(t_s, x, st, xdot, nullptr);
}

ModelSnapshot PdsModel::snapshot(double t_s, const double* x, const StagingInputs& st) const {
  ModelSnapshot snap;
  double xdot[State::kSize];
  compute(t_s, x, st, xdot, &snap);
  return snap;
}

void PdsModel::compute(double t_s, const double* x, const StagingInputs& st, double* xdot, ModelSnapshot* snap) const {
  const Scenario& sc = scenario_;
  const double g = sc.gravity_mps2;
  const Vector3d e_z(0.0, 0.0, 1.0), e_y(0.0, 1.0, 0.0);

  const Vector3d r_c(x[State::kPosN], x[State::kPosN + 1], x[State::kPosN + 2]);
  const Vector3d v_c(x[State::kVelN], x[State::kVelN + 1], x[State::kVelN + 2]);
  const Eigen::Quaterniond quat(x[State::kQuat], x[State::kQuat + 1], x[State::kQuat + 2], x[State::kQuat + 3]);
  const Matrix3d R_np = quat.normalized().toRotationMatrix();
  const Vector3d w_p(x[State::kOmega], x[State::kOmega + 1], x[State::kOmega + 2]);
  const double psi = x[State::kRelYaw], th = x[State::kRelPitch];
  const double psi_d = x[State::kRelYawRate], th_d = x[State::kRelPitchRate];
  // Elastic lines: the canopy sits line_length_m + stretch up the line axis and moves along it.
  const LineParams& lines = sc.lines;
  const bool elastic = lines.elastic();
  const double stretch = elastic ? x[State::kLineStretch] : 0.0;
  const double stretch_d = elastic ? x[State::kLineStretchRate] : 0.0;
  const Vector3d s_p = elastic ? Vector3d(s_p_ + stretch * line_axis_p_) : s_p_;
  // The vehicle's roll relative to the lines, last of yaw-pitch-roll.
  const bool roll = sc.joint.vehicle_roll;
  const double phi = roll ? x[State::kRelRoll] : 0.0, phi_d = roll ? x[State::kRelRollRate] : 0.0;

  // Staging: the study's S' (linear ramp per stage), then any effect on the area.
  staging::AreaNow an = staging::areaNow(*st.realised, t_s);
  for (const auto& e : effects_) e->modifyArea(t_s, *st.realised, an.area_m2, an.rate_m2ps);
  const double area_m2 = std::max(an.area_m2, 0.0);

  const double alt_m = -r_c.z();
  const double rho = environment_.densityAt(alt_m);
  const Vector3d wind = environment_.windAt(alt_m);

  // Parafoil mass: structure plus enclosed air (volume grows with the inflated area).
  const ParafoilParams& pp = sc.parafoil;
  const CanopyMass cm = canopyMass(pp, rho, area_m2, an.rate_m2ps);
  const double m_p = cm.mass_kg;
  const double span_m = cm.span_m;
  const double chord_m = pp.chord_m;
  const Vector3d& I_p_diag = cm.inertia_kgm2;
  const bool tensor = apparent_mass_scale_ > 0.0;
  const ApparentMass am =
      tensor ? scaled(lissamanBrownTensor(pp, rho, area_m2, an.rate_m2ps), apparent_mass_scale_) : ApparentMass{};

  // Canopy aerodynamics at the quarter chord.
  const Vector3d n_lines = R_np * line_axis_p_;  // confluence point -> canopy
  const Vector3d v_p = v_c + R_np * w_p.cross(s_p) + n_lines * stretch_d;
  const Vector3d u_air = R_np.transpose() * (v_p - wind);
  const double V = u_air.norm();
  const double alpha = std::atan2(u_air.z(), u_air.x());
  const double beta = V > 0.0 ? std::asin(std::clamp(u_air.y() / V, -1.0, 1.0)) : 0.0;
  const double qbar = 0.5 * rho * V * V;
  bool out_of_range = false;
  aero::AeroCoefficients c = sc.aero.at(alpha, out_of_range);

  // Vehicle kinematics (needed by effects that look at the relative yaw and vehicle alpha).
  const Matrix3d R_ph = R_pl_ * linesFromHang(psi, th, phi);
  const Matrix3d R_hp = R_ph.transpose();
  const Matrix3d R_nh = R_np * R_ph;
  // The yaw and pitch axes in hang axes (the roll axis is e_x), and what they turn at with th and phi.
  const JointAxes ax = jointAxes(th, phi, th_d, phi_d, roll);
  Vector3d w_rel = ax.yaw * psi_d + ax.pitch * th_d;
  if (roll) w_rel.x() += phi_d;
  const Vector3d w_h = R_hp * w_p + w_rel;
  const Vector3d v_v = v_c + R_nh * w_h.cross(d_h_);
  const Vector3d va = v_v - wind;
  const Matrix3d R_nv = R_nh * R_hv_;

  EffectContext ctx;
  ctx.t_s = t_s;
  ctx.stage = an.stage;
  ctx.stage_start_s = an.stage_start_s;
  ctx.alpha_rad = alpha;
  // Only effects, snapshots and a vehicle aero table read the vehicle alpha: a plain right-hand
  // side skips its atan2.
  const std::optional<VehicleAero>& vehicle_aero = sc.vehicle.aero;
  Vector3d u_v = Vector3d::Zero();  // the vehicle's air velocity, body axes (when needed)
  const bool vehicle_yaw_aero = sc.vehicle.yaw_moment_m3_per_rad > 0.0 || sc.vehicle.yaw_damping_m4 > 0.0;
  if (!effects_.empty() || snap || vehicle_aero || vehicle_yaw_aero) {
    u_v = R_nv.transpose() * va;
    ctx.vehicle_alpha_rad = std::atan2(u_v.z(), u_v.x());
  }
  ctx.relative_yaw_rad = psi;
  ctx.airspeed_mps = V;
  ctx.pitch_rate_radps = w_p.y();
  ctx.rho_kgpm3 = rho;
  ctx.area_m2 = area_m2;
  ctx.chord_m = chord_m;
  for (const auto& e : effects_) e->modifyCanopyAero(ctx, c);

  const double V_damp = std::max(V, kMinAirspeedForDamping_mps);
  const CanopyDerivatives& d = sc.derivatives;
  const double qS = qbar * area_m2;
  const Vector3d u_hat = V > 0.0 ? Vector3d(u_air / V) : Vector3d::Zero();
  const Vector3d lift_hat = liftDirection(u_air);
  const Vector3d F_aero_p = qS * (c.CL * lift_hat - c.CD * u_hat + d.CY_beta * beta * e_y);
  const Vector3d M_aero_p =
      qS * Vector3d(span_m * (d.Cl_beta * beta + d.Cl_p * w_p.x() * span_m / (2.0 * V_damp)),
                    chord_m * (c.CM + d.Cm_q * w_p.y() * chord_m / (2.0 * V_damp)),
                    span_m * (d.Cn_beta * beta + d.Cn_r * w_p.z() * span_m / (2.0 * V_damp)));

  double m_added = 0.0, m_added_rate = 0.0;
  for (const auto& e : effects_) e->addedMass(ctx, an.rate_m2ps, m_added, m_added_rate);

  // Vehicle aerodynamics at its CG: the drag area, and with vehicle.aero its lift and pitching
  // moment, against the vehicle's alpha.
  double cda = sc.vehicle.drag_area_m2;
  bool held = false;  // beyond its breakpoints the table holds its end values (not counted)
  if (vehicle_aero) cda = vehicle_aero->drag_area_m2.at(ctx.vehicle_alpha_rad, held);
  for (const auto& e : effects_) e->modifyVehicleDragArea(ctx, cda);
  Vector3d F_aero_v = -0.5 * rho * cda * va.norm() * va;
  Vector3d T_aero_v_h = Vector3d::Zero();  // hang axes
  if (vehicle_aero) {
    const double q_v = 0.5 * rho * va.squaredNorm();
    F_aero_v += q_v * vehicle_aero->lift_area_m2.at(ctx.vehicle_alpha_rad, held) * (R_nv * liftDirection(u_v));
    T_aero_v_h = R_hv_ * Vector3d(0.0, q_v * vehicle_aero->pitch_moment_m3.at(ctx.vehicle_alpha_rad, held), 0.0);
  }
  if (vehicle_yaw_aero) {  // N = q (C_n_beta S l) beta - q (-C_n_r S l^2/2) r / V (scenario.hpp)
    const double V_v = u_v.norm();
    const double beta_v = V_v > 0.0 ? std::asin(std::clamp(u_v.y() / V_v, -1.0, 1.0)) : 0.0;
    const double r_v = (R_hv_.transpose() * w_h).z();
    const double n_v = 0.5 * rho * V_v * (V_v * sc.vehicle.yaw_moment_m3_per_rad * beta_v - sc.vehicle.yaw_damping_m4 * r_v);
    T_aero_v_h += R_hv_ * Vector3d(0.0, 0.0, n_v);
  }

  // Kane's method on u = (v_C, omega_P, rel yaw rate, rel pitch rate[, stretch rate][, roll rate]).
  // Partial velocities:
  //   parafoil CG  v = v_C + X omega_P + n stretch_d,   X = -R_np [s_p]x
  //   vehicle body omega_H = G (omega_P, psi_d, th_d[, stretch_d, phi_d]), G = [R_hp | yaw | pitch [| 0 | e_x]]
  //   vehicle CG   v = v_C + D omega_H,                 D = -R_nh [d_h]x
  // so M and f are assembled block by block (the zero blocks of the Jacobians skipped).
  const Matrix3d X = -R_np * skew(s_p);
  const Matrix3d D = -R_nh * skew(d_h_);
  // Velocity-product accelerations (what the accelerations are when u-dot is zero).
  const Vector3d a_p0 = R_np * (w_p.cross(w_p.cross(s_p)) + 2.0 * stretch_d * w_p.cross(line_axis_p_));
  Vector3d alpha_h0 = -w_rel.cross(R_hp * w_p) + ax.yaw_rate * psi_d;
  if (roll) alpha_h0 += ax.pitch_rate * th_d;
  const Vector3d a_v0 = R_nh * (alpha_h0.cross(d_h_) + w_h.cross(w_h.cross(d_h_)));

  const double m_v = sc.vehicle.mass_kg;
  const double m_pt = m_p + m_added;  // added air moves with the canopy in translation
  const Matrix3d& I_v = vehicle_inertia_h_;
  // Air set in motion, entering at the wind's velocity (variable-mass Newton: m dv/dt = F - dm/dt (v - v_in)).
  const double m_in_rate = m_added_rate + cm.air_rate_kgps;
  Vector3d F_p = pp.structural_mass_kg * g * e_z + R_np * F_aero_p - m_in_rate * (v_p - wind) - m_pt * a_p0;
  // Kirchhoff's equations for the apparent mass (Lamb, Hydrodynamics, section 124), body axes at
  // the canopy's centre, air velocity u: F = -d/dt (M_a u) - w x (M_a u),
  // M = -d/dt (I_a w) - w x (I_a w) - u x (M_a u). The u-dot and w-dot parts join the mass matrix.
  Matrix3d M_an = Matrix3d::Zero();  // M_a in NED
  Vector3d M_am = Vector3d::Zero();  // the moment's velocity terms
  if (tensor) {
    const Vector3d Mu = am.mass_kg.cwiseProduct(u_air);
    M_an = R_np * am.mass_kg.asDiagonal() * R_np.transpose();
    F_p += R_np * (-am.mass_rate_kgps.cwiseProduct(u_air) + am.mass_kg.cwiseProduct(w_p.cross(u_air)) - w_p.cross(Mu)) -
           M_an * a_p0;
    M_am = -am.inertia_rate_kgm2ps.cwiseProduct(w_p) - w_p.cross(am.inertia_kgm2.cwiseProduct(w_p));
    if (!pp.table_includes_munk_moment) M_am -= u_air.cross(Mu);
  }
  const Vector3d F_v = m_v * g * e_z + F_aero_v;
  const Vector3d F_v_eff = F_v - m_v * a_v0;
  const Vector3d T_v_eff = T_aero_v_h - I_v * alpha_h0 - w_h.cross(I_v * w_h);

  // The lines' pull on the canopy with elastic lines; the stretch's partial velocity is n_lines at
  // the canopy alone.
  double tension_n = 0.0;
  if (elastic && stretch > 0.0)
    tension_n = std::max(0.0, lines.stiffness_n_per_m * stretch + lines.damping_ns_per_m * stretch_d);
  const JointParams& j = sc.joint;
  const double m_tot = m_pt + m_v;
  const Matrix3d* apparent = tensor ? &M_an : nullptr;
  Vector3d vehicle_acc = Vector3d::Zero();  // for the snapshot
  // M u_dot = f over the speeds after v_C, G the vehicle's angular-velocity Jacobian over them:
  // 3x5 for the 8-DOF model; 3x7 (omega_P, psi, th, stretch, phi) with elastic lines or the roll,
  // a DOF that is off pinned (unit diagonal, no coupling, no force: its rate stays 0).
  const auto solveMotion = [&](const auto& G) -> SpeedVector {
    constexpr int N = std::decay_t<decltype(G)>::ColsAtCompileTime;
    const Eigen::Matrix<double, 3, N> DG = D * G;
    // Mass matrix M = [m I3, B; B^T, C] over u, m = m_pt + m_v. X^T X and D^T D are constant (R_np
    // and R_nh are rotations), so C's vehicle part is the vehicle's inertia about the hinge.
    Eigen::Matrix<double, 3, N> B = m_v * DG;
    B.template leftCols<3>() += m_pt * X;
    Eigen::Matrix<double, N, N> C = G.transpose() * vehicle_inertia_hinge_h_ * G;
    C.template topLeftCorner<3, 3>() += m_pt * (elastic ? Matrix3d(skew(s_p).transpose() * skew(s_p)) : lever_arm_sq_p_);
    C.template topLeftCorner<3, 3>().diagonal() += I_p_diag;
    if (tensor) {
      B.template leftCols<3>() += M_an * X;
      C.template topLeftCorner<3, 3>() += X.transpose() * M_an * X;
      C.template topLeftCorner<3, 3>().diagonal() += am.inertia_kgm2;
    }

    SpeedVector f = SpeedVector::Zero();
    f.head<3>() = F_p + F_v_eff;
    // Euler's equations with a growing inertia: the air taken in and the spreading span carry no
    // angular momentum in, so I dw/dt = M - w x (I w) - (dI/dt) w.
    f.segment<3>(3) = X.transpose() * F_p + M_aero_p - w_p.cross(I_p_diag.cwiseProduct(w_p)) -
                      cm.inertia_rate_kgm2ps.cwiseProduct(w_p) + M_am;
    f.template segment<N>(3) += G.transpose() * (D.transpose() * F_v_eff + T_v_eff);
    f(Speed::kRelYawRate) += -j.yaw_stiffness_nm_per_rad * psi - j.yaw_damping_nms_per_rad * psi_d;
    f(Speed::kRelPitchRate) += -j.pitch_stiffness_nm_per_rad * th - j.pitch_damping_nms_per_rad * th_d;
    if constexpr (N == 7) {
      constexpr int kS = Speed::kLineStretchRate - 3, kR = Speed::kRelRollRate - 3;  // rows of C
      if (elastic) {
        // The canopy's translational mass (and apparent mass) along n_lines.
        const Vector3d A_n = m_pt * n_lines + (tensor ? Vector3d(M_an * n_lines) : Vector3d::Zero());
        B.col(kS) = A_n;
        C.template block<3, 1>(0, kS) = X.transpose() * A_n;
        C.template block<1, 3>(kS, 0) = C.template block<3, 1>(0, kS).transpose();
        C(kS, kS) = n_lines.dot(A_n);
        f(Speed::kLineStretchRate) = n_lines.dot(F_p) - tension_n;
        f(Speed::kRelYawRate) -= j.yaw_torsion_m * tension_n * std::sin(psi);  // the tension is known
      } else {
        C(kS, kS) = 1.0;
      }
      if (roll)
        f(Speed::kRelRollRate) += -j.roll_stiffness_nm_per_rad * phi - j.roll_damping_nms_per_rad * phi_d;
      else
        C(kR, kR) = 1.0;
    }

    const MassMatrix<N> mass(m_tot, apparent, B, C);
    SpeedVector u = mass.solve(f);
    // Riser torsion -kappa T sin(psi) (scenario.hpp) with rigid lines: T = n . (m_v a_v - F_v) with
    // a_v = v_C-dot + DG (the other speeds)-dot + a_v0 is linear in u_dot, T = w . u_dot + T0, so
    // the torque joins the solve as a rank-one update of M, (M + e w^T) u_dot = f - e T0 with
    // e = kappa sin(psi) at psi's row (Sherman & Morrison): with b = M^-1 e and u = M^-1 f,
    // M^-1 (f - e T0) = u - T0 b, so one more solve. Slack lines (T <= 0 without it) give none.
    if (!elastic && j.yaw_torsion_m > 0.0) {
      SpeedVector w = SpeedVector::Zero();
      w.head<3>() = m_v * n_lines;
      w.template segment<N>(3) = m_v * DG.transpose() * n_lines;
      const double T0 = n_lines.dot(m_v * a_v0 - F_v);
      if (w.dot(u) + T0 > 0.0) {
        SpeedVector e = SpeedVector::Zero();
        e(Speed::kRelYawRate) = j.yaw_torsion_m * std::sin(psi);
        const SpeedVector b = mass.solve(e), a = u - T0 * b;
        u = a - b * (w.dot(a) / (1.0 + w.dot(b)));
      }
    }
    if (snap) vehicle_acc = u.head<3>() + DG * u.template segment<N>(3) + a_v0;
    return u;
  };
  SpeedVector u_dot;
  if (!elastic && !roll) {
    Eigen::Matrix<double, 3, 5> G;
    G << R_hp, ax.yaw, ax.pitch;
    u_dot = solveMotion(G);
  } else {
    Eigen::Matrix<double, 3, 7> G;
    G << R_hp, ax.yaw, ax.pitch, Vector3d::Zero(), (roll ? Vector3d(Vector3d::UnitX()) : Vector3d(Vector3d::Zero()));
    u_dot = solveMotion(G);
  }

  for (int i = 0; i < 3; ++i) {
    xdot[State::kPosN + i] = v_c[i];
    xdot[State::kVelN + i] = u_dot[Speed::kVel + i];
    xdot[State::kOmega + i] = u_dot[Speed::kOmega + i];
  }
  // q-dot = 1/2 q (x) (0, omega) for body rates, plus a pull back to unit norm.
  const double qw = x[State::kQuat], qx = x[State::kQuat + 1], qy = x[State::kQuat + 2], qz = x[State::kQuat + 3];
  const double norm_err = kQuatNormGain * (1.0 - (qw * qw + qx * qx + qy * qy + qz * qz));
  const double p = w_p.x(), q = w_p.y(), r = w_p.z();
  xdot[State::kQuat] = 0.5 * (-qx * p - qy * q - qz * r) + norm_err * qw;
  xdot[State::kQuat + 1] = 0.5 * (qw * p + qy * r - qz * q) + norm_err * qx;
  xdot[State::kQuat + 2] = 0.5 * (qw * q - qx * r + qz * p) + norm_err * qy;
  xdot[State::kQuat + 3] = 0.5 * (qw * r + qx * q - qy * p) + norm_err * qz;
  xdot[State::kRelYaw] = psi_d;
  xdot[State::kRelPitch] = th_d;
  xdot[State::kRelYawRate] = u_dot[Speed::kRelYawRate];
  xdot[State::kRelPitchRate] = u_dot[Speed::kRelPitchRate];
  if (elastic || roll) {  // xdot holds stateSize() values
    xdot[State::kLineStretch] = stretch_d;
    xdot[State::kLineStretchRate] = u_dot[Speed::kLineStretchRate];
  }
  if (roll) {
    xdot[State::kRelRoll] = phi_d;
    xdot[State::kRelRollRate] = u_dot[Speed::kRelRollRate];
  }

  if (!snap) return;
  ModelSnapshot& s = *snap;
  s.t_s = t_s;
  s.stage = an.stage;
  s.area_m2 = area_m2;
  s.rho_kgpm3 = rho;
  s.parafoil_mass_kg = m_p;
  s.parafoil_inertia_kgm2 = I_p_diag;
  s.added_mass_kg = m_added;
  s.apparent_mass_kg = am.mass_kg;
  s.apparent_inertia_kgm2 = am.inertia_kgm2;
  s.R_np = R_np;
  s.canopy_pos_ned = r_c + R_np * s_p;
  s.canopy_vel_ned = v_p;
  s.omega_p_radps = w_p;
  s.alpha_rad = alpha;
  s.beta_rad = beta;
  s.airspeed_mps = V;
  s.q_pa = qbar;
  s.coeffs = c;
  s.aero_out_of_range = out_of_range;
  s.cm_conf = aero::cmConfluence(c, alpha, {pp.line_length_m, pp.chord_m, pp.rigging_angle_rad});
  s.confluence_pos_ned = r_c;
  s.confluence_vel_ned = v_c;
  s.R_nv = R_nv;
  s.vehicle_pos_ned = r_c + R_nh * d_h_;
  s.vehicle_vel_ned = v_v;
  s.vehicle_acc_ned = vehicle_acc;
  s.vehicle_specific_force_body = R_nv.transpose() * (s.vehicle_acc_ned - g * e_z);
  s.vehicle_rates_body_radps = R_hv_.transpose() * w_h;
  s.vehicle_alpha_rad = ctx.vehicle_alpha_rad;
  s.vehicle_drag_area_m2 = cda;
  s.rel_yaw_rad = psi;
  s.rel_pitch_rad = th;
  s.line_stretch_m = stretch;
  s.rel_roll_rad = phi;
  s.wind_ned_mps = wind;
  s.sensed_wind_ned_mps = wind;
  for (const auto& e : effects_) e->modifySensedWind(ctx, s.sensed_wind_ned_mps);
  s.line_force_ned = m_v * s.vehicle_acc_ned - F_v;
}

StateVector PdsModel::initialState() const {
  const InitialConditions& ic = scenario_.initial;
  const Matrix3d R_nv = rotationFromEulerZyx(ic.roll_rad, ic.pitch_rad, ic.yaw_rad);
  const Matrix3d R_nh = R_nv * R_hv_.transpose();
  const bool roll = scenario_.joint.vehicle_roll;
  const double rel_roll = roll ? ic.rel_roll_rad : 0.0;
  // (R_pl Rz) Ry, as it always was: R_pl (Rz Ry) rounds differently, and the restarted windows of
  // the segmented view carry that into the diagnosis' fourth digit.
  Matrix3d R_ph = R_pl_ * rotZ(ic.rel_yaw_rad) * rotY(ic.rel_pitch_rad);
  if (rel_roll != 0.0) R_ph = R_ph * rotX(rel_roll);
  const Matrix3d R_np = R_nh * R_ph.transpose();
  const Vector3d w_h = R_hv_ * ic.body_rates_radps;
  // The parafoil turns with the vehicle but for the twist's rate about the line axis (w_h = R_hp w_p
  // + yaw axis psi_dot, as in the right-hand side).
  const Vector3d line_axis_h = jointAxes(ic.rel_pitch_rad, rel_roll, 0.0, 0.0, roll).yaw;
  const Vector3d w_p = R_ph * (w_h - line_axis_h * ic.rel_yaw_rate_radps);
  const Vector3d r_v(0.0, 0.0, -ic.alt_m);
  const Vector3d r_c = r_v - R_nh * d_h_;
  const Vector3d v_c = ic.vel_ned_mps - R_nh * w_h.cross(d_h_);
  const Eigen::Quaterniond q(R_np);
  StateVector x = StateVector::Zero();
  x.segment<3>(State::kPosN) = r_c;
  x.segment<3>(State::kVelN) = v_c;
  x(State::kQuat) = q.w();
  x(State::kQuat + 1) = q.x();
  x(State::kQuat + 2) = q.y();
  x(State::kQuat + 3) = q.z();
  x.segment<3>(State::kOmega) = w_p;
  x(State::kRelYaw) = ic.rel_yaw_rad;
  x(State::kRelPitch) = ic.rel_pitch_rad;
  x(State::kRelYawRate) = ic.rel_yaw_rate_radps;
  x(State::kLineStretchRate) = ic.line_stretch_rate_mps;
  x(State::kRelRoll) = rel_roll;
  return x;
}

}  // namespace pds::dynamics
