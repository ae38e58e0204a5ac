#pragma once
// The perturbed truth model (models.md §6): both satellites in inertial axes under gravity with
// J2 and the aerodynamic force from their actual plate attitudes and the local density,
// integrated between control ticks with the plates held in satellite 1's orbital frame.
#include <array>
#include <memory>

#include "engine/atmosphere/density.h"
#include "engine/core/dynamics.h"
#include "engine/core/model.h"
#include "engine/perturbed/orbit.h"

namespace aeroform {

/// How the truth is integrated between ticks (models.md §6).
enum class OdeMethod {
  kAdams,       // CVODE: long steps across ticks while the right-hand side holds
  kRungeKutta,  // ARKODE: tick by tick, no history to lose where the plates move
};

/// Everything the truth needs beyond the Model.
struct PerturbedSettings {
  OdeMethod method = OdeMethod::kAdams;
  GravityParams gravity;
  bool aerodynamics = true;           // false: gravity only
  bool corotating_atmosphere = false; // the air turns with the Earth (the thesis: at rest)
  DensitySettings density;
  std::shared_ptr<const Gost2004Tables> tables;  // for the GOST model
  Epoch epoch;                        // of t = 0
  double rtol = 1e-14;
  double atol_m = 1e-7;
  double atol_mps = 1e-10;
  std::array<Vector6d, 2> x0_I;       // initial inertial states
};

/// Specific aerodynamic force on a satellite (plate of normal n_I, either side, and body) in
/// air of density ρ moving at v_air_I relative to it, m/s^2, in the axes of its arguments.
Eigen::Vector3d AeroAccel(const SatelliteParams& sat, ForceModel force_model, const PlateSurface& surface,
                          const Eigen::Vector3d& n, const Eigen::Vector3d& v_air_mps, double rho_kg_m3);

class PerturbedDynamics final : public Dynamics {
 public:
  explicit PerturbedDynamics(PerturbedSettings settings) : settings_(std::move(settings)) {}
  std::string_view Name() const override { return "perturbed"; }
  void Initialise(const Model& model, State& state) const override;
  Eigen::Vector3d AeroForce_O(const Model& model, const State& state, int index,
                              const Eigen::Vector3d& n_O) const override;
  Status Advance(const Model& model, State& state) const override;
  bool AirActs() const override { return settings_.aerodynamics; }

  const PerturbedSettings& settings() const { return settings_; }

  /// Velocity of satellite state x_I relative to the air.
  Eigen::Vector3d AirVelocity_I(const Vector6d& x_I) const;
  /// The density's angles at time t_s after the epoch, shared by both satellites.
  InstantAngles AnglesAt(double t_s) const;
  /// Density at r_I at the instant `at`, kg/m^3, and its geodetic height into `height_m`; fails
  /// where the model does not reach.
  Result<double> Atmosphere(const Eigen::Vector3d& r_I_m, const InstantAngles& at, double& height_m) const;
  /// y' of both satellites' 12-D state with the plate normals n_O held in satellite 1's frame.
  Status Derivative(const Model& model, double t_s, const double* y, const std::array<Eigen::Vector3d, 2>& n_O,
                    double* ydot) const;

 private:
  PerturbedSettings settings_;
};

}  // namespace aeroform
