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

Eigen::Vector3d ScriptedController::NormalAt(int index, double t_s,
                                             const PlateAngles& initial) const {
  const std::vector<Keyframe>& k = keyframes_[static_cast<size_t>(index)];
  const std::vector<Eigen::Vector3d>& n = normals_[static_cast<size_t>(index)];
  if (k.empty()) return PlateNormal(initial);
  if (t_s <= k.front().t_s) return n.front();
  if (t_s >= k.back().t_s) return n.back();
  const size_t hi = static_cast<size_t>(
      std::upper_bound(k.begin(), k.end(), t_s,
                       [](double t, const Keyframe& f) { return t < f.t_s; }) - k.begin());
  const PlateAngles& a = k[hi - 1].angles;
  const PlateAngles& b = k[hi].angles;
  if (a.theta_rad == b.theta_rad && a.phi_rad == b.phi_rad) return n[hi];  // a held segment
  return PlateNormal(AnglesAt(index, t_s, initial));
}

PlateAngles ScriptedController::AnglesAt(int index, double t_s, const PlateAngles& initial) const {
  const std::vector<Keyframe>& k = keyframes_[static_cast<size_t>(index)];
  if (k.empty()) return initial;
  if (t_s <= k.front().t_s) return k.front().angles;
  if (t_s >= k.back().t_s) return k.back().angles;
  // first keyframe later than t_s; times are strictly increasing (checked by the compiler)
  const auto hi = std::upper_bound(k.begin(), k.end(), t_s,
                                   [](double t, const Keyframe& f) { return t < f.t_s; });
  const auto lo = hi - 1;
  const double s = (t_s - lo->t_s) / (hi->t_s - lo->t_s);
  return {lo->angles.theta_rad + s * (hi->angles.theta_rad - lo->angles.theta_rad),
          lo->angles.phi_rad + s * (hi->angles.phi_rad - lo->angles.phi_rad)};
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
