#pragma once
// The controller interface: from the state at a tick to commanded plate normals.
#include <Eigen/Core>
#include <array>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/plate.h"
#include "engine/core/units.h"

namespace aeroform {

struct Model;
struct State;
struct Snapshot;

/// What a controller keeps between steps (a re-planning controller's current plan). Immutable: a
/// controller that changes it returns a new one with its command, and the state carries it, so
/// a state still determines its command.
class ControllerMemory {
 public:
  virtual ~ControllerMemory() = default;
  /// Adds what the memory has to show to a frame (e.g. the plans made so far).
  virtual void AddToSnapshot(const Model&, double /*t_s*/, Snapshot&) const {}
};

/// What a controller asks for at one tick.
struct ControlCommand {
  std::array<Eigen::Vector3d, 2> n_cmd_O;  // commanded plate normals of satellites 1 and 2
  /// Demanded control before allocation, in the model's u units (NaN: the controller has none).
  Eigen::Vector3d u_dem = Eigen::Vector3d::Constant(kNaN);
  /// The same demand in m/s^2 (NaN: none).
  Eigen::Vector3d du_dem_mps2 = Eigen::Vector3d::Constant(kNaN);
  bool saturated = false;     // demand outside the outer bound of the admissible region
  bool unrealisable = false;  // demand inside its inner gap
  /// A specific force the controller applies with an actuator of its own beside the plates (an
  /// engine, §8), per satellite in frame O, mean over the step; nullopt: none.
  std::array<std::optional<Eigen::Vector3d>, 2> own_accel_O_mps2;
  /// The control as that actuator realises it, in the model's u units (§8: the thrust direction);
  /// nullopt: the control is the force difference the plates realise.
  std::optional<Eigen::Vector3d> u_own;
  /// The controller's memory from this step on (null: unchanged).
  std::shared_ptr<const ControllerMemory> memory;
};

/// A control law. Constant once built (its plan lives in the model, what it learns in flight in
/// the state's ControllerMemory), so `Command` is const and the same state always gives the same
/// command.
class Controller {
 public:
  virtual ~Controller() = default;
  /// Short name for telemetry and frames, e.g. "scripted".
  virtual std::string_view Name() const = 0;
  /// The command at the state's tick. Never fails.
  virtual ControlCommand Command(const Model& model, const State& state) const = 0;
};

/// Holds both plates at fixed commanded angles.
class FixedController final : public Controller {
 public:
  FixedController(std::string_view name, const std::array<PlateAngles, 2>& angles);
  std::string_view Name() const override { return name_; }
  ControlCommand Command(const Model& model, const State& state) const override;

 private:
  std::string name_;  // a copy: the name given may be a temporary
  std::array<Eigen::Vector3d, 2> n_cmd_O_;
};

/// One scripted attitude: at time t_s the plate is commanded to `angles`.
struct Keyframe {
  double t_s = 0.0;
  PlateAngles angles;
};

/// Commands plate angles interpolated linearly in time between keyframes, per satellite; held
/// before the first and after the last; a satellite without keyframes holds its initial attitude.
class ScriptedController final : public Controller {
 public:
  explicit ScriptedController(const std::array<std::vector<Keyframe>, 2>& keyframes);
  std::string_view Name() const override { return "scripted"; }
  ControlCommand Command(const Model& model, const State& state) const override;

  /// The interpolated angles of satellite `index` (0 or 1) at t_s, given its initial attitude.
  PlateAngles AnglesAt(int index, double t_s, const PlateAngles& initial) const;

 private:
  // Where t_s falls among satellite `index`'s (non-empty) keyframes: between lo and hi at
  // fraction s, or on one keyframe (lo == hi) before the first and after the last.
  struct Bracket {
    size_t lo, hi;
    double s;
  };
  Bracket Locate(int index, double t_s) const;
  // The commanded normal at t_s; held segments reuse the keyframe's normal instead of
  // recomputing it.
  Eigen::Vector3d NormalAt(int index, double t_s, const PlateAngles& initial) const;

  std::array<std::vector<Keyframe>, 2> keyframes_;
  std::array<std::vector<Eigen::Vector3d>, 2> normals_;  // PlateNormal of each keyframe
};

}  // namespace aeroform
