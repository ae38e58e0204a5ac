#include "engine/perturbed/perturbed.h"

#include <Eigen/Geometry>
#include <cstdio>

#include "engine/core/sim.h"
#include "engine/perturbed/cvode.h"

namespace aeroform {
namespace {

using Vector12d = Eigen::Matrix<double, 12, 1>;

// The integrator and what it was last left with; a state that does not match restarts it.
struct PerturbedWork final : DynamicsWork {
  std::unique_ptr<OdeIntegrator> integrator;
  const Model* model = nullptr;  // of the current Advance
  std::array<Eigen::Vector3d, 2> n_O_held;
  Vector12d y_end = Vector12d::Constant(kNaN);

  // both the copy and the original start CVODE afresh at their next step, from the same state
  std::shared_ptr<DynamicsWork> Fork() override {
    integrator.reset();
    y_end.setConstant(kNaN);
    return std::make_shared<PerturbedWork>();
  }
};

Vector12d Stack(const std::array<Vector6d, 2>& x) {
  Vector12d y;
  y << x[0], x[1];
  return y;
}

}  // namespace

Eigen::Vector3d AeroAccel(const SatelliteParams& sat, ForceModel force_model, const PlateSurface& surface,
                          const Eigen::Vector3d& n, const Eigen::Vector3d& v_air, double rho) {
  const double v2 = v_air.squaredNorm();
  if (v2 == 0.0) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d e_v = v_air / std::sqrt(v2);
  const double k = rho * v2 * sat.plate_area_m2 / sat.mass_kg;
  const Eigen::Vector3d plate = force_model == ForceModel::kPlate ? PlateForce(n, e_v, k, surface)
                                                                  : PlateDragOnlyForce(n, e_v, k, surface);
  return plate - 0.5 * rho * v2 * sat.body_drag_coefficient * sat.body_area_m2 / sat.mass_kg * e_v;
}

Eigen::Vector3d PerturbedDynamics::AirVelocity_I(const Vector6d& x) const {
  if (!settings_.corotating_atmosphere) return x.tail<3>();
  return x.tail<3>() - Eigen::Vector3d(0.0, 0.0, kEarthRate_rad_s).cross(x.head<3>());
}

InstantAngles PerturbedDynamics::AnglesAt(double t_s) const {
  return InstantAnglesOf(EpochAfter(settings_.epoch, t_s));
}

Result<double> PerturbedDynamics::Atmosphere(const Eigen::Vector3d& r_I, const InstantAngles& at,
                                             double& height_m) const {
  DensityPoint point;
  point.kind = DensityPoint::Kind::kEci;
  point.r_m = r_I;
  const DensityAnswer a = EvaluateDensity(settings_.density, settings_.tables.get(), point, at);
  height_m = a.geodetic.height_m;
  if (!a.result.ok()) return Result<double>::Fail("the density model cannot be evaluated: " + a.result.Message());
  return Result<double>::Of(a.result.value->rho_kg_m3);
}

namespace {

// A satellite's failure, with which satellite it was.
Status OfSatellite(size_t i, const std::string& why) { return Status::Fail("satellite " + std::to_string(i + 1) + ": " + why); }

}  // namespace

Status PerturbedDynamics::Derivative(const Model& model, double t_s, const double* y,
                                     const std::array<Eigen::Vector3d, 2>& n_O, double* ydot) const {
  const Eigen::Map<const Vector12d> x(y);
  const OrbitalFrame frame = OrbitalFrameOf(x.head<6>());
  const InstantAngles at = settings_.aerodynamics ? AnglesAt(t_s) : InstantAngles{};
  for (int i = 0; i < 2; ++i) {
    const Vector6d xi = x.segment<6>(6 * i);
    Eigen::Vector3d a = GravityAccel_I(settings_.gravity, xi.head<3>());
    if (settings_.aerodynamics) {
      double height_m = 0.0;
      const Result<double> rho = Atmosphere(xi.head<3>(), at, height_m);
      if (!rho.ok()) return OfSatellite(static_cast<size_t>(i), rho.Message());
      a += AeroAccel(model.sat[static_cast<size_t>(i)], model.force_model, model.surface,
                     frame.g_OI.transpose() * n_O[static_cast<size_t>(i)], AirVelocity_I(xi), *rho.value);
    }
    Eigen::Map<Vector6d> out(ydot + 6 * i);
    out << xi.tail<3>(), a;
  }
  return {};
}

void PerturbedDynamics::Initialise(const Model& /*model*/, State& state) const {
  TruthState truth;
  truth.x_I = settings_.x0_I;
  const InstantAngles at = AnglesAt(0.0);
  for (size_t i = 0; i < 2; ++i) {
    // a start outside the density model fails at the first step, with its reason
    truth.density_kg_m3[i] = Atmosphere(truth.x_I[i].head<3>(), at, truth.height_m[i]).value.value_or(kNaN);
  }
  truth.work = std::make_shared<PerturbedWork>();
  state.sat[0].x_O.setZero();
  state.sat[1].x_O = RelativeOfInertial(truth.x_I[0], truth.x_I[1]);
  state.truth = std::move(truth);
}

Eigen::Vector3d PerturbedDynamics::AeroForce_O(const Model& model, const State& state, int index,
                                               const Eigen::Vector3d& n_O) const {
  if (!settings_.aerodynamics) return Eigen::Vector3d::Zero();
  const TruthState& truth = *state.truth;
  const size_t i = static_cast<size_t>(index);
  const OrbitalFrame frame = OrbitalFrameOf(truth.x_I[0]);
  const Eigen::Vector3d f_I = AeroAccel(model.sat[i], model.force_model, model.surface,
                                        frame.g_OI.transpose() * n_O, AirVelocity_I(truth.x_I[i]),
                                        truth.density_kg_m3[i]);
  return frame.g_OI * f_I;
}

Status PerturbedDynamics::Advance(const Model& model, State& state) const {
  TruthState& truth = *state.truth;
  auto& work = static_cast<PerturbedWork&>(*truth.work);
  const double t0 = model.TimeOf(state.tick), t1 = model.TimeOf(state.tick + 1);
  const std::array<Eigen::Vector3d, 2> n_O = {state.sat[0].plate.n_O, state.sat[1].plate.n_O};
  const Vector12d y0 = Stack(truth.x_I);
  if (!work.integrator) {
    CvodeSettings cs;
    cs.rtol = settings_.rtol;
    cs.atol.resize(12);
    cs.atol << Eigen::Vector3d::Constant(settings_.atol_m), Eigen::Vector3d::Constant(settings_.atol_mps),
        Eigen::Vector3d::Constant(settings_.atol_m), Eigen::Vector3d::Constant(settings_.atol_mps);
    // the callback reads the normals held over the current step
    PerturbedWork* w = &work;
    CvodeRhs rhs = [this, w](double t, const double* y, double* ydot) {
      return Derivative(*w->model, t, y, w->n_O_held, ydot);
    };
    if (settings_.method == OdeMethod::kRungeKutta) {
      work.integrator = std::make_unique<RungeKutta>(std::move(rhs), t0, y0, cs);
    } else {
      work.integrator = std::make_unique<Cvode>(std::move(rhs), t0, y0, cs);
    }
  } else if (work.integrator->t() != t0 || work.y_end != y0 || (settings_.aerodynamics && work.n_O_held != n_O)) {
    // the right-hand side jumps with the plates (or this is not the state the integrator left)
    work.integrator->Restart(t0, y0);
  }
  work.model = &model;
  work.n_O_held = n_O;
  if (Status advanced = work.integrator->Advance(t1); !advanced.ok()) {
    work.y_end.setConstant(kNaN);
    return advanced;
  }
  work.y_end = work.integrator->y();
  truth.x_I = {work.y_end.head<6>(), work.y_end.tail<6>()};
  const InstantAngles at = AnglesAt(t1);
  for (size_t i = 0; i < 2; ++i) {
    const Result<double> rho = Atmosphere(truth.x_I[i].head<3>(), at, truth.height_m[i]);
    if (!rho.ok() && settings_.aerodynamics) return OfSatellite(i, rho.Message());
    truth.density_kg_m3[i] = rho.value.value_or(kNaN);
  }
  state.sat[0].x_O.setZero();
  state.sat[1].x_O = RelativeOfInertial(truth.x_I[0], truth.x_I[1]);
  return {};
}

}  // namespace aeroform
