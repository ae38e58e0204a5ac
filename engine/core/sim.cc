#include "engine/core/sim.h"

#include <stdexcept>

#include "engine/core/zone.h"

#include <cmath>
#include <limits>

namespace aeroform {
namespace {

// e_v: the satellites move along +x through air at rest, so the flow comes from +x
const Eigen::Vector3d kFlow_O = Eigen::Vector3d::UnitX();

}  // namespace

Eigen::Vector3d AeroForce(const Model& model, int index, const Eigen::Vector3d& n_O) {
  const SatelliteParams& s = model.sat[static_cast<size_t>(index)];
  const Eigen::Vector3d plate =
      model.force_model == ForceModel::kPlate
          ? PlateForce(n_O, kFlow_O, s.k_mps2, model.surface)
          : PlateDragOnlyForce(n_O, kFlow_O, s.k_mps2, model.surface);
  return plate - s.body_accel_mps2 * kFlow_O;
}

Eigen::Vector3d ControlOfForceDifference(const Model& model, const Eigen::Vector3d& du) {
  // + 0.0: no force is u = 0, not −0 (B_x < 0)
  if (model.force_model == ForceModel::kDragOnly) return {du.x() / model.b_x_mps2 + 0.0, kNaN, kNaN};
  return du / model.sat[0].k_mps2;
}

namespace {

// The aerodynamic force on satellite `index` with plate normal n_O at the state's instant.
Eigen::Vector3d ForceAt(const Model& model, const State& state, size_t index, const Eigen::Vector3d& n_O) {
  const int i = static_cast<int>(index);
  return model.dynamics ? model.dynamics->AeroForce_O(model, state, i, n_O) : AeroForce(model, i, n_O);
}

}  // namespace

State InitialState(const Model& model) {
  State state;
  for (size_t i = 0; i < 2; ++i) {
    SatelliteState& s = state.sat[i];
    s.x_O = model.x0_O[i];
    s.plate.n_O = PlateNormal(model.sat[i].plate0);
    s.plate.w_rad_s_O.setZero();
    s.n_cmd_O = s.plate.n_O;
  }
  if (model.dynamics) model.dynamics->Initialise(model, state);
  for (size_t i = 0; i < 2; ++i) state.sat[i].f_O = ForceAt(model, state, i, state.sat[i].plate.n_O);
  if (model.linear_twin) state.linear_twin.emplace(InitialState(*model.linear_twin));
  return state;
}

ZoneStatus ZoneOf(const Model& model, const Vector6d& rel, double t_s) {
  ZoneStatus z;
  z.radius_m = model.zone_radius_m;
  z.radius_t_m = model.zone_chi > 0.0
                     ? ZoneRadius(PropagateCovariance(model.zone_p0, model.orbit.omega_rad_s, t_s),
                                  model.zone_chi)
                     : z.radius_m;
  z.distance_m = z.radius_m > 0.0 ? std::hypot(rel.x(), rel.z()) : rel.head<3>().norm();
  z.clearance_m = z.distance_m - z.radius_m;
  z.violated = z.radius_m > 0.0 && z.clearance_m < -model.zone_tolerance_m;
  return z;
}

namespace {

// Each plate slewed toward its command and the forces on it; returns the forces the commanded
// plates would give.
std::array<Eigen::Vector3d, 2> SlewAndForces(const Model& model, const ControlCommand& cmd, State& state,
                                             StepRecord& rec) {
  std::array<Eigen::Vector3d, 2> f_cmd_O;
  for (size_t i = 0; i < 2; ++i) {
    SatelliteState& s = state.sat[i];
    rec.x_O[i] = s.x_O;
    rec.n_cmd_O[i] = cmd.n_cmd_O[i];
    SlewStep(model.sat[i].slew, cmd.n_cmd_O[i], model.step_s, s.plate);
    s.n_cmd_O = cmd.n_cmd_O[i];
    s.f_O = ForceAt(model, state, i, s.plate.n_O);
    // a plate that sits on its command gives the commanded force (either side is the same plate)
    const bool on_command = s.plate.n_O == cmd.n_cmd_O[i] || s.plate.n_O == -cmd.n_cmd_O[i];
    f_cmd_O[i] = on_command ? s.f_O : ForceAt(model, state, i, cmd.n_cmd_O[i]);
    rec.n_O[i] = s.plate.n_O;
    rec.slew_rate_rad_s[i] = s.plate.w_rad_s_O.norm();
  }
  return f_cmd_O;
}

// The step's control, realised, commanded and demanded, into the record and the state.
void RecordControl(const Model& model, const ControlCommand& cmd, const std::array<Eigen::Vector3d, 2>& f_cmd_O,
                   State& state, StepRecord& rec) {
  rec.du_mps2 = state.ForceDifference();
  rec.du_cmd_mps2 = f_cmd_O[1] - f_cmd_O[0] + (state.own_accel_O_mps2[1] - state.own_accel_O_mps2[0]);
  rec.du_dem_mps2 = cmd.du_dem_mps2;
  // an actuator of the controller's own gives its control itself (§8: the thrust direction)
  rec.u = cmd.u_own ? *cmd.u_own : ControlOfForceDifference(model, rec.du_mps2);
  rec.u_cmd = cmd.u_own ? *cmd.u_own : ControlOfForceDifference(model, rec.du_cmd_mps2);
  rec.u_dem = cmd.u_dem;
  rec.saturated = cmd.saturated;
  rec.unrealisable = cmd.unrealisable;
  state.u = rec.u;
  state.u_cmd = rec.u_cmd;
  state.u_dem = rec.u_dem;
  // the control is held over the step: its square integrates exactly
  double u2 = 0.0;
  for (int i = 0; i < 3; ++i) u2 += std::isnan(rec.u(i)) ? 0.0 : rec.u(i) * rec.u(i);
  state.control_effort_s += u2 * model.step_s;
}

}  // namespace

StepRecord Step(const Model& model, State& state) {
  StepRecord rec;
  rec.tick = state.tick;
  rec.t_s = model.TimeOf(state.tick);

  // controller → commanded normals, before anything changes: a controller that throws (an
  // external one) leaves the state as it was
  const ControlCommand cmd = model.controller->Command(model, state);
  if (cmd.memory) state.controller_memory = cmd.memory;
  for (size_t i = 0; i < 2; ++i) state.own_accel_O_mps2[i] = cmd.own_accel_O_mps2[i].value_or(Eigen::Vector3d::Zero());

  // the linear twin flies the same step on its own; a twin that fails fails the step
  StepStatus twin_status = StepStatus::kOk;
  if (state.linear_twin) {
    const StepRecord twin = Step(*model.linear_twin, *state.linear_twin);
    rec.linear_rel_O = twin.x_O[1] - twin.x_O[0];
    rec.linear_du_mps2 = twin.du_mps2;
    twin_status = twin.status;
  }
  if (state.truth) {
    rec.density_kg_m3 = state.truth->density_kg_m3;
    rec.height_m = state.truth->height_m;
    rec.x_I = state.truth->x_I;
  }

  // slew-limited actual attitudes, then forces from them
  const std::array<Eigen::Vector3d, 2> f_cmd_O = SlewAndForces(model, cmd, state, rec);

  bool moved = true;
  if (model.dynamics) {
    const Status advanced = model.dynamics->Advance(model, state);
    moved = advanced.ok();
    if (!moved) rec.error = advanced.Message();
  } else {
    // both satellites about O; O carries the common-mode aerodynamic force (§2), and a
    // controller's own actuator (an engine) pushes its satellite alone
    const Eigen::Vector3d f_mean_O = 0.5 * (state.sat[0].f_O + state.sat[1].f_O);
    for (size_t i = 0; i < 2; ++i) {
      SatelliteState& s = state.sat[i];
      Eigen::Vector3d f = s.f_O - f_mean_O;
      f += state.own_accel_O_mps2[i];
      s.x_O = model.phi_step * s.x_O + model.gamma_step * f;
    }
  }
  bool finite = true;
  for (const SatelliteState& s : state.sat) finite = finite && s.x_O.allFinite() && s.plate.n_O.allFinite();
  if (moved) ++state.tick;  // a step the truth could not take leaves the state where it was

  RecordControl(model, cmd, f_cmd_O, state, rec);
  rec.status = !moved ? StepStatus::kDynamicsFailed : finite ? StepStatus::kOk : StepStatus::kNonFinite;
  if (rec.status == StepStatus::kOk && twin_status != StepStatus::kOk) {
    rec.status = twin_status;
    rec.error = "the linear twin's state stopped being finite";
  }
  return rec;
}

void Snapshot::SetMarker(const char* label, const Eigen::Vector3d& r_O_m) {
  for (Marker& m : markers) {
    if (std::string_view(m.label) == label) {
      m.r_O_m = r_O_m;
      return;
    }
  }
  markers.push_back({r_O_m, label});
}

Snapshot MakeSnapshot(const Model& model, const State& state, int64_t frame) {
  Snapshot snap;
  snap.frame = frame;
  snap.tick = state.tick;
  snap.t_s = model.TimeOf(state.tick);
  snap.t_orbits = snap.t_s / model.orbit.period_s;
  snap.scene_name = model.name;
  snap.controller_name = model.controller->Name();
  for (size_t i = 0; i < 2; ++i) {
    const SatelliteState& s = state.sat[i];
    Snapshot::Satellite& out = snap.sat[i];
    out.r_O_m = s.x_O.head<3>();
    out.v_O_mps = s.x_O.tail<3>();
    out.n_O = s.plate.n_O;
    out.n_cmd_O = s.n_cmd_O;
    out.f_O_mps2 = s.f_O;
    out.angles = AnglesOfNormal(s.plate.n_O);
    out.angles_cmd = AnglesOfNormal(s.n_cmd_O);
    out.slew_rate_rad_s = s.plate.w_rad_s_O.norm();
  }
  snap.rel_O = state.sat[1].x_O - state.sat[0].x_O;
  snap.du_mps2 = state.ForceDifference();
  snap.u = state.u;
  snap.u_cmd = state.u_cmd;
  snap.u_dem = state.u_dem;
  snap.k_mps2 = model.sat[0].k_mps2;
  snap.air = !model.dynamics || model.dynamics->AirActs();
  snap.control_effort_s = state.control_effort_s;
  snap.duration_s = model.TimeOf(model.n_ticks);
  snap.period_s = model.orbit.period_s;
  snap.zone = ZoneOf(model, snap.rel_O, snap.t_s);
  snap.assumed_density_kg_m3 = model.density_kg_m3;
  if (state.truth) {
    snap.density_kg_m3 = state.truth->density_kg_m3;
    snap.height_m = state.truth->height_m;
  }
  if (state.linear_twin) {
    const State& twin = *state.linear_twin;
    snap.linear_rel_O = twin.sat[1].x_O - twin.sat[0].x_O;
  }
  if (model.feature) {
    snap.family = model.feature->Name();
    model.feature->AddToSnapshot(model, snap);
  }
  if (state.controller_memory) state.controller_memory->AddToSnapshot(model, snap.t_s, snap);
  // one orbit of free motion from now, and the reference orbit, sampled for drawing
  constexpr int kSamples = 160;
  const double w = model.orbit.omega_rad_s;
  const Vector6d c_now = HcwConstantsFromState(snap.rel_O, w);
  for (int i = 0; i <= kSamples; ++i) {
    const double t = model.orbit.period_s * i / kSamples;
    snap.predicted_free_path.push_back(HcwFreeMotion(c_now, w, t).head<3>());
    // a reference of its own dynamics does not close after an orbit: the stretch ahead of it
    if (model.has_reference) {
      snap.reference_path.push_back(model.ReferenceAt(model.reference_model ? snap.t_s + t : t).head<3>());
    }
  }
  if (model.has_reference) snap.reference_now = model.ReferenceAt(snap.t_s).head<3>();
  return snap;
}

ObserverList::ObserverList(std::vector<RunObserver*> observers) {
  for (RunObserver* o : observers) {
    if (o != nullptr) observers_.push_back(o);
  }
}

bool ObserverList::OnStep(const StepRecord& record) {
  bool go_on = true;
  for (RunObserver* o : observers_) go_on = o->OnStep(record) && go_on;
  return go_on;
}

bool ObserverList::OnFrame(const Snapshot& snapshot) {
  bool go_on = true;
  for (RunObserver* o : observers_) go_on = o->OnFrame(snapshot) && go_on;
  return go_on;
}

void ObserverList::OnEnd(const State& state) {
  for (RunObserver* o : observers_) o->OnEnd(state);
}

RunResult Run(const Model& model, RunObserver& observer, bool frames) {
  RunResult result;
  State state = InitialState(model);
  int64_t frame = 0;
  auto frame_due = [&] { return frames && state.tick % model.frame_interval_steps == 0; };
  if (frame_due()) {
    if (!observer.OnFrame(MakeSnapshot(model, state, frame++))) {
      result.status = RunResult::Status::kStopped;
    }
  }
  while (result.status == RunResult::Status::kComplete && state.tick < model.n_ticks) {
    StepRecord rec;
    try {
      rec = Step(model, state);
    } catch (const StopRun& e) {
      result.status = RunResult::Status::kStopped;
      result.error = e.what();
      break;
    } catch (const std::exception& e) {
      result.status = RunResult::Status::kControllerFailed;
      result.error = e.what();
      break;
    }
    if (rec.status != StepStatus::kOk) {
      result.status = rec.status == StepStatus::kDynamicsFailed ? RunResult::Status::kDynamicsFailed
                                                               : RunResult::Status::kNonFinite;
      result.error = rec.error;
      break;
    }
    if (!observer.OnStep(rec)) {
      result.status = RunResult::Status::kStopped;
      break;
    }
    if (frame_due() && !observer.OnFrame(MakeSnapshot(model, state, frame++))) {
      result.status = RunResult::Status::kStopped;
    }
  }
  observer.OnEnd(state);
  result.ticks_done = state.tick;
  result.frames_done = frame;
  result.final_state = state;
  return result;
}

}  // namespace aeroform
