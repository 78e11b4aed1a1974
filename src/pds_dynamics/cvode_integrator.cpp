#include "pds_dynamics/cvode_integrator.hpp"

#include <cvodes/cvodes.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <sstream>

namespace pds::dynamics {

namespace {
// Anderson acceleration depth of the fixed-point iteration used with Adams.
constexpr int kFixedPointAccelerationDepth = 0;
constexpr int kRecoverable = 1;

std::string flagName(int flag) {
  char* name = CVodeGetReturnFlagName(flag);  // malloc'd by SUNDIALS
  std::string out = name ? name : "unknown flag";
  free(name);
  return out;
}
}  // namespace

struct CvodeIntegrator::Impl {
  int n = 0;
  Rhs rhs;
  IntegratorSettings settings;
  SUNContext ctx = nullptr;
  N_Vector y = nullptr;
  void* mem = nullptr;
  SUNMatrix A = nullptr;
  SUNLinearSolver LS = nullptr;
  SUNNonlinearSolver NLS = nullptr;
  bool initialised = false;
  std::exception_ptr pending;
  double t_now = 0.0;
  long rhs_evals_before_restart = 0;  // CVodeReInit resets the counters
  long steps_before_restart = 0;
  // Forward sensitivities (ns == 0: off).
  int ns = 0;
  SensitivityRhs sensitivity_rhs;
  std::vector<double> p_scale;
  N_Vector* yS = nullptr;
  SUNNonlinearSolver NLS_sens = nullptr;
  std::vector<double> s_now;  // [j * n + i]

  // Keeps C++ exceptions on this side of the C boundary (cf. Cantera FuncEval::evalNoThrow).
  static int callback(sunrealtype t, N_Vector y, N_Vector ydot, void* user) {
    auto* self = static_cast<Impl*>(user);
    try {
      self->rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
      const double* d = N_VGetArrayPointer(ydot);
      for (int i = 0; i < self->n; ++i)
        if (!std::isfinite(d[i])) return kRecoverable;  // CVODE retries with a smaller step
      return 0;
    } catch (...) {
      self->pending = std::current_exception();
      return -1;
    }
  }

  static int sensitivityCallback(int ns, sunrealtype t, N_Vector y, N_Vector ydot, N_Vector* yS, N_Vector* ySdot,
                                 void* user, N_Vector, N_Vector) {
    auto* self = static_cast<Impl*>(user);
    try {
      for (int j = 0; j < ns; ++j) {
        self->sensitivity_rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot), j, N_VGetArrayPointer(yS[j]),
                              N_VGetArrayPointer(ySdot[j]));
        const double* d = N_VGetArrayPointer(ySdot[j]);
        for (int i = 0; i < self->n; ++i)
          if (!std::isfinite(d[i])) return kRecoverable;
      }
      return 0;
    } catch (...) {
      self->pending = std::current_exception();
      return -1;
    }
  }

  void loadSensitivities() {
    for (int j = 0; j < ns; ++j)
      std::memcpy(N_VGetArrayPointer(yS[j]), s_now.data() + static_cast<std::size_t>(j) * n, sizeof(double) * n);
  }
  void storeSensitivities() {
    for (int j = 0; j < ns; ++j)
      std::memcpy(s_now.data() + static_cast<std::size_t>(j) * n, N_VGetArrayPointer(yS[j]), sizeof(double) * n);
  }

  void check(int flag, const char* what) const {
    if (flag < 0) {
      std::ostringstream s;
      s << "SUNDIALS " << what << " failed with flag " << flag << " (" << flagName(flag) << ")";
      throw IntegrationError(s.str(), t_now);
    }
  }

  ~Impl() {
    if (mem) CVodeFree(&mem);
    if (NLS_sens) SUNNonlinSolFree(NLS_sens);
    if (yS) N_VDestroyVectorArray(yS, ns);
    if (NLS) SUNNonlinSolFree(NLS);
    if (LS) SUNLinSolFree(LS);
    if (A) SUNMatDestroy(A);
    if (y) N_VDestroy(y);
    if (ctx) SUNContext_Free(&ctx);
  }
};

CvodeIntegrator::CvodeIntegrator(int n, Rhs rhs, const IntegratorSettings& settings) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.n = n;
  m.rhs = std::move(rhs);
  m.settings = settings;
  if (SUNContext_Create(nullptr, &m.ctx) != 0) throw std::runtime_error("SUNContext_Create failed");
  m.y = N_VNew_Serial(n, m.ctx);
  const bool adams = settings.method == IntegratorSettings::Method::kAdams;
  m.mem = CVodeCreate(adams ? CV_ADAMS : CV_BDF, m.ctx);
  if (!m.y || !m.mem) throw std::runtime_error("CVODE allocation failed");
}

CvodeIntegrator::~CvodeIntegrator() = default;

