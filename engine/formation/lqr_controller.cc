#include "engine/formation/lqr_controller.h"

#include "engine/core/model.h"
#include "engine/core/sim.h"

namespace aeroform {

LqrReport DesignLqr(double omega, double r_x, double r_yz, double q, const PlateSurface& surface,
                    AllocationMode mode) {
  LqrReport r;
  r.r_x = r_x;
  r.r_yz = r_yz;
  r.q = q;
  r.solution = SolveLqr(omega, Vector6d::Constant(q), {r_x, r_yz, r_yz});
  const Allocator a(surface);
  r.limit_u1 = a.LimitU1();
  r.limit_lateral = a.LimitLateral();
  r.mode = mode;
  return r;
}

ControlCommand LqrController::Command(const Model& model, const State& state) const {
  const double t_s = model.TimeOf(state.tick);
  const Vector6d rel = state.sat[1].x_O - state.sat[0].x_O;
  const Vector6d error = rel - HcwFreeMotion(model.reference_c_m, model.orbit.omega_rad_s, t_s);
  const Eigen::Vector3d u_mps2 = -report_->solution.k * error;
  const Eigen::Vector3d u_tilde = u_mps2 / model.sat[0].k_mps2;
  const Allocation a = allocator_.Allocate(u_tilde, report_->mode);
  ControlCommand c;
  c.n_cmd_O = {PlateNormal(a.sat1), PlateNormal(a.sat2)};
  c.u_dem = u_tilde;
  c.du_dem_mps2 = u_mps2;
  c.saturated = a.saturated;
  c.unrealisable = a.unrealisable;
  return c;
}

}  // namespace aeroform
