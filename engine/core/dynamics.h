#pragma once
// The truth model behind the loop when it is not the linear HCW model of §2 (models.md §6).
//
// The loop stays the same: the controller, the slew law and the records see each satellite's
// state in an orbital frame; a Dynamics says what the forces are and moves the satellites.
#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>
#include <string_view>

#include "engine/core/hcw.h"
#include "engine/io/result.h"

namespace aeroform {

struct Model;
struct State;

/// Per-run working memory of a Dynamics (e.g. an integrator's history). A Dynamics must notice
/// when the state it is given is not the one it last left.
class DynamicsWork {
 public:
  virtual ~DynamicsWork() = default;
  /// Working memory for a copy of the state: fresh, and this one forgets its history too, so that
  /// the original and the copy step on alike from the copy on (as MuJoCo's mj_copyData makes a copy
  /// a value; an integrator's history cannot be copied, only both dropped).
  virtual std::shared_ptr<DynamicsWork> Fork() = 0;
};

/// The truth part of a State under a Dynamics. A copy is a value: it steps exactly as the
/// original does from the moment of the copy (they shared one integrator, and drifted 1e-4 m apart).
struct TruthState {
  std::array<Vector6d, 2> x_I;                 // inertial position and velocity, [m, m/s]
  std::array<double, 2> density_kg_m3{};       // air density at each satellite now
  std::array<double, 2> height_m{};            // geodetic height of each satellite now
  std::shared_ptr<DynamicsWork> work;

  TruthState() = default;
  TruthState(const TruthState& other)
      : x_I(other.x_I), density_kg_m3(other.density_kg_m3), height_m(other.height_m),
        work(other.work ? other.work->Fork() : nullptr) {}
  TruthState& operator=(const TruthState& other) {
    if (this != &other) *this = TruthState(other);
    return *this;
  }
  TruthState(TruthState&&) = default;
  TruthState& operator=(TruthState&&) = default;
};

class Dynamics {
 public:
  virtual ~Dynamics() = default;
  virtual std::string_view Name() const = 0;
  /// Fills state.truth and each satellite's x_O from the model's initial conditions.
  virtual void Initialise(const Model& model, State& state) const = 0;
  /// Specific aerodynamic force (plate + body) on satellite `index` in the orbital frame at the
  /// state's instant with the plate normal n_O, m/s^2.
  virtual Eigen::Vector3d AeroForce_O(const Model& model, const State& state, int index,
                                      const Eigen::Vector3d& n_O) const = 0;
  /// Whether the air acts on the satellites at all.
  virtual bool AirActs() const { return true; }
  /// Moves the state one step on, the plate normals in state.sat held in the orbital frame; on
  /// failure the state is not to be used.
  virtual Status Advance(const Model& model, State& state) const = 0;
};

}  // namespace aeroform
