#pragma once
// Small owners of SUNDIALS 6 integrators behind one interface: CVODE's Adams method, and ARKODE's
// explicit Runge–Kutta (ERKStep); each keeps its context, state vector and error messages.
#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>

#include "engine/io/result.h"

namespace aeroform {

/// Tolerances and limits of one integration.
struct CvodeSettings {
  double rtol = 1e-12;
  Eigen::VectorXd atol;         // per component; same size as the state
  long max_steps = 100000;      // internal steps per Advance
};

/// y' = f(t, y), into ydot; fails where f cannot be evaluated.
using CvodeRhs = std::function<Status(double t, const double* y, double* ydot)>;

/// One integration from (t0, y0), advanced to successive times.
class OdeIntegrator {
 public:
  virtual ~OdeIntegrator();
  OdeIntegrator(const OdeIntegrator&) = delete;
  OdeIntegrator& operator=(const OdeIntegrator&) = delete;

  /// The state at t_s; fails with the integrator's (or the right-hand side's) reason.
  virtual Status Advance(double t_s) = 0;
  /// Restarts at (t_s, y) (where the right-hand side jumped, or from another state).
  virtual void Restart(double t_s, const Eigen::VectorXd& y) = 0;
  virtual long rhs_evaluations() const = 0;

  double t() const;
  Eigen::Map<const Eigen::VectorXd> y() const;

  struct Common;  // the SUNDIALS context, the state vector and the messages (cvode.cc)

 protected:
  explicit OdeIntegrator(std::unique_ptr<Common> common);
  std::unique_ptr<Common> common_;
};

class Cvode final : public OdeIntegrator {
 public:
  /// Adams–Moulton with a fixed-point corrector (non-stiff orbits), started at (t0, y0).
  Cvode(CvodeRhs rhs, double t0, const Eigen::VectorXd& y0, const CvodeSettings& settings);
  ~Cvode() override;

  /// The state at t_s, interpolated from CVODE's own steps, which may run past t_s: that is
  /// right until the right-hand side changes, and then Restart begins again at t_s. Stopping
  /// at every t_s instead would cap the steps and hold the order low, and the error per step
  /// would add up over thousands of steps. A restart begins again at first order with small
  /// steps: where the right-hand side jumps at every t_s, RungeKutta is the cheaper choice.
  Status Advance(double t_s) override;
  void Restart(double t_s, const Eigen::VectorXd& y) override;
  long rhs_evaluations() const override;

 private:
  struct Impl;  // CVODE's own objects, freed before the common ones
  std::unique_ptr<Impl> impl_;
};

/// Verner's 6(5) explicit Runge–Kutta pair (ARKODE ERKStep), each Advance a fresh integration
/// from t() to t_s: it keeps no history, so a right-hand side that jumps at every t_s costs it
/// nothing. For long smooth stretches Cvode is the cheaper.
class RungeKutta final : public OdeIntegrator {
 public:
  RungeKutta(CvodeRhs rhs, double t0, const Eigen::VectorXd& y0, const CvodeSettings& settings);
  ~RungeKutta() override;

  Status Advance(double t_s) override;
  void Restart(double t_s, const Eigen::VectorXd& y) override;
  long rhs_evaluations() const override;

 private:
  void* erk_ = nullptr;  // ARKODE's memory
};

}  // namespace aeroform
