#include "engine/perturbed/cvode.h"

#include <arkode/arkode_erkstep.h>
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <cstdio>
#include <stdexcept>

namespace aeroform {
namespace {

// What both integrators hold: the SUNDIALS context, the state and tolerance vectors, and the
// messages of a failure.
struct SundialsCommon {
  CvodeRhs rhs;
  SUNContext context = nullptr;
  N_Vector y = nullptr, atol = nullptr;
  double t = 0.0;
  sunindextype n = 0;
  std::string error, rhs_error;
  const char* name;

  SundialsCommon(const char* name_in, CvodeRhs rhs_in, double t0, const Eigen::VectorXd& y0, const CvodeSettings& s)
      : rhs(std::move(rhs_in)), t(t0), n(static_cast<sunindextype>(y0.size())), name(name_in) {
    if (SUNContext_Create(nullptr, &context) != 0) throw std::runtime_error("SUNContext_Create failed");
    y = N_VNew_Serial(n, context);
    atol = N_VNew_Serial(n, context);
    if (y == nullptr || atol == nullptr) throw std::runtime_error(std::string(name) + ": out of memory");
    Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(y), n) = y0;
    Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(atol), n) = s.atol;
  }
  SundialsCommon(const SundialsCommon&) = delete;
  SundialsCommon& operator=(const SundialsCommon&) = delete;
  ~SundialsCommon() {
    if (atol != nullptr) N_VDestroy(atol);
    if (y != nullptr) N_VDestroy(y);
    if (context != nullptr) SUNContext_Free(&context);
  }

  static int Rhs(realtype t, N_Vector y, N_Vector ydot, void* self) {
    SundialsCommon& c = *static_cast<SundialsCommon*>(self);
    // a positive return asks for a retry with a smaller step; a model that cannot be evaluated is final
    return c.rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot), c.rhs_error) == 0 ? 0 : -1;
  }

  static void OnError(int code, const char* /*module*/, const char* function, char* message, void* self) {
    SundialsCommon& c = *static_cast<SundialsCommon*>(self);
    c.error = std::string(c.name) + " " + function + " (flag " + std::to_string(code) + "): " + message;
  }

  void Check(int flag, const char* what) const {
    if (flag < 0) throw std::runtime_error(std::string(name) + " set-up failed in " + what + ": " + error);
  }

  // After a failed advance: the model's own reason where it gave one, and the last good time.
  bool Failed(realtype t_reached) {
    if (!rhs_error.empty()) {
      char at[48];
      std::snprintf(at, sizeof at, " (at t = %.9g s)", t_reached);
      error = rhs_error + at;
    }
    t = t_reached;
    return false;
  }

  void Set(double t_s, const Eigen::VectorXd& y_new) {
    Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(y), n) = y_new;
    t = t_s;
  }
};

}  // namespace

struct Cvode::Impl : SundialsCommon {
  SUNNonlinearSolver solver = nullptr;
  void* cvode = nullptr;
  using SundialsCommon::SundialsCommon;
  ~Impl() {
    if (cvode != nullptr) CVodeFree(&cvode);
    if (solver != nullptr) SUNNonlinSolFree(solver);
  }
};

Cvode::Cvode(CvodeRhs rhs, double t0, const Eigen::VectorXd& y0, const CvodeSettings& s)
    : impl_(std::make_unique<Impl>("CVODE", std::move(rhs), t0, y0, s)) {
  Impl& m = *impl_;
  m.cvode = CVodeCreate(CV_ADAMS, m.context);
  if (m.cvode == nullptr) throw std::runtime_error("CVODE: out of memory");
  m.Check(CVodeSetErrHandlerFn(m.cvode, &Impl::OnError, static_cast<SundialsCommon*>(&m)), "CVodeSetErrHandlerFn");
  m.Check(CVodeInit(m.cvode, &Impl::Rhs, t0, m.y), "CVodeInit");
  m.Check(CVodeSetUserData(m.cvode, static_cast<SundialsCommon*>(&m)), "CVodeSetUserData");
  m.Check(CVodeSVtolerances(m.cvode, s.rtol, m.atol), "CVodeSVtolerances");
  m.Check(CVodeSetMaxNumSteps(m.cvode, s.max_steps), "CVodeSetMaxNumSteps");
  // Adams alone fails at the first CVode call (SUNDIALS 6.4: "Setting linear solver solve function
  // failed"): it needs a nonlinear solver, here the fixed-point corrector
  m.solver = SUNNonlinSol_FixedPoint(m.y, 0, m.context);
  if (m.solver == nullptr) throw std::runtime_error("CVODE: out of memory");
  m.Check(CVodeSetNonlinearSolver(m.cvode, m.solver), "CVodeSetNonlinearSolver");
}

