#pragma once
// The fixed-step loop on the linear model: State, Step, StepRecord, Snapshot, Run.
//
// One tick: controller → commanded plate normals → slew-limited actual attitudes → forces from
// the actual attitudes → both satellites propagated about O by the exact HCW discretisation with
// the force held over the step.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/boxed.h"
#include "engine/core/controller.h"
#include "engine/core/dynamics.h"
#include "engine/core/hcw.h"
#include "engine/core/model.h"
#include "engine/core/slew.h"
#include "engine/core/units.h"

namespace aeroform {

/// One satellite's mutable state.
struct SatelliteState {
  Vector6d x_O = Vector6d::Zero();          // position and velocity about O, [m, m/s]
  PlateAttitude plate;                      // actual plate attitude
  Eigen::Vector3d n_cmd_O = Eigen::Vector3d::UnitZ();  // last commanded normal
  Eigen::Vector3d f_O = Eigen::Vector3d::Zero();       // aero specific force of the last step, m/s^2
};

/// The small mutable state of a run (MuJoCo's mjData).
struct State {
  int64_t tick = 0;
  std::array<SatelliteState, 2> sat;
  // control of the last step in the model's units (NaN: none yet, or not produced)
  Eigen::Vector3d u = Eigen::Vector3d::Constant(kNaN);
  Eigen::Vector3d u_cmd = Eigen::Vector3d::Constant(kNaN);
  Eigen::Vector3d u_dem = Eigen::Vector3d::Constant(kNaN);
  double control_effort_s = 0.0;  // ∫|u|² dt so far (u in the model's units; the thesis' −Q)
  // the controller's own actuators' force of the last step (ControlCommand::own_accel_O_mps2; 0: none)
  std::array<Eigen::Vector3d, 2> own_accel_O_mps2 = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};

  /// f2 − f1 of the last step: the plates' and the controller's own forces.
  Eigen::Vector3d ForceDifference() const {
    return sat[1].f_O - sat[0].f_O + (own_accel_O_mps2[1] - own_accel_O_mps2[0]);
  }
  std::optional<TruthState> truth;  // under a Dynamics (perturbed model) only
  OptionalBox<State> linear_twin;  // the linear twin's state, when the model has one
  std::shared_ptr<const ControllerMemory> controller_memory;  // null until a controller keeps one
};

/// The forbidden zone at one instant (models.md §4.1): distance in the Oxz plane against R.
struct ZoneStatus {
  double radius_m = 0.0;     // 0: no zone; the radius used for control and violation
  double radius_t_m = 0.0;   // R(t) of a covariance zone (= radius_m for a fixed one)
  double distance_m = 0.0;   // |r| in Oxz when there is a zone, else |r|
  double clearance_m = 0.0;  // distance − radius
  bool violated = false;
};

/// The zone status of a relative position at t_s.
ZoneStatus ZoneOf(const Model& model, const Vector6d& rel_O, double t_s);

/// Whether a step left a usable state.
enum class StepStatus { kOk, kNonFinite, kDynamicsFailed };

/// Everything one step did, for telemetry: the state at the start of the step and the control
/// held over it. Model-specific quantities a model does not produce are NaN.
struct StepRecord {
  int64_t tick = 0;
  double t_s = 0.0;
  std::array<Vector6d, 2> x_O;                 // at t_s
  std::array<Eigen::Vector3d, 2> n_O;          // actual plate normals used over the step
  std::array<Eigen::Vector3d, 2> n_cmd_O;      // commanded normals
  std::array<double, 2> slew_rate_rad_s{};     // |w| of each plate after the step
  Eigen::Vector3d u, u_cmd, u_dem;             // control in the model's units
  Eigen::Vector3d du_mps2, du_cmd_mps2, du_dem_mps2;  // f2 − f1
  bool saturated = false;
  bool unrealisable = false;
  // the perturbed model at t_s (NaN on the linear model)
  std::array<double, 2> density_kg_m3{kNaN, kNaN};
  std::array<double, 2> height_m{kNaN, kNaN};
  std::array<Vector6d, 2> x_I{Vector6d::Constant(kNaN), Vector6d::Constant(kNaN)};  // inertial, [m, m/s]
  // the linear twin at t_s (NaN without one): its relative state and force difference
  Vector6d linear_rel_O = Vector6d::Constant(kNaN);
  Eigen::Vector3d linear_du_mps2 = Eigen::Vector3d::Constant(kNaN);
  StepStatus status = StepStatus::kOk;
  std::string error;  // why, when status is kDynamicsFailed
};

/// The initial state of the model (plates at rest at their initial attitudes).
State InitialState(const Model& model);

/// Advances `state` by one tick. Reads `model` only. Returns what the step did; a state that is
/// no longer finite is reported in `status` (the state is then not to be used further).
StepRecord Step(const Model& model, State& state);

/// Specific aerodynamic force (plate + body) on satellite `index` with plate normal n_O, m/s^2.
Eigen::Vector3d AeroForce(const Model& model, int index, const Eigen::Vector3d& n_O);

