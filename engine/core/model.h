#pragma once
// The compiled, constant model of a run (MuJoCo's mjModel): everything derived once from a scene.
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>
#include <string>

#include "engine/core/feature.h"
#include "engine/core/hcw.h"
#include "engine/core/plate.h"
#include "engine/core/relative_model.h"
#include "engine/core/slew.h"

namespace aeroform {

class Controller;
class Dynamics;

/// Which aerodynamic force acts on the plates (models.md §3).
enum class ForceModel {
  kPlate,     // (K-6): drag and lift, u = ũ = (f2 − f1)/k
  kDragOnly,  // §3.1: first term only, u = sin α2 − sin α1
};

/// The circular reference orbit of O (models.md §1).
struct OrbitParams {
  double mu_m3_s2 = 0.0;        // gravitational parameter
  double r0_m = 0.0;            // orbit radius
  double omega_rad_s = 0.0;     // orbital rate
  double period_s = 0.0;        // T_orb
  double flow_speed_mps = 0.0;  // V, speed of the oncoming flow
};

/// One satellite: mass properties, aerodynamic constants and its plate's slew limits.
struct SatelliteParams {
  double mass_kg = 0.0;
  double plate_area_m2 = 0.0;
  double body_area_m2 = 0.0;
  double body_drag_coefficient = 0.0;
  double k_mps2 = 0.0;           // ρV²S/m of the plate
  double body_accel_mps2 = 0.0;  // ½ρV²C_D S0/m, along −x
  SlewLimits slew;
  PlateAngles plate0;            // initial attitude (at rest)
};

/// Everything constant over a run. Built by the scene compiler; `Step` reads it only.
struct Model {
  std::string name;                      // scene name
  OrbitParams orbit;
  ForceModel force_model = ForceModel::kPlate;
  double density_kg_m3 = 0.0;
  PlateSurface surface;
  std::array<SatelliteParams, 2> sat;    // index 0 is satellite 1
  std::array<Vector6d, 2> x0_O = {Vector6d::Zero(), Vector6d::Zero()};  // initial states about O, [m, m/s]
  double step_s = 1.0;                   // control and physics step
  int64_t frame_interval_steps = 10;
  int64_t n_ticks = 0;                   // steps in the run
  Matrix6d phi_step = Matrix6d::Identity();    // HCW transition over one step
  Matrix63d gamma_step = Matrix63d::Zero();    // HCW force input over one step
  double b_x_mps2 = 0.0;                 // B_x = −ρCV²S/m of §3.1 (satellite 1)
  double zone_radius_m = 0.0;            // forbidden zone in Oxz around satellite 1; 0: none
  double zone_tolerance_m = 1e-3;        // violated when the clearance < −tolerance
  // a zone from the navigation covariance (§4.1): R(t) = χ·sqrt(λ_max(P_xz(t))); χ = 0: fixed R
  double zone_chi = 0.0;
  double zone_radius_time_s = 0.0;  // where R(t) peaks over the horizon (covariance zone)
  Matrix6d zone_p0 = Matrix6d::Zero();
  bool has_reference = false;            // a reference relative orbit to draw
  Vector6d reference_c_m = Vector6d::Zero();  // its HCW constants
  // the dynamics the reference is a free motion of, where it is not HCW at the orbit's rate
  // (controller.lqr.design_model = "j2_mean": docs/methods.md, "A design model with J2")
  std::optional<RelativeModel> reference_model;
  std::shared_ptr<const Controller> controller;
  // the truth model (models.md §6); null: the linear HCW model of §2 about O
  std::shared_ptr<const Dynamics> dynamics;
  // the same scene on the linear model with the constant density, flown alongside for comparison
  std::shared_ptr<const Model> linear_twin;
  // the controller family's plan or design (engine/core/feature.h); null: a plain controller
  std::shared_ptr<const Feature> feature;
  bool require_no_zone_violation = false;  // run.require_no_zone_violation
  double plate_travel_after_s = 0.0;       // run.plate_travel_after_s: also report the plates' motion after it

  /// The reference relative orbit's state at t_s.
  Vector6d ReferenceAt(double t_s) const {
    return reference_model ? reference_model->FreeMotion(reference_c_m, t_s)
                           : HcwFreeMotion(reference_c_m, orbit.omega_rad_s, t_s);
  }
  /// Time of tick `tick` in s.
  double TimeOf(int64_t tick) const { return static_cast<double>(tick) * step_s; }
  /// Number of frames a full run renders (frame i at tick i·frame_interval_steps).
  int64_t FrameCount() const { return n_ticks / frame_interval_steps + 1; }
  /// The feature as its own type, or null when the model has another or none.
  template <class T>
  const T* FeatureAs() const {
    return dynamic_cast<const T*>(feature.get());
  }
  /// The report of a ReportFeature `F`, or null when the model has another feature or none.
  template <class F>
  const auto* ReportOf() const {
    const F* f = FeatureAs<F>();
    return f ? &f->report() : nullptr;
  }
};

}  // namespace aeroform
