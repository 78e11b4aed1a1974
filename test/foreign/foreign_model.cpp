#include "foreign_model.hpp"

#include <cvodes/cvodes.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

namespace pds_foreign {
namespace {
constexpr double kDeg = M_PI / 180.0;

struct V2 {
  double x, z;
};
V2 operator+(V2 a, V2 b) { return {a.x + b.x, a.z + b.z}; }
V2 operator-(V2 a, V2 b) { return {a.x - b.x, a.z - b.z}; }
V2 operator*(double k, V2 a) { return {k * a.x, k * a.z}; }
double dot(V2 a, V2 b) { return a.x * b.x + a.z * b.z; }
// Moment about +y (pitch up) of force f applied at arm r, x forward, z down.
double momentY(V2 r, V2 f) { return r.z * f.x - r.x * f.z; }
// Body axes of a body pitched by th (nose up positive) in the (x, z-down) plane.
V2 xAxis(double th) { return {std::cos(th), -std::sin(th)}; }
V2 zAxis(double th) { return {std::sin(th), std::cos(th)}; }

double logistic(double s) { return 1.0 / (1.0 + std::exp(-s)); }

// Chebyshev series sum_k c_k T_k(u), u = (alpha_deg - 40) / 60 held to [-1, 1] (-20..100 deg).
// Clenshaw's recurrence (Press et al., Numerical Recipes, 3rd ed., sec. 5.8).
template <std::size_t N>
double chebyshev(const double (&c)[N], double alpha_rad) {
  const double u = std::clamp((alpha_rad / kDeg - 40.0) / 60.0, -1.0, 1.0);
  double b1 = 0.0, b2 = 0.0;
  for (std::size_t k = N - 1; k >= 1; --k) {
    const double b0 = 2.0 * u * b1 - b2 + c[k];
    b2 = b1;
    b1 = b0;
  }
  return u * b1 - b2 + c[0];
}
// Degree-8 least-squares Chebyshev fits of a smooth canopy to the study's shapes (Figs. 6-8: lift
// peak near 20 deg, drag rising into the high-alpha range).
constexpr double kCL[9] = {0.25913, 0.05732, -0.41732, 0.13624, -0.04116, -0.07157, 0.06906, 0.01119, -0.05436};
constexpr double kCD[9] = {0.70353, 0.42271, 0.06274, -0.15893, 0.09705, -0.03155, -0.00496, 0.02199, -0.01105};
constexpr double kCM[9] = {-0.03372, -0.07047, 0.06107, -0.01665, -0.01208, 0.00743, 0.00905, -0.01917, -0.01451};

struct Area {
  double s_m2, dsdt;
  int stage;  // 0 before the first stage starts, else 1-based
  double stage_start_s;
};

// Knacke's fill: the projected diameter grows linearly in time over the fill (Knacke, Parachute
// Recovery Systems Design Manual, 1992, ch. 5, t_f = n D0 / v), so S = (sqrt A0 + (sqrt A1 - sqrt A0) s)^2.
// A stage that starts before the previous one has filled grows from the area reached at its start.
Area area(const Params& p, double t, std::size_t n_stages) {
  Area a{0.0, 0.0, 0, 0.0};
  for (std::size_t i = 0; i < n_stages; ++i) {
    const Stage& st = p.stages[i];
    if (t < st.start_s) break;
    a.stage = static_cast<int>(i) + 1;
    a.stage_start_s = st.start_s;
    const double t0 = st.start_s + p.effects.fill_delay_s;
    if (t < t0) continue;  // the previous stages' area until this one begins to fill
    const double from = i == 0 ? 0.0 : area(p, t0, i).s_m2;
    const double s = std::clamp((t - t0) / st.inflate_s, 0.0, 1.0);
    const double d0 = std::sqrt(from), d1 = std::sqrt(st.area_m2);
    const double d = d0 + (d1 - d0) * s;
    a.s_m2 = d * d;
    a.dsdt = (s > 0.0 && s < 1.0) ? 2.0 * d * (d1 - d0) / st.inflate_s : 0.0;
  }
  return a;
}
Area area(const Params& p, double t) { return area(p, t, p.stages.size()); }

double windAt(const Params& p, double alt_m) { return p.wind0_mps + p.wind_shear_per_s * (alt_m - p.wind_ref_alt_m); }

struct Derived {
  std::array<double, 12> dy;
  double canopy_alpha, vehicle_alpha, area, rel_yaw, ax_body, az_body, wind, rho;
};

double relYaw(const Effects& e, double t, double t0) {
  if (e.line_twist_deg == 0.0) return 0.0;
  const double s = t - t0;
  return e.line_twist_deg * kDeg * std::exp(-s / e.twist_decay_s) * std::cos(2.0 * M_PI * s / e.twist_period_s);
}
// Its rate, for the recorded yaw rate only (central difference; not needed by the dynamics).
double relYawRate(const Effects& e, double t, double t0) {
  const double h = 1e-4;
  return (relYaw(e, t + h, t0) - relYaw(e, t - h, t0)) / (2.0 * h);
}

Derived rhs(const Params& p, double t0, double t, const double* y) {
  const Effects& e = p.effects;
  const V2 rP{y[0], y[1]}, vP{y[2], y[3]}, rV{y[6], y[7]}, vV{y[8], y[9]};
  const double thP = y[4], qP = y[5], thV = y[10], qV = y[11];
  const double g = p.gravity ? p.gravity_mps2 : 0.0;
  const double mu = p.rigging_deg * kDeg, hang = p.hanging_deg * kDeg;
  const double R = p.line_length_m, d = p.confluence_to_cg_m, c = p.chord_m;
  const Area ar = area(p, t);
  const double rhoP = rhoUs1976(-rP.z), rhoV = rhoUs1976(-rV.z);
  Derived out{};
  out.area = ar.s_m2;
  out.rho = rhoV;

  // Riser: spring-damper between the canopy's and the vehicle's confluence points, and a torsional
  // one holding the vehicle at the hanging angle from the line axis (Hooke's law with viscous damping).
  const V2 cP = rP + R * zAxis(thP), cPdot = vP + (R * qP) * xAxis(thP);
  const V2 cV = rV - d * zAxis(thV), cVdot = vV - (d * qV) * xAxis(thV);
  const double cs = p.damping ? p.riser_damping_nspm : 0.0, ct = p.damping ? p.riser_pitch_damping : 0.0;
  const V2 fs = (-p.riser_stiffness_npm) * (cV - cP) - cs * (cVdot - cPdot);  // on the vehicle
  const double mt = -p.riser_pitch_stiffness * (thV - thP - hang) - ct * (qV - qP);  // on the vehicle

  // Canopy: structure plus enclosed air, volume (pi/4) t c per unit span over the opened span S'/c
  // (elliptic section); its weight is carried by its buoyancy (Archimedes).
  const double m_enc = rhoP * M_PI / 4.0 * p.thickness_ratio * c * ar.s_m2;
  const double mdot_enc = rhoP * M_PI / 4.0 * p.thickness_ratio * c * ar.dsdt;
  const double mP = p.canopy_mass_kg + m_enc;
  // Pitch inertia of a rectangular block of chord c and thickness t c about its centre (Meriam & Kraige, App. D).
  const double tc = p.thickness_ratio * c;
  const double iP = mP * (c * c + tc * tc) / 12.0, iPdot = mdot_enc * (c * c + tc * tc) / 12.0;

  const double wP = windAt(p, -rP.z), wV = windAt(p, -rV.z);
  out.wind = wV;
  const V2 uP = vP - V2{wP, 0.0}, uV = vV - V2{wV, 0.0};
  const double VP = std::hypot(uP.x, uP.z), VV = std::hypot(uV.x, uV.z);
  const double thC = thP - mu;
  const double gammaP = std::atan2(-uP.z, uP.x), gammaV = std::atan2(-uV.z, uV.x);
  const double alpha = thC - gammaP;
  out.canopy_alpha = alpha;
  out.vehicle_alpha = thV - gammaV;
  const Stage* st2 = p.stages.size() >= 2 ? &p.stages[1] : nullptr;
  out.rel_yaw = relYaw(e, t, t0);

  V2 fP = -1.0 * fs;
  fP.z += p.canopy_mass_kg * g;
  double mPy = momentY(R * zAxis(thP), -1.0 * fs) - mt - iPdot * qP;
  const V2 n = zAxis(thC), xc = xAxis(thC);
  double m_n = 0.0;
  V2 fV = fs;
  fV.z += p.vehicle_mass_kg * g;
  if (p.aero && VP > 1e-6) {
    Coeffs k = canopyCoeffs(alpha);
    if (!p.stages.empty()) {  // stage-1 lift loss: smooth window over stage 1 (logistic edges)
      const double t1 = p.stages[0].start_s;
      const double t2 = st2 ? st2->start_s : 1e300;
      const double w = logistic((t - t1) / 0.1) * (1.0 - logistic((t - t2 - 0.5) / 0.25));
      k.cl *= 1.0 - (1.0 - e.stage1_lift_factor) * w;
    }
    if (st2 && e.stage2_drag_peak != 0.0) {  // stage-2 drag bump: peak sin^2(pi s)
      const double s = (t - st2->start_s) / e.drag_bump_s;
      if (s > 0.0 && s < 1.0) k.cd += e.stage2_drag_peak * std::pow(std::sin(M_PI * s), 2);
    }
    if (e.cm_shift != 0.0 && e.cm_shift_stage >= 1 && e.cm_shift_stage <= static_cast<int>(p.stages.size())) {
      k.cm += e.cm_shift * logistic((t - p.stages[e.cm_shift_stage - 1].start_s) / 0.3);
    }
    const double qbar = 0.5 * rhoP * VP * VP;
    // Drag along -u, lift normal to u in the plane (Etkin & Reid, sec. 2.2).
    const V2 uhat = (1.0 / VP) * uP, lift_dir{uhat.z, -uhat.x};
    fP = fP + (qbar * ar.s_m2) * ((-k.cd) * uhat + k.cl * lift_dir);
    // Pitch damping C_m_q on q c / (2V) (Etkin & Reid, Dynamics of Flight, 3rd ed., sec. 5.9).
    const double cmq = p.damping ? p.canopy_cm_q * qP * c / (2.0 * VP) : 0.0;
    mPy += qbar * ar.s_m2 * c * (k.cm + cmq);
    mPy -= e.rotational_damping * rhoP * ar.s_m2 * c * c * c * std::abs(qP) * qP;
    // Apparent mass normal to the canopy (Lissaman & Brown, AIAA 93-1236: 0.785 rho AR/(1+AR) c^2 b),
    // momentum form d/dt(m_n (u.n) n); the Munk moment is neglected.
    const double AR = ar.s_m2 / (c * c);
    m_n = e.normal_added_mass_factor * 0.785 * rhoP * AR / (1.0 + AR) * c * ar.s_m2;
    if (m_n > 0.0) {
      const double S = ar.s_m2;
      const double dmn = e.normal_added_mass_factor * 0.785 * rhoP * c * ar.dsdt * (S * S + 2.0 * S * c * c) /
                         ((c * c + S) * (c * c + S));
      const double un = dot(uP, n);
      fP = fP - (dmn * un) * n - (m_n * qP) * (dot(uP, xc) * n + un * xc);
    }
    // Vehicle drag with cross-flow drag at relative yaw psi (Hoerner, Fluid-Dynamic Drag, ch. 3).
    const double cy = std::abs(std::cos(out.rel_yaw)), sy = std::abs(std::sin(out.rel_yaw));
    const double cds = p.vehicle_drag_area_m2 * (cy * cy * cy + e.side_drag_ratio * sy * sy * sy);
    if (VV > 1e-6) fV = fV - (0.5 * rhoV * VV * cds) * uV;
  }
  // The enclosed air is taken up from the moving air: thrust -mdot (v - w) (variable mass, Meriam & Kraige,
  // Engineering Mechanics: Dynamics, sec. 4/7).
  fP = fP - mdot_enc * uP;
  // Canopy translational: (mP I + m_n n n^T) a = fP, inverted by Sherman-Morrison (Golub & Van Loan,
  // Matrix Computations, 4th ed., sec. 2.1.4).
  const double fn = dot(fP, n);
  const V2 aP = (1.0 / mP) * (fP - (m_n / (mP + m_n) * fn) * n);
  const V2 aV = (1.0 / p.vehicle_mass_kg) * fV;
  const double mVy = momentY(-d * zAxis(thV), fs) + mt;

  // Plane motion of each rigid body, m a = F and I q' = M about its mass centre (Meriam & Kraige, ch. 6).
  out.dy = {vP.x, vP.z, aP.x, aP.z, qP, mPy / iP, vV.x, vV.z, aV.x, aV.z, qV, mVy / p.vehicle_iyy_kgm2};
  // Specific force at the vehicle CG in its pitch-plane body axes: a - g.
  const V2 sf = aV - V2{0.0, g};
  out.ax_body = dot(sf, xAxis(thV));
  out.az_body = dot(sf, zAxis(thV));
  return out;
}

struct Solver {
  SUNContext ctx = nullptr;
  N_Vector y = nullptr;
  SUNMatrix A = nullptr;
  SUNLinearSolver LS = nullptr;
  void* mem = nullptr;
  ~Solver() {
    if (mem) CVodeFree(&mem);
    if (LS) SUNLinSolFree(LS);
    if (A) SUNMatDestroy(A);
    if (y) N_VDestroy(y);
    if (ctx) SUNContext_Free(&ctx);
  }
};

struct UserData {
  const Params* p;
  double t0;
};

int cvRhs(realtype t, N_Vector y, N_Vector ydot, void* ud) {
  const auto* u = static_cast<UserData*>(ud);
  const Derived d = rhs(*u->p, u->t0, t, N_VGetArrayPointer(y));
  std::copy(d.dy.begin(), d.dy.end(), N_VGetArrayPointer(ydot));
  return std::isfinite(d.dy[2]) && std::isfinite(d.dy[8]) ? 0 : 1;
}

void check(int flag, const char* what) {
  if (flag < 0) throw std::runtime_error(std::string("foreign model: ") + what + " failed with flag " + std::to_string(flag));
}

}  // namespace

// US Standard Atmosphere 1976, troposphere and lower stratosphere (NOAA-S/T 76-1562, eqs. 33a/33b),
// geometric altitude converted to geopotential with r0 = 6356.766 km.
double rhoUs1976(double alt_m) {
  const double r0 = 6356766.0, H = r0 * alt_m / (r0 + alt_m);
  const double g0 = 9.80665, Rg = 287.05287, T0 = 288.15, p0 = 101325.0, L = -0.0065;
  if (H <= 11000.0) {
    const double T = T0 + L * H;
    const double pr = p0 * std::pow(T / T0, -g0 / (Rg * L));
    return pr / (Rg * T);
  }
  const double T11 = T0 + L * 11000.0, p11 = p0 * std::pow(T11 / T0, -g0 / (Rg * L));
  const double pr = p11 * std::exp(-g0 * (H - 11000.0) / (Rg * T11));
  return pr / (Rg * T11);
}

double areaAt(const Params& p, double t) { return area(p, t).s_m2; }

Coeffs canopyCoeffs(double alpha_rad) {
  // A lower hump between the unstable and the high trim than the fit's (C_m - 0.07 exp(-x^2), x = (alpha - 40 deg) / 7 deg):
  // the stage-1 dive passes it from the default initial pitch, as V-132's P3D5 did.
  const double x = (alpha_rad / kDeg - 40.0) / 7.0;
  return {chebyshev(kCL, alpha_rad), chebyshev(kCD, alpha_rad), chebyshev(kCM, alpha_rad) - 0.07 * std::exp(-x * x)};
}

double energyJ(const Params& p, const std::array<double, 12>& y) {
  const double g = p.gravity ? p.gravity_mps2 : 0.0;
  const double mP = p.canopy_mass_kg, c = p.chord_m, tc = p.thickness_ratio * c;
  const double iP = mP * (c * c + tc * tc) / 12.0;
  const V2 cP = V2{y[0], y[1]} + p.line_length_m * zAxis(y[4]);
  const V2 cV = V2{y[6], y[7]} - p.confluence_to_cg_m * zAxis(y[10]);
  const V2 dl = cV - cP;
  const double twist = y[10] - y[4] - p.hanging_deg * kDeg;
  return 0.5 * mP * (y[2] * y[2] + y[3] * y[3]) + 0.5 * iP * y[5] * y[5] +
         0.5 * p.vehicle_mass_kg * (y[8] * y[8] + y[9] * y[9]) + 0.5 * p.vehicle_iyy_kgm2 * y[11] * y[11] -
         g * (mP * y[1] + p.vehicle_mass_kg * y[7]) + 0.5 * p.riser_stiffness_npm * dot(dl, dl) +
         0.5 * p.riser_pitch_stiffness * twist * twist;
}

Run simulate(const Params& p, const Initial& init, double duration_s, double rate_hz, double skew_s) {
  if (skew_s < 0.0) throw std::invalid_argument("foreign model: time skew must be >= 0");
  const double t0 = init.time_s, t_end = t0 + duration_s + skew_s;
  const double thV = init.vehicle_pitch_deg * kDeg;
  const double thP = thV - p.hanging_deg * kDeg + init.canopy_pitch_offset_deg * kDeg;
  // Start with the riser at rest: vehicle CG given, confluence above it, canopy R above that.
  const V2 rV{0.0, -init.alt_m};
  const V2 conf = rV - p.confluence_to_cg_m * zAxis(thV);
  const V2 rP = conf - p.line_length_m * zAxis(thP);
  std::array<double, 12> y0 = {rP.x, rP.z, init.v_horizontal_mps, init.v_down_mps, thP, 0.0,
                               rV.x, rV.z, init.v_horizontal_mps, init.v_down_mps, thV, 0.0};

  // Kinks: each stage's start and end of fill, the drag bump's ends.
  std::vector<double> kinks;
  for (std::size_t i = 0; i < p.stages.size(); ++i) {
    const Stage& st = p.stages[i];
    kinks.push_back(st.start_s + p.effects.fill_delay_s);
    kinks.push_back(st.start_s + p.effects.fill_delay_s + st.inflate_s);
    if (i == 1 && p.effects.stage2_drag_peak != 0.0) kinks.push_back(st.start_s + p.effects.drag_bump_s);
  }
  kinks.push_back(t_end);
  std::sort(kinks.begin(), kinks.end());

  Solver s;
  check(SUNContext_Create(nullptr, &s.ctx), "SUNContext_Create");
  s.y = N_VNew_Serial(12, s.ctx);
  std::copy(y0.begin(), y0.end(), N_VGetArrayPointer(s.y));
  s.mem = CVodeCreate(CV_BDF, s.ctx);
  UserData ud{&p, t0};
  check(CVodeInit(s.mem, cvRhs, t0, s.y), "CVodeInit");
  check(CVodeSetUserData(s.mem, &ud), "CVodeSetUserData");
  check(CVodeSStolerances(s.mem, 1e-9, 1e-8), "CVodeSStolerances");
  check(CVodeSetMaxNumSteps(s.mem, 200000), "CVodeSetMaxNumSteps");
  check(CVodeSetMaxStep(s.mem, 0.05), "CVodeSetMaxStep");
  s.A = SUNDenseMatrix(12, 12, s.ctx);
  s.LS = SUNLinSol_Dense(s.y, s.A, s.ctx);
  check(CVodeSetLinearSolver(s.mem, s.LS, s.A), "CVodeSetLinearSolver");

  Run run;
  const long n_out = std::lround(duration_s * rate_hz);
  double t = t0;
  std::size_t next_kink = 0;
  while (next_kink < kinks.size() && kinks[next_kink] <= t0) ++next_kink;
  for (long k = 0; k <= n_out; ++k) {
    const double tout = t0 + k / rate_hz + skew_s;
    while (t < tout) {
      const double stop = next_kink < kinks.size() ? std::min(kinks[next_kink], t_end) : t_end;
      const double target = std::min(tout, stop);
      if (target - t > 1e-9) {
        check(CVodeSetStopTime(s.mem, target), "CVodeSetStopTime");
        double tret = t;
        check(CVode(s.mem, target, s.y, &tret, CV_NORMAL), "CVode");
        t = tret;
      } else {
        t = target;  // a kink within 1 ns of an output time: one point
      }
      if (next_kink < kinks.size() && t >= stop - 1e-12 && stop < t_end) {
        ++next_kink;
        check(CVodeReInit(s.mem, t, s.y), "CVodeReInit");
      }
    }
    Sample smp{};
    smp.t = tout;
    const double* yy = N_VGetArrayPointer(s.y);
    std::copy(yy, yy + 12, smp.y.begin());
    const Derived d = rhs(p, t0, tout, yy);
    smp.canopy_alpha_rad = d.canopy_alpha;
    smp.vehicle_alpha_rad = d.vehicle_alpha;
    smp.area_m2 = d.area;
    smp.rel_yaw_rad = d.rel_yaw;
    smp.rel_yaw_rate = relYawRate(p.effects, tout, t0);
    smp.ax_body = d.ax_body;
    smp.az_body = d.az_body;
    smp.wind_mps = d.wind;
    smp.rho = d.rho;
    run.samples.push_back(smp);
  }
  double sum = 0.0, sum_v = 0.0;
  int cnt = 0;
  for (const Sample& smp : run.samples) {
    if (smp.t >= t_end - 10.0) {
      sum += smp.canopy_alpha_rad;
      sum_v += smp.vehicle_alpha_rad;
      ++cnt;
    }
  }
  run.settled_alpha_deg = cnt ? sum / cnt / kDeg : 0.0;
  run.settled_vehicle_alpha_deg = cnt ? sum_v / cnt / kDeg : 0.0;
  return run;
}

}  // namespace pds_foreign
