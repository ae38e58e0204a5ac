#include "engine/perturbed/cvode.h"

#include <arkode/arkode_erkstep.h>
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <cstdio>
#include <stdexcept>

namespace aeroform {

// What both integrators hold: the SUNDIALS context, the state and tolerance vectors, and the
// messages of a failure.
struct OdeIntegrator::Common {
  CvodeRhs rhs;
  SUNContext context = nullptr;
  N_Vector y = nullptr, atol = nullptr;
  double t = 0.0;
  sunindextype n = 0;
  std::string error, rhs_error;
  const char* name;

  Common(const char* name_in, CvodeRhs rhs_in, double t0, const Eigen::VectorXd& y0, const CvodeSettings& s)
      : rhs(std::move(rhs_in)), t(t0), n(static_cast<sunindextype>(y0.size())), name(name_in) {
    if (SUNContext_Create(nullptr, &context) != 0) throw std::runtime_error("SUNContext_Create failed");
    y = N_VNew_Serial(n, context);
    atol = N_VNew_Serial(n, context);
    if (y == nullptr || atol == nullptr) throw std::runtime_error(std::string(name) + ": out of memory");
    Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(y), n) = y0;
    Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(atol), n) = s.atol;
  }
  Common(const Common&) = delete;
  Common& operator=(const Common&) = delete;
  ~Common() {
    if (atol != nullptr) N_VDestroy(atol);
    if (y != nullptr) N_VDestroy(y);
    if (context != nullptr) SUNContext_Free(&context);
  }

  static int Rhs(realtype t, N_Vector y, N_Vector ydot, void* self) {
    Common& c = *static_cast<Common*>(self);
    // a positive return asks for a retry with a smaller step; a model that cannot be evaluated is final
    const Status evaluated = c.rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
    if (evaluated.ok()) return 0;
    c.rhs_error = evaluated.Message();
    return -1;
  }

  static void OnError(int code, const char* /*module*/, const char* function, char* message, void* self) {
    Common& c = *static_cast<Common*>(self);
    c.error = std::string(c.name) + " " + function + " (flag " + std::to_string(code) + "): " + message;
  }

  void Check(int flag, const char* what) const {
    if (flag < 0) throw std::runtime_error(std::string(name) + " set-up failed in " + what + ": " + error);
  }

  void Clear() {
    error.clear();
    rhs_error.clear();
  }

  // After a failed advance: the model's own reason where it gave one, and the last good time.
  Status Failed(realtype t_reached) {
    if (!rhs_error.empty()) {
      char at[48];
      std::snprintf(at, sizeof at, " (at t = %.9g s)", t_reached);
      error = rhs_error + at;
    }
    t = t_reached;
    return Status::Fail(error);
  }

  void Set(double t_s, const Eigen::VectorXd& y_new) {
    Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(y), n) = y_new;
    t = t_s;
  }
};

OdeIntegrator::OdeIntegrator(std::unique_ptr<Common> common) : common_(std::move(common)) {}
OdeIntegrator::~OdeIntegrator() = default;
double OdeIntegrator::t() const { return common_->t; }
Eigen::Map<const Eigen::VectorXd> OdeIntegrator::y() const { return {N_VGetArrayPointer(common_->y), common_->n}; }

struct Cvode::Impl {
  SUNNonlinearSolver solver = nullptr;
  void* cvode = nullptr;
  ~Impl() {
    if (cvode != nullptr) CVodeFree(&cvode);
    if (solver != nullptr) SUNNonlinSolFree(solver);
  }
};

