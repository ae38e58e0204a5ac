#pragma once
// A small owner of one CVODE integrator (SUNDIALS 6): the context, the state vector, the
// fixed-point nonlinear solver for Adams, and the error messages CVODE would print.
#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>

namespace aeroform {

/// Tolerances and limits of one integration.
struct CvodeSettings {
  double rtol = 1e-12;
  Eigen::VectorXd atol;         // per component; same size as the state
  long max_steps = 100000;      // internal steps per Advance
};

/// y' = f(t, y). Returns 0, or non-zero with `error` set when f cannot be evaluated there.
using CvodeRhs = std::function<int(double t, const double* y, double* ydot, std::string& error)>;

class Cvode {
 public:
  /// Adams–Moulton with a fixed-point corrector (non-stiff orbits), started at (t0, y0).
  Cvode(CvodeRhs rhs, double t0, const Eigen::VectorXd& y0, const CvodeSettings& settings);
  ~Cvode();
  Cvode(const Cvode&) = delete;
  Cvode& operator=(const Cvode&) = delete;

  /// The state at t_s, interpolated from CVODE's own steps, which may run past t_s: that is
  /// right until the right-hand side changes, and then Restart begins again at t_s. Stopping
  /// at every t_s instead would cap the steps and hold the order low, and the error per step
  /// would add up over thousands of steps. Returns false with error() set when CVODE fails.
  bool Advance(double t_s);
  /// Restarts at (t_s, y) (where the right-hand side jumped, or from another state).
  void Restart(double t_s, const Eigen::VectorXd& y);

  double t() const;
  Eigen::Map<const Eigen::VectorXd> y() const;
  const std::string& error() const;
  long rhs_evaluations() const;

 private:
  struct Impl;  // the SUNDIALS objects, kept out of this header
  std::unique_ptr<Impl> impl_;
};

}  // namespace aeroform
