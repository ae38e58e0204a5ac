#pragma once
// The LQR formation controller (models.md §5): u = −K (x − x_d(t)) in m/s² against a free
// reference relative orbit, ũ = u/k allocated to plate attitudes (§5.1).
#include <memory>

#include "engine/core/controller.h"
#include "engine/formation/allocation.h"
#include "engine/formation/lqr.h"

namespace aeroform {

/// What the LQR design is, for the controller, the summary and the frames.
struct LqrReport {
  double r_x = 0.0, r_yz = 0.0, q = 1.0;
  LqrSolution solution;
  double limit_u1 = 0.0;       // max|p|, in ũ
  double limit_lateral = 0.0;  // max|g1 + g2|, in ũ
  AllocationMode mode = AllocationMode::kThesis;
};

/// Designs the LQR for the orbit and weights.
LqrReport DesignLqr(double omega_rad_s, double r_x, double r_yz, double q, const PlateSurface& surface,
                    AllocationMode mode);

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
