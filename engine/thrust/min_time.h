#pragma once
// Minimum-time transfer to the origin of the dimensionless [C] system with |u| ≤ 1 (models.md §8).
//
// The problem is linear with a ball of controls, so the extremal that reaches the target is
// unique and certifiable. X0 lies in the set C(T) = {∫₀ᵀ Φ(−s) B w(s) ds : |w| ≤ 1} of states that
// reach the origin by T, whose support function is h(η, T) = ∫₀ᵀ |Bᵀ Φ(−s)ᵀ η| ds. For a direction
// η the hyperplane of C(T) normal to η passes X0 at the T(η) where h(η, T) = ηᵀX0, and the
// minimum time is the largest of these (Neustadt): an ascent over directions gives the basin,
// and Newton on x(η, T) = X0 with |η| = 1 (the shooting equations in integral form) converges
// in it. An independent integration of state and costate then verifies the solution.
#include <string>
#include <vector>

#include "engine/thrust/model.h"

namespace aeroform {

/// Which problem: all six variables (joint), the in-plane four with β = 0 (the sequential
/// scheme's longitudinal stage) or the lateral two with β = ±90° (its lateral stage).
enum class ThrustStage { kJoint, kLongitudinal, kLateral };

struct MinTimeSolution {
  bool ok = false;
  std::string message;          // why not, when not ok
  double t_f = 0.0;             // dimensionless minimum time
  ThrustState psi0 = ThrustState::Zero();  // initial costates, H ≡ 0 (zero outside the stage)
  int ascent_iterations = 0;
  int newton_iterations = 0;
  double t_f_last_step = 0.0;   // |Δt_f| of Newton's last step
  // verification by RK4 of the state and the costate ODEs, independent of the closed forms
  double final_residual = 0.0;        // |X(t_f)| of the stage's variables
  double max_abs_hamiltonian = 0.0;   // max |H| along the trajectory
  double max_thrust_law_error = 0.0;  // max |u − Bᵀψ/|Bᵀψ|| with ψ integrated
  double max_turn_rate_deg = 0.0;     // max |du/dt̄| of the thrust direction, deg per unit time
};

/// Solves the stage's minimum-time problem from x0 (only the stage's variables are driven to zero).
MinTimeSolution SolveMinTime(ThrustStage stage, const ThrustState& x0);

/// The optimal thrust direction (u_T, u_S, u_W) at t̄ ∈ [0, t_f] of a solution: Bᵀψ/|Bᵀψ|.
Eigen::Vector3d ThrustControlAt(ThrustStage stage, const ThrustState& psi0, double t);

/// Both schemes of [C] from x0: joint, and sequential = longitudinal then lateral (the lateral
/// state turns freely during the longitudinal stage).
struct ThrustSolutions {
  MinTimeSolution joint, longitudinal, lateral;
  ThrustState lateral_start = ThrustState::Zero();  // the state when the lateral stage begins
  double t_sequential() const { return longitudinal.t_f + lateral.t_f; }
  bool ok() const { return joint.ok && longitudinal.ok && lateral.ok; }
};
ThrustSolutions SolveBothSchemes(const ThrustState& x0);

}  // namespace aeroform
