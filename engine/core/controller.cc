#include "engine/core/controller.h"

#include <algorithm>

#include "engine/core/model.h"
#include "engine/core/sim.h"

namespace aeroform {

FixedController::FixedController(std::string_view name, const std::array<PlateAngles, 2>& angles)
    : name_(name), n_cmd_O_{PlateNormal(angles[0]), PlateNormal(angles[1])} {}

ControlCommand FixedController::Command(const Model&, const State&) const {
  ControlCommand c;
  c.n_cmd_O = n_cmd_O_;
  return c;
}

ScriptedController::ScriptedController(const std::array<std::vector<Keyframe>, 2>& keyframes)
    : keyframes_(keyframes) {
  for (size_t i = 0; i < 2; ++i) {
    for (const Keyframe& k : keyframes_[i]) normals_[i].push_back(PlateNormal(k.angles));
  }
}

ScriptedController::Bracket ScriptedController::Locate(int index, double t_s) const {
  const std::vector<Keyframe>& k = keyframes_[static_cast<size_t>(index)];
  if (t_s <= k.front().t_s) return {0, 0, 0.0};
  if (t_s >= k.back().t_s) return {k.size() - 1, k.size() - 1, 0.0};
  // first keyframe later than t_s; times are strictly increasing (checked by the compiler)
  const size_t hi = static_cast<size_t>(
      std::upper_bound(k.begin(), k.end(), t_s, [](double t, const Keyframe& f) { return t < f.t_s; }) -
      k.begin());
  return {hi - 1, hi, (t_s - k[hi - 1].t_s) / (k[hi].t_s - k[hi - 1].t_s)};
}

Eigen::Vector3d ScriptedController::NormalAt(int index, double t_s,
                                             const PlateAngles& initial) const {
  const std::vector<Keyframe>& k = keyframes_[static_cast<size_t>(index)];
  if (k.empty()) return PlateNormal(initial);
  const Bracket b = Locate(index, t_s);
  const PlateAngles& lo = k[b.lo].angles;
  const PlateAngles& hi = k[b.hi].angles;
  if (lo.theta_rad == hi.theta_rad && lo.phi_rad == hi.phi_rad) {
    return normals_[static_cast<size_t>(index)][b.hi];  // on a keyframe or a held segment
  }
  return PlateNormal(AnglesAt(index, t_s, initial));
}

PlateAngles ScriptedController::AnglesAt(int index, double t_s, const PlateAngles& initial) const {
  const std::vector<Keyframe>& k = keyframes_[static_cast<size_t>(index)];
  if (k.empty()) return initial;
  const Bracket b = Locate(index, t_s);
  const PlateAngles& lo = k[b.lo].angles;
  const PlateAngles& hi = k[b.hi].angles;
  return {lo.theta_rad + b.s * (hi.theta_rad - lo.theta_rad), lo.phi_rad + b.s * (hi.phi_rad - lo.phi_rad)};
}

ControlCommand ScriptedController::Command(const Model& model, const State& state) const {
  const double t_s = model.TimeOf(state.tick);
  ControlCommand c;
  for (int i = 0; i < 2; ++i) {
    c.n_cmd_O[static_cast<size_t>(i)] = NormalAt(i, t_s, model.sat[static_cast<size_t>(i)].plate0);
  }
  return c;
}

}  // namespace aeroform
