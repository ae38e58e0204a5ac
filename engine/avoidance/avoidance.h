#pragma once
// Collision avoidance by differential drag (models.md §4): the free-motion prediction, the
// linear control law (K-14…K-19) and the energy-optimal fixed-end control (K-20…K-33).
//
// In-plane state s = [x, x', z, z'] of the relative motion r2 − r1 in frame O, s' = A s + b u with
// b = [0, B_x, 0, 0] and u = sin α2 − sin α1 ∈ [−1, 1] (models.md §3.1). Times are absolute, in s
// from t = 0 unless the name says otherwise (σ: time since the manoeuvre's start t0).
#include <Eigen/Core>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/hcw.h"

namespace aeroform {

using Vector4d = Eigen::Vector4d;
using Matrix4d = Eigen::Matrix4d;

/// [x, x', z, z'] of a 6-D state [x, y, z, x', y', z'].
Vector4d InPlaneOf(const Vector6d& x_O);

/// The in-plane block of the HCW transition Φ(t).
Matrix4d InPlaneTransition(double omega_rad_s, double t_s);

/// The in-plane block of the system matrix A.
Matrix4d InPlaneSystemMatrix(double omega_rad_s);

/// Responses from rest to an along-track specific force held at 1 m/s² (constant) and growing
/// as σ m/s³ (ramp), σ s after it began: closed forms of (K-15).
Vector4d ConstantForceResponse(double omega_rad_s, double sigma_s);
Vector4d RampForceResponse(double omega_rad_s, double sigma_s);

/// The avoidance problem: the plant, the zone and the start of the manoeuvre.
struct AvoidanceProblem {
  double omega_rad_s = 0.0;
  double period_s = 0.0;
  double b_x_mps2 = 0.0;     // B_x of §3.1 (negative)
  double zone_radius_m = 0.0;
  Vector6d rel0_O = Vector6d::Zero();  // r2 − r1 at t = 0
  double t0_s = 0.0;         // manoeuvre start
  double entry_time_s = 0.0; // T0 of the free motion
  double window_s = 0.0;     // tangency sought in (t0, t0 + window]
};

/// One orbit (or `horizon_s`) of free motion from t = 0 against the zone.
struct FreePrediction {
  bool entered = false;
  double entry_time_s = 0.0;            // T0, the first time x² + z² = R² (when entered)
  double closest_approach_m = 0.0;      // min of sqrt(x² + z²) over the horizon
  double closest_approach_time_s = 0.0;
};
FreePrediction PredictFreeMotion(const Vector6d& rel0_O, double omega_rad_s, double zone_radius_m,
                                 double horizon_s);

/// The state at t = t0 + σ under the linear law u0 (1 − σ/τ) that began at t0 from s(t0).
Vector4d LinearLawState(const AvoidanceProblem& p, const Vector4d& s_t0, double u0, double tau_s,
                        double sigma_s);

/// The tangency conditions (K-16) at the end of the law (u0, T) and their Jacobian in (u0, T).
struct TangencyResidual {
  Eigen::Vector2d f;  // [x² + z² − R², x x' + z z']
  Eigen::Matrix2d jacobian;
  Vector4d s_T;
};
TangencyResidual LinearLawTangency(const AvoidanceProblem& p, double u0, double tangency_time_s);

/// Why a candidate (u0, T) is or is not a physical avoidance manoeuvre.
struct Admissibility {
  bool after_start = false;   // t0 < T ≤ t0 + window
  bool within_limit = false;  // |u0| ≤ 1
  bool from_outside = false;  // the arc stays outside the zone before T
  double min_clearance_m = 0.0;  // of the arc on [t0, T)
  bool ok() const { return after_start && within_limit && from_outside; }
};
Admissibility CheckLinearLaw(const AvoidanceProblem& p, double u0, double tangency_time_s);

/// The linear law's solution (models.md §4.3).
struct LinearLawPlan {
  bool realisable = false;
  double u0 = 0.0;                       // when realisable
  std::optional<double> required_abs_u0; // when not: the smallest |u0| of a root that is
                                         // admissible but for the limit |u0| ≤ 1
  double tangency_time_s = 0.0;          // T
  Vector4d s_T = Vector4d::Zero();       // in-plane tangency state
  double q = 0.0;                        // Q = −∫u² dt = −u0² (T − t0)/3, in s
  std::string solver;                    // "newton" or "root search" (Newton's root was not admissible)
  int newton_iterations = 0;
  int roots_found = 0;                   // by the root search
  std::optional<double> smallest_abs_u0; // the admissible root with the smallest |u0|, if any
};
/// Which admissible root to fly: Newton's from (0, T0) (the thesis' method; the search's smallest
/// |u0| when Newton's is not admissible), or the smallest |u0| of all.
enum class RootChoice {
  kNewton,    // Newton's root from (0, T0) when admissible (the thesis)
  kSmallest,  // the admissible root with the least |u0|
  kOutside,   // of the admissible roots whose coast after the tangency stays out of the zone for
              // an orbit, the least |u0|; Newton's or the smallest when none does
};
/// Where Newton starts (the thesis: u0 = 0 at T0). A re-plan starts from the law it replaces.
struct NewtonStart {
  double u0 = 0.0;
  double tangency_time_s = 0.0;
};
/// With `warm`, Newton starts there and its root, when admissible (and for kOutside staying out),
/// is taken without the root search.
LinearLawPlan PlanLinearLaw(const AvoidanceProblem& p, RootChoice choice = RootChoice::kNewton,
                            const std::optional<NewtonStart>& warm = std::nullopt);

/// The minimum-energy control from s(t0) to s_T in τ = T − t0 (models.md §4.4): u*(σ) =
/// bᵀΦ(τ − σ)ᵀν with ν = W(τ)⁻¹(s_T − Φ(τ)s(t0)) and W the controllability Gramian. u* lies in
/// span{1, σ, cos ωσ, sin ωσ}.
struct OptimalControl {
  double tau_s = 0.0;
  Vector4d nu = Vector4d::Zero();
  double cost_s = 0.0;            // ∫u*² dt = −Q
  double hamiltonian = 0.0;       // H at the end (K-32); dJ/dτ = −H
  double max_abs_u = 0.0;         // sampled
  double min_clearance_m = 0.0;   // of the path on [t0, T), sampled
  bool admissible = false;        // |u*| ≤ 1 and no entry before T
  double U(double omega_rad_s, double b_x_mps2, double sigma_s) const;
};
OptimalControl MinimumEnergyControl(const AvoidanceProblem& p, const Vector4d& s_t0,
                                    const Vector4d& s_T, double tau_s);

/// The controllability Gramian W(τ) = ∫0^τ Φ(r) b bᵀ Φ(r)ᵀ dr of the in-plane plant.
Matrix4d InPlaneGramian(double omega_rad_s, double b_x_mps2, double tau_s);

/// The free-final-time optimum: from the linear law's τ, the nearest root of H(T) = 0 along
/// which J falls; `constrained` when |u*| ≤ 1, no entry or the window stopped it first.
struct FreeTimeOptimum {
  OptimalControl control;
  bool constrained = false;
};
FreeTimeOptimum PlanOptimalFreeTime(const AvoidanceProblem& p, const Vector4d& s_t0,
                                    const Vector4d& s_T, double tau_linear_s);

/// A law as flown, in absolute time: the linear ramp u0 (1 − σ/τ) or a minimum-energy control u*
/// from start_s to end_s, and no control outside.
struct FlownLaw {
  bool flies = false;
  double start_s = 0.0;
  double end_s = 0.0;
  double u0 = 0.0;                       // the ramp's
  std::optional<OptimalControl> optimal; // when set, u* instead of the ramp
  /// The control at t_s.
  double U(double omega_rad_s, double b_x_mps2, double t_s) const;
  /// The mean over the step [t_s, t_s + step_s]: held over the step, it gives the law's impulse,
  /// also where the start or the end falls inside the step.
  double MeanU(double omega_rad_s, double b_x_mps2, double t_s, double step_s) const;
};

/// A law's path sampled over one orbit from its start (the controlled arc, then free motion to the
/// end state s_end), for its closest approach and for drawing.
struct PlanSamples {
  double min_distance_m = 0.0;
  double min_distance_sigma_s = 0.0;  // when, after the start
  bool reenters_zone = false;         // the free motion after the end comes back into the zone
  std::vector<Eigen::Vector3d> path_O;  // every `draw_every`th sample, y from `y_m`
};
PlanSamples SamplePlan(const AvoidanceProblem& p, const Vector4d& s_start, const FlownLaw& law,
                       const Vector4d& s_end, const std::function<double(double sigma_s)>& y_m,
                       int samples = 4800, int draw_every = 20);

/// Everything the avoidance planner found at t = 0, for the controller, summary and frames.
struct AvoidanceReport {
  double zone_radius_m = 0.0;
  double zone_radius_time_s = 0.0;  // where R(t) peaks (covariance zone)
  FreePrediction prediction;
  double lead_orbits = 0.0;
  double start_time_s = 0.0;        // t0 (0 when the lead reaches back before t = 0)
  bool lead_clamped = false;
  std::optional<LinearLawPlan> linear;           // when the free path enters
  std::optional<OptimalControl> optimal_fixed_t;  // to the linear law's end point, same T
  std::optional<FreeTimeOptimum> optimal_free_t;
  bool fly_optimal = false;         // the controller flies the free-T optimum, else the linear law
  double replan_interval_s = 0.0;   // how often the controller re-plans in flight (0: never)
  Vector6d tangency_state_O = Vector6d::Zero();  // 6-D, y from free motion
  // the flown plan over one orbit from t0: its closest approach, and whether the free motion
  // after the tangency comes back into the zone (the method asks only for tangency at T)
  double planned_min_distance_m = 0.0;
  double planned_min_distance_time_s = 0.0;
  bool planned_reenters_zone = false;
  // paths relative to satellite 1 in frame O, for the frames
  std::vector<Eigen::Vector3d> planned_path_O;  // from t0 to the tangency, then one orbit free
  std::optional<Eigen::Vector3d> entry_point_O, start_point_O, tangency_point_O;

  /// The law the plan flies (flies = false when none).
  FlownLaw Law() const;
  /// The planned control at t_s (0 outside the manoeuvre).
  double PlannedU(double omega_rad_s, double b_x_mps2, double t_s) const {
    return Law().U(omega_rad_s, b_x_mps2, t_s);
  }
  /// Whether a manoeuvre is flown.
  bool flies() const { return linear && linear->realisable; }
  /// End of the flown manoeuvre.
  double EndTimeS() const;
};

/// Settings of the planner.
struct AvoidanceSettings {
  double lead_orbits = 0.3;
  bool fly_optimal = false;
  RootChoice root_choice = RootChoice::kNewton;
};

/// Predicts, plans both laws and samples the paths.
AvoidanceReport PlanAvoidance(double omega_rad_s, double period_s, double b_x_mps2,
                              double zone_radius_m, const Vector6d& rel0_O,
                              const AvoidanceSettings& settings);

}  // namespace aeroform