void CvodeIntegrator::restart(double t0, const double* x0) {
  Impl& m = *impl_;
  std::memcpy(N_VGetArrayPointer(m.y), x0, sizeof(double) * static_cast<std::size_t>(m.n));
  m.t_now = t0;
  if (m.initialised) {
    long evals = 0, steps = 0;
    CVodeGetNumRhsEvals(m.mem, &evals);
    CVodeGetNumSteps(m.mem, &steps);
    m.rhs_evals_before_restart += evals;
    m.steps_before_restart += steps;
    m.check(CVodeReInit(m.mem, t0, m.y), "CVodeReInit");
    if (m.ns > 0) {
      m.loadSensitivities();  // x(t0) is continuous across the kink, and so is dx/dp
      m.check(CVodeSensReInit(m.mem, CV_STAGGERED, m.yS), "CVodeSensReInit");
    }
    return;
  }
  m.check(CVodeInit(m.mem, &Impl::callback, t0, m.y), "CVodeInit");
  m.check(CVodeSetUserData(m.mem, &m), "CVodeSetUserData");
  m.check(CVodeSStolerances(m.mem, m.settings.rel_tol, m.settings.abs_tol), "CVodeSStolerances");
  m.check(CVodeSetMaxNumSteps(m.mem, m.settings.max_steps_per_output), "CVodeSetMaxNumSteps");
  if (m.settings.max_step_s > 0.0) m.check(CVodeSetMaxStep(m.mem, m.settings.max_step_s), "CVodeSetMaxStep");
  if (m.settings.method == IntegratorSettings::Method::kAdams) {
    m.NLS = SUNNonlinSol_FixedPoint(m.y, kFixedPointAccelerationDepth, m.ctx);
    m.check(CVodeSetNonlinearSolver(m.mem, m.NLS), "CVodeSetNonlinearSolver");
  } else {
    m.A = SUNDenseMatrix(m.n, m.n, m.ctx);
    m.LS = SUNLinSol_Dense(m.y, m.A, m.ctx);
    m.check(CVodeSetLinearSolver(m.mem, m.LS, m.A), "CVodeSetLinearSolver");
  }
  if (m.ns > 0) {
    m.yS = N_VCloneVectorArray(m.ns, m.y);
    if (!m.yS) throw std::runtime_error("CVODES sensitivity vectors: allocation failed");
    m.loadSensitivities();
    m.check(CVodeSensInit(m.mem, m.ns, CV_STAGGERED, &Impl::sensitivityCallback, m.yS), "CVodeSensInit");
    m.check(CVodeSetSensParams(m.mem, nullptr, m.p_scale.data(), nullptr), "CVodeSetSensParams");
    m.check(CVodeSensEEtolerances(m.mem), "CVodeSensEEtolerances");
    // The sensitivities stay out of the local error test: the steps are the state's, which cuts
    // the sensitivity run by a third (bench_sensitivities), and the lm Jacobian columns still agree
    // with differences of re-run fits as before (test_table_sensitivities).
    m.check(CVodeSetSensErrCon(m.mem, SUNFALSE), "CVodeSetSensErrCon");
    if (m.settings.method == IntegratorSettings::Method::kAdams) {
      // Adams has no linear solver here: the staggered sensitivity corrector iterates as the state's does.
      m.NLS_sens = SUNNonlinSol_FixedPointSens(m.ns, m.y, kFixedPointAccelerationDepth, m.ctx);
      m.check(CVodeSetNonlinearSolverSensStg(m.mem, m.NLS_sens), "CVodeSetNonlinearSolverSensStg");
    }
  }
  m.initialised = true;
}

void CvodeIntegrator::advanceTo(double t_out, double t_stop, double* x_out) {
  Impl& m = *impl_;
  m.check(CVodeSetStopTime(m.mem, t_stop), "CVodeSetStopTime");
  double t_ret = m.t_now;
  const int flag = CVode(m.mem, t_out, m.y, &t_ret, CV_NORMAL);
  if (m.pending) {
    std::exception_ptr e = m.pending;
    m.pending = nullptr;
    std::rethrow_exception(e);
  }
  if (flag < 0) {
    double t_fail = t_ret;
    CVodeGetCurrentTime(m.mem, &t_fail);
    std::ostringstream s;
    s << "CVODE failed at t = " << t_fail << " s with " << flagName(flag);
    throw IntegrationError(s.str(), t_fail);
  }
  m.t_now = t_ret;
  std::memcpy(x_out, N_VGetArrayPointer(m.y), sizeof(double) * static_cast<std::size_t>(m.n));
  if (m.ns > 0) {
    double t_sens = t_ret;
    m.check(CVodeGetSens(m.mem, &t_sens, m.yS), "CVodeGetSens");
    m.storeSensitivities();
  }
}

void CvodeIntegrator::enableSensitivities(int ns, SensitivityRhs sensitivity_rhs, const std::vector<double>& p_scale) {
  Impl& m = *impl_;
  if (m.initialised) throw std::logic_error("CvodeIntegrator::enableSensitivities after the first restart");
  if (ns <= 0 || static_cast<int>(p_scale.size()) != ns)
    throw std::invalid_argument("CvodeIntegrator::enableSensitivities: need ns > 0 and one scale per parameter");
  for (double v : p_scale)
    if (!(v > 0.0) || !std::isfinite(v)) throw std::invalid_argument("CvodeIntegrator: parameter scales must be > 0");
  m.ns = ns;
  m.sensitivity_rhs = std::move(sensitivity_rhs);
  m.p_scale = p_scale;
  m.s_now.assign(static_cast<std::size_t>(ns) * m.n, 0.0);
}

const std::vector<double>& CvodeIntegrator::sensitivities() const { return impl_->s_now; }

long CvodeIntegrator::rhsEvaluations() const {
  long n = 0;
  CVodeGetNumRhsEvals(impl_->mem, &n);
  return n + impl_->rhs_evals_before_restart;
}

long CvodeIntegrator::steps() const {
  long n = 0;
  CVodeGetNumSteps(impl_->mem, &n);
  return n + impl_->steps_before_restart;
}

double CvodeIntegrator::lastStep() const {
  double h = 0.0;
  CVodeGetLastStep(impl_->mem, &h);
  return h;
}

}  // namespace pds::dynamics