/// Control in the model's u units from the force difference f2 − f1 (§3.1: u; §3.2: ũ).
Eigen::Vector3d ControlOfForceDifference(const Model& model, const Eigen::Vector3d& du_mps2);

/// What a controller family shows of itself in a frame: a type of its own folder's, which its view
/// reads back (dynamic_cast).
struct FamilyShown {
  virtual ~FamilyShown() = default;
};

/// A plain picture of one instant for rendering: no engine internals.
struct Snapshot {
  int64_t frame = 0;
  int64_t tick = 0;
  double t_s = 0.0;
  double t_orbits = 0.0;
  std::string_view scene_name;
  std::string_view controller_name;
  struct Satellite {
    Eigen::Vector3d r_O_m, v_O_mps;
    Eigen::Vector3d n_O, n_cmd_O;  // actual and commanded plate normals
    Eigen::Vector3d f_O_mps2;      // aero specific force of the last step
    PlateAngles angles, angles_cmd;
    double slew_rate_rad_s = 0.0;  // |w| of the plate now
  };
  std::array<Satellite, 2> sat;
  Vector6d rel_O = Vector6d::Zero();  // r2 − r1, [m, m/s]
  Eigen::Vector3d du_mps2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d u, u_cmd, u_dem;    // control of the last step, model units (NaN: none)
  double k_mps2 = 0.0;                // ρV²S/m of satellite 1: the scale of the plate forces
  bool air = true;                    // the air acts on the plates (false: aero.enabled = false)
  double control_effort_s = 0.0;      // ∫|u|² dt so far
  double duration_s = 0.0;            // of the whole run
  double period_s = 0.0;              // T_orb
  ZoneStatus zone;
  // the perturbed model (NaN on the linear one): density at and height of each satellite
  std::array<double, 2> density_kg_m3{kNaN, kNaN};
  std::array<double, 2> height_m{kNaN, kNaN};
  double assumed_density_kg_m3 = 0.0;  // what the controller's linear model takes
  std::optional<Vector6d> linear_rel_O;  // the linear twin's relative state now
  // the controller family that adds its own parts to the frame (Feature::Name(); empty: none), and
  // what they draw from, of a type its folder declares (e.g. engine/thrust/feature.h's ThrustShown)
  std::string_view family;
  std::shared_ptr<const FamilyShown> family_state;
  // paths in frame O relative to satellite 1, [m]; empty when the scene has none
  std::vector<Eigen::Vector3d> predicted_free_path;  // one orbit of free motion from now
  std::vector<Eigen::Vector3d> reference_path;       // the whole reference orbit
  std::vector<Eigen::Vector3d> planned_path;         // a controller's plan
  struct EarlierPlan {
    std::vector<Eigen::Vector3d> path;
    double age_s = 0.0;  // since it was replaced
  };
  std::vector<EarlierPlan> earlier_plans;            // plans a re-planning controller replaced, newest first
  std::optional<Eigen::Vector3d> reference_now;      // where the reference is now
  struct Marker {
    Eigen::Vector3d r_O_m;  // relative to satellite 1
    const char* label;      // a literal
  };
  std::vector<Marker> markers;  // named points of a plan, in drawing order

  /// Puts the marker `label` at r_O_m: in its place when there is one, else last.
  void SetMarker(const char* label, const Eigen::Vector3d& r_O_m);
};

/// The snapshot of `state` as frame `frame`.
Snapshot MakeSnapshot(const Model& model, const State& state, int64_t frame);

/// Receives what a run produces, in order.
class RunObserver {
 public:
  virtual ~RunObserver() = default;
  /// Called after every step. Return false to stop the run (e.g. an output failed).
  virtual bool OnStep(const StepRecord&) { return true; }
  /// Called at t = 0 and every frame_interval_steps ticks. Return false to stop the run.
  virtual bool OnFrame(const Snapshot&) { return true; }
  /// Called once with the state the run ended in (also when it stopped early).
  virtual void OnEnd(const State&) {}
};

/// Thrown by a controller to stop the run before the current step, as a signal stops it (Ctrl-C
/// in the Python module): the run ends kStopped with what() as its reason.
class StopRun : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Several observers as one: each sees everything; the run stops when one asks.
class ObserverList final : public RunObserver {
 public:
  explicit ObserverList(std::vector<RunObserver*> observers);  // nulls are skipped
  bool OnStep(const StepRecord& record) override;
  bool OnFrame(const Snapshot& snapshot) override;
  void OnEnd(const State& state) override;

 private:
  std::vector<RunObserver*> observers_;
};

/// How a run ended.
struct RunResult {
  enum class Status { kComplete, kStopped, kNonFinite, kDynamicsFailed, kControllerFailed } status = Status::kComplete;
  std::string error;  // kDynamicsFailed: the truth model's reason; kControllerFailed: the controller's
  State final_state;
  int64_t ticks_done = 0;
  int64_t frames_done = 0;
};

/// Runs the model from its initial state for model.n_ticks steps, feeding `observer`.
/// Snapshots are made only when `frames` is true. A controller that throws (an external one)
/// ends the run as kControllerFailed at the state before that step; everything observed stays.
RunResult Run(const Model& model, RunObserver& observer, bool frames);

}  // namespace aeroform
