#pragma once
// The LQR formation controller (models.md §5): u = −K (x − x_d(t)) in m/s² against a free
// reference relative orbit, ũ = u/k allocated to plate attitudes (§5.1).
#include <memory>

#include "engine/core/controller.h"
#include "engine/core/relative_model.h"
#include "engine/lqr/allocation.h"
#include "engine/lqr/lqr.h"

namespace aeroform {

/// The initial error statistics and the σ-scale of the no-saturation check (models.md §5.3).
struct SelectionSettings {
  double sigma_x_m = 100.0, sigma_y_m = 10.0, sigma_z_m = 100.0;  // σ_x'0 = −2ω σ_z0, correlated
  double sigma_vy_mps = 0.01, sigma_vz_mps = 0.01;
  double sigma_scale = 1.0;
  double step_s = 10.0;  // covariance samples over the orbit
};

/// The closed loop's covariance over one orbit against the no-saturation cylinder (K-48, K-49).
struct SaturationCheck {
  double ratio_u1 = 0.0;       // max over the orbit of σ-scale·sqrt(P_ũ,11) / limit_u1
  double ratio_lateral = 0.0;  // max of σ-scale·sqrt(λmax(P_ũ,yz)) / limit_lateral
  bool saturates = false;      // either ratio above 1
  double stability_degree_inplane = 0.0;     // −max Re λ of the x, z modes
  double stability_degree_outofplane = 0.0;  // of the y mode
};

/// The initial error covariance of §5.3.
Matrix6d SelectionCovariance(double omega_rad_s, const SelectionSettings& s);

/// What the LQR design is, for the controller, the summary and the frames.
struct LqrReport {
  double r_x = 0.0, r_yz = 0.0, r_z = 0.0, q = 1.0;  // R = diag(r_x, r_yz, r_z)
  RelativeModel plant;  // the design model
  LqrSolution solution;
  double limit_u1 = 0.0;       // max|p|, in ũ
  double limit_lateral = 0.0;  // max|g1 + g2|, in ũ
  AllocationMode mode = AllocationMode::kThesis;
  SaturationCheck saturation;
};

/// Designs the LQR for the plant `plant` (HCW at the orbit's rate ω, or a model with J2) and the
/// weights R = diag(r_diag), Q = q·I; the selection's covariance is HCW's at ω.
LqrReport DesignLqr(const RelativeModel& plant, double omega_rad_s, const Eigen::Vector3d& r_diag, double q, const PlateSurface& surface,
                    AllocationMode mode, double k_mps2, const SelectionSettings& selection = {});

class LqrController final : public Controller {
 public:
  LqrController(std::shared_ptr<const LqrReport> report, const PlateSurface& surface)
      : report_(std::move(report)), allocator_(surface) {}
  std::string_view Name() const override { return "lqr"; }
  ControlCommand Command(const Model& model, const State& state) const override;

 private:
  std::shared_ptr<const LqrReport> report_;
  Allocator allocator_;
};

}  // namespace aeroform
