#include "engine/perturbed/cvode.h"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <cstdio>
#include <stdexcept>

namespace aeroform {

struct Cvode::Impl {
  CvodeRhs rhs;
  SUNContext context = nullptr;
  N_Vector y = nullptr, atol = nullptr;
  SUNNonlinearSolver solver = nullptr;
  void* cvode = nullptr;
  double t = 0.0;
  sunindextype n = 0;
  std::string error, rhs_error;

  ~Impl() {
    if (cvode != nullptr) CVodeFree(&cvode);
    if (solver != nullptr) SUNNonlinSolFree(solver);
    if (atol != nullptr) N_VDestroy(atol);
    if (y != nullptr) N_VDestroy(y);
    if (context != nullptr) SUNContext_Free(&context);
  }

  static int Rhs(realtype t, N_Vector y, N_Vector ydot, void* self) {
    Impl& impl = *static_cast<Impl*>(self);
    // CVODE retries a step on a positive return; a model that cannot be evaluated is final
    return impl.rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot), impl.rhs_error) == 0 ? 0 : -1;
  }

  static void OnError(int code, const char* /*module*/, const char* function, char* message, void* self) {
    Impl& impl = *static_cast<Impl*>(self);
    impl.error = std::string("CVODE ") + function + " (flag " + std::to_string(code) + "): " + message;
  }

  void Check(int flag, const char* what) const {
    if (flag < 0) throw std::runtime_error(std::string("CVODE set-up failed in ") + what + ": " + error);
  }
};

Cvode::Cvode(CvodeRhs rhs, double t0, const Eigen::VectorXd& y0, const CvodeSettings& s)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.rhs = std::move(rhs);
  m.n = static_cast<sunindextype>(y0.size());
  m.t = t0;
  if (SUNContext_Create(nullptr, &m.context) != 0) throw std::runtime_error("SUNContext_Create failed");
  m.y = N_VNew_Serial(m.n, m.context);
  m.atol = N_VNew_Serial(m.n, m.context);
  m.cvode = CVodeCreate(CV_ADAMS, m.context);
  if (m.y == nullptr || m.atol == nullptr || m.cvode == nullptr) throw std::runtime_error("CVODE: out of memory");
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(m.y), m.n) = y0;
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(m.atol), m.n) = s.atol;
  m.Check(CVodeSetErrHandlerFn(m.cvode, &Impl::OnError, &m), "CVodeSetErrHandlerFn");
  m.Check(CVodeInit(m.cvode, &Impl::Rhs, t0, m.y), "CVodeInit");
  m.Check(CVodeSetUserData(m.cvode, &m), "CVodeSetUserData");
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
  const int flag = CVode(m.cvode, t_s, m.y, &t_reached, CV_NORMAL);
  if (flag < 0) {
    if (!m.rhs_error.empty()) {
      char at[48];
      std::snprintf(at, sizeof at, " (at t = %.9g s)", t_reached);
      m.error = m.rhs_error + at;
    }
    // the state CVODE returns on failure is its last successful one
    m.t = t_reached;
    return false;
  }
  m.t = t_s;
  return true;
}

void Cvode::Restart(double t_s, const Eigen::VectorXd& y) {
  Impl& m = *impl_;
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(m.y), m.n) = y;
  m.t = t_s;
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

}  // namespace aeroform