Cvode::~Cvode() = default;

bool Cvode::Advance(double t_s) {
  Impl& m = *impl_;
  m.error.clear();
  m.rhs_error.clear();
  realtype t_reached = m.t;
  // on failure the state CVODE returns is its last successful one
  if (CVode(m.cvode, t_s, m.y, &t_reached, CV_NORMAL) < 0) return m.Failed(t_reached);
  m.t = t_s;
  return true;
}

void Cvode::Restart(double t_s, const Eigen::VectorXd& y) {
  Impl& m = *impl_;
  m.Set(t_s, y);
  m.Check(CVodeReInit(m.cvode, t_s, m.y), "CVodeReInit");
}

double Cvode::t() const { return impl_->t; }

Eigen::Map<const Eigen::VectorXd> Cvode::y() const {
  return {N_VGetArrayPointer(impl_->y), impl_->n};
}

const std::string& Cvode::error() const { return impl_->error; }

long Cvode::rhs_evaluations() const {
  long n = 0;
  CVodeGetNumRhsEvals(impl_->cvode, &n);
  return n;
}

struct RungeKutta::Impl : SundialsCommon {
  void* erk = nullptr;
  using SundialsCommon::SundialsCommon;
  ~Impl() {
    if (erk != nullptr) ERKStepFree(&erk);
  }
};

RungeKutta::RungeKutta(CvodeRhs rhs, double t0, const Eigen::VectorXd& y0, const CvodeSettings& s)
    : impl_(std::make_unique<Impl>("ARKODE", std::move(rhs), t0, y0, s)) {
  Impl& m = *impl_;
  m.erk = ERKStepCreate(&Impl::Rhs, t0, m.y, m.context);
  if (m.erk == nullptr) throw std::runtime_error("ARKODE: out of memory");
  m.Check(ERKStepSetErrHandlerFn(m.erk, &Impl::OnError, static_cast<SundialsCommon*>(&m)), "ERKStepSetErrHandlerFn");
  m.Check(ERKStepSetUserData(m.erk, static_cast<SundialsCommon*>(&m)), "ERKStepSetUserData");
  m.Check(ERKStepSetTableNum(m.erk, ARKODE_VERNER_8_5_6), "ERKStepSetTableNum");
  m.Check(ERKStepSVtolerances(m.erk, s.rtol, m.atol), "ERKStepSVtolerances");
  m.Check(ERKStepSetMaxNumSteps(m.erk, s.max_steps), "ERKStepSetMaxNumSteps");
}

RungeKutta::~RungeKutta() = default;

bool RungeKutta::Advance(double t_s) {
  Impl& m = *impl_;
  m.error.clear();
  m.rhs_error.clear();
  // Each interval afresh, its length the first step: continued across stop times, ARKODE 5.4
  // ended a Kepler orbit at 1 s ticks 3.8 mm off, against 0.4 µm this way (rtol 1e-14).
  m.Check(ERKStepSetInitStep(m.erk, t_s - m.t), "ERKStepSetInitStep");
  m.Check(ERKStepReset(m.erk, m.t, m.y), "ERKStepReset");
  m.Check(ERKStepSetStopTime(m.erk, t_s), "ERKStepSetStopTime");
  realtype t_reached = m.t;
  if (ERKStepEvolve(m.erk, t_s, m.y, &t_reached, ARK_NORMAL) < 0) return m.Failed(t_reached);
  m.t = t_s;
  return true;
}

void RungeKutta::Restart(double t_s, const Eigen::VectorXd& y) {
  impl_->Set(t_s, y);
}

double RungeKutta::t() const { return impl_->t; }

Eigen::Map<const Eigen::VectorXd> RungeKutta::y() const {
  return {N_VGetArrayPointer(impl_->y), impl_->n};
}

const std::string& RungeKutta::error() const { return impl_->error; }

long RungeKutta::rhs_evaluations() const {
  long n = 0;
  ERKStepGetNumRhsEvals(impl_->erk, &n);
  return n;
}

}  // namespace aeroform