Cvode::Cvode(CvodeRhs rhs, double t0, const Eigen::VectorXd& y0, const CvodeSettings& s)
    : OdeIntegrator(std::make_unique<Common>("CVODE", std::move(rhs), t0, y0, s)), impl_(std::make_unique<Impl>()) {
  Common& c = *common_;
  Impl& m = *impl_;
  m.cvode = CVodeCreate(CV_ADAMS, c.context);
  if (m.cvode == nullptr) throw std::runtime_error("CVODE: out of memory");
  c.Check(CVodeSetErrHandlerFn(m.cvode, &Common::OnError, &c), "CVodeSetErrHandlerFn");
  c.Check(CVodeInit(m.cvode, &Common::Rhs, t0, c.y), "CVodeInit");
  c.Check(CVodeSetUserData(m.cvode, &c), "CVodeSetUserData");
  c.Check(CVodeSVtolerances(m.cvode, s.rtol, c.atol), "CVodeSVtolerances");
  c.Check(CVodeSetMaxNumSteps(m.cvode, s.max_steps), "CVodeSetMaxNumSteps");
  // Adams alone fails at the first CVode call (SUNDIALS 6.4: "Setting linear solver solve function
  // failed"): it needs a nonlinear solver, here the fixed-point corrector
  m.solver = SUNNonlinSol_FixedPoint(c.y, 0, c.context);
  if (m.solver == nullptr) throw std::runtime_error("CVODE: out of memory");
  c.Check(CVodeSetNonlinearSolver(m.cvode, m.solver), "CVodeSetNonlinearSolver");
}

Cvode::~Cvode() = default;

Status Cvode::Advance(double t_s) {
  Common& c = *common_;
  c.Clear();
  realtype t_reached = c.t;
  // on failure the state CVODE returns is its last successful one
  if (CVode(impl_->cvode, t_s, c.y, &t_reached, CV_NORMAL) < 0) return c.Failed(t_reached);
  c.t = t_s;
  return {};
}

void Cvode::Restart(double t_s, const Eigen::VectorXd& y) {
  common_->Set(t_s, y);
  common_->Check(CVodeReInit(impl_->cvode, t_s, common_->y), "CVodeReInit");
}

long Cvode::rhs_evaluations() const {
  long n = 0;
  CVodeGetNumRhsEvals(impl_->cvode, &n);
  return n;
}

RungeKutta::RungeKutta(CvodeRhs rhs, double t0, const Eigen::VectorXd& y0, const CvodeSettings& s)
    : OdeIntegrator(std::make_unique<Common>("ARKODE", std::move(rhs), t0, y0, s)) {
  Common& c = *common_;
  erk_ = ERKStepCreate(&Common::Rhs, t0, c.y, c.context);
  if (erk_ == nullptr) throw std::runtime_error("ARKODE: out of memory");
  c.Check(ERKStepSetErrHandlerFn(erk_, &Common::OnError, &c), "ERKStepSetErrHandlerFn");
  c.Check(ERKStepSetUserData(erk_, &c), "ERKStepSetUserData");
  c.Check(ERKStepSetTableNum(erk_, ARKODE_VERNER_8_5_6), "ERKStepSetTableNum");
  c.Check(ERKStepSVtolerances(erk_, s.rtol, c.atol), "ERKStepSVtolerances");
  c.Check(ERKStepSetMaxNumSteps(erk_, s.max_steps), "ERKStepSetMaxNumSteps");
  // Each tick ends on its stop time, where ARKODE still evaluates its interpolant. The default
  // (Hermite, degree 5) needs the derivative at the step's end: 12 evaluations a tick instead of 8.
  // Degree 1 needs none, and at the step's end it is the step's solution (telemetry byte-identical).
  c.Check(ERKStepSetInterpolantDegree(erk_, 1), "ERKStepSetInterpolantDegree");
}

RungeKutta::~RungeKutta() {
  if (erk_ != nullptr) ERKStepFree(&erk_);
}

Status RungeKutta::Advance(double t_s) {
  Common& c = *common_;
  c.Clear();
  // Each interval afresh, its length the first step: continued across stop times, ARKODE 5.4
  // ended a Kepler orbit at 1 s ticks 3.8 mm off, against 0.4 µm this way (rtol 1e-14).
  c.Check(ERKStepSetInitStep(erk_, t_s - c.t), "ERKStepSetInitStep");
  c.Check(ERKStepReset(erk_, c.t, c.y), "ERKStepReset");
  c.Check(ERKStepSetStopTime(erk_, t_s), "ERKStepSetStopTime");
  realtype t_reached = c.t;
  if (ERKStepEvolve(erk_, t_s, c.y, &t_reached, ARK_NORMAL) < 0) return c.Failed(t_reached);
  c.t = t_s;
  return {};
}

void RungeKutta::Restart(double t_s, const Eigen::VectorXd& y) { common_->Set(t_s, y); }

long RungeKutta::rhs_evaluations() const {
  long n = 0;
  ERKStepGetNumRhsEvals(erk_, &n);
  return n;
}

}  // namespace aeroform
