#include "render/thrust/view.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <utility>

#include "engine/thrust/feature.h"
#include "render/dashboard/painter.h"
#include "render/dashboard/theme.h"

namespace aeroform::dashboard {
namespace {

using draw::Align;
using draw::Vec2;
using namespace theme;  // NOLINT: the palette

// Sample::family of a thrust run: §8's variables in units of K, and the thrust angles
enum : size_t { kDrCp, kDlCp, kL, kLz, kAlphaDeg, kBetaDeg };
constexpr std::string_view kSampled[] = {"dr_cp_K", "dl_cp_K", "l_K", "l_z_K", "alpha_deg", "beta_deg"};

// the manoeuvre's scales and variables in the frame, or null when it shows none
const ThrustShown* ShownOf(const Snapshot& s) {
  const auto* shown = dynamic_cast<const ThrustShown*>(s.family_state.get());
  return shown && shown->scale_m > 0.0 ? shown : nullptr;
}

// §8: the angles of a thrust direction u (x, y, z = transverse, lateral, radial), u_T = cos α cos β,
// u_S = sin α cos β, u_W = sin β; none while the engine is off (u zero or NaN)
std::optional<std::pair<double, double>> ThrustAnglesRad(const Eigen::Vector3d& u) {
  if (!std::isfinite(u.x()) || u.norm() <= 1e-9) return std::nullopt;
  return std::pair{std::atan2(u.z(), u.x()), std::asin(std::clamp(u.y() / u.norm(), -1.0, 1.0))};
}

void CloseUp(const Snapshot& s, const draw::Rect& box, float u, draw::DrawList& list) {
  // §8: the thrust direction u = (cos α cos β, sin α cos β, sin β) in (transverse, radial, lateral):
  // α turns it in the orbit plane (Oxz, as the formation view), β lifts it out of the plane
  Painter p{list, box, u};
  const ThrustShown* shown = ShownOf(s);
  const auto angles = ThrustAnglesRad(s.u);
  const bool on = angles.has_value();
  p.Label({box.x + 12 * u, box.y + 10 * u}, "thrust direction", 13, kMuted);
  p.Label({box.x + box.w - 12 * u, box.y + 10 * u},
          std::string(on ? "engine on" : "engine off") + Format(", a = %.2e m/s²", shown ? shown->accel_mps2 : 0.0),
          13, on ? kDrag : kMuted, Align::kEnd);
  const double alpha = on ? angles->first : 0.0, beta = on ? angles->second : 0.0;
  const float radius = std::min(0.17f * box.w, 0.27f * box.h);
  const struct Dial {
    float x;
    const char *right, *up, *name;
    double angle;
  } dials[2] = {{0.27f, "x", "z", "α (in the orbit plane)", alpha}, {0.73f, "x-z", "y", "β (out of the plane)", beta}};
  for (const Dial& d : dials) {
    const Vec2 c{box.x + d.x * box.w, box.y + 0.5f * box.h};
    p.Add(draw::Disc{c, radius, radius - 1.5f * u, kAxis}, draw::Layer::kBackdrop);
    p.Line({c - Vec2(radius, 0), c + Vec2(radius, 0)}, 1.0f, kGrid, 0, 0, draw::Layer::kBackdrop);
    p.Line({c - Vec2(0, radius), c + Vec2(0, radius)}, 1.0f, kGrid, 0, 0, draw::Layer::kBackdrop);
    p.Label(c + Vec2(radius + 4 * u, 0), d.right, 12, kMuted, Align::kStart, Align::kCenter);
    p.Label(c - Vec2(0, radius + 4 * u), d.up, 12, kMuted, Align::kCenter, Align::kEnd);
    if (on) {
      const Vec2 dir(static_cast<float>(std::cos(d.angle)), static_cast<float>(-std::sin(d.angle)));
      p.Arrow(c, dir * radius, 3.0f, kDrag);
    }
    p.Body(c, 5 * u, kSat2);
    p.Label({c.x(), box.y + box.h - 12 * u},
            std::string(d.name) + (on ? Format(" = %+.1f°", RadToDeg(d.angle)) : ""), 12, kText, Align::kCenter,
            Align::kEnd);
  }
}

void Numbers(const Snapshot& s, const NumbersLine& line) {
  const ThrustShown* shown = ShownOf(s);
  if (shown) {
    // §8: |u| is 1 while the engine burns, so ∫|u|² dt is the burn time
    line("thrust-on time", Format("%.0f s", s.control_effort_s), kText);
    line("Δv used", Format("%.3f m/s", shown->accel_mps2 * s.control_effort_s), kText);
    line("to the target |X|", Format("%.3f K", (shown->secular_m / shown->scale_m).norm()), kText);
    line("K = 2a/λ²", Format("%.1f m", shown->scale_m), kMuted);
  }
  line("distance |r|", Format("%.2f m", s.rel_O.head<3>().norm()), kText);
  line("r (x, y, z)", Format("%.0f, ", s.rel_O.x()) + Format("%.0f, ", s.rel_O.y()) + Format("%.0f m", s.rel_O.z()),
       kText);
}

std::optional<ControlArrow> Thrust(const Snapshot& s) {
  if (!ShownOf(s) || !ThrustAnglesRad(s.u)) return std::nullopt;
  return ControlArrow{s.u.normalized(), 70.0f, 3.0f, kDrag, "thrust"};
}

void SampleOf(const Snapshot& s, std::span<double> k) {
  // §8: the secular variables in units of K, and the thrust angles of the direction u
  const ThrustShown* shown = ShownOf(s);
  if (!shown) return;
  const Vector6d v = shown->secular_m / shown->scale_m;
  k[kDrCp] = v(0), k[kDlCp] = v(1), k[kL] = std::hypot(v(2), v(3)), k[kLz] = std::hypot(v(4), v(5));
  if (const auto angles = ThrustAnglesRad(s.u)) {
    k[kAlphaDeg] = RadToDeg(angles->first);
    k[kBetaDeg] = RadToDeg(angles->second);
  }
}

chart::Chart SecularPlot(const PlotInput& in) {
  // the mean offsets: where the oscillations are centred, drifting to the target (0, 0)
  chart::Chart c = in.Make("secular motion Δr_cp against ΔL_cp [K]");
  c.x_label = "ΔL_cp [K]";
  double lo = 0.0, hi = 0.0;
  for (const Sample& k : in.history) {
    if (std::isfinite(k.Family(kDlCp))) lo = std::min(lo, k.Family(kDlCp)), hi = std::max(hi, k.Family(kDlCp));
  }
  c.x_min = lo - 0.05 * (hi - lo + 1.0);
  c.x_max = hi + 0.05 * (hi - lo + 1.0);
  c.cursor_x.reset();
  chart::Series path{"", kSat2, {}, 1.8f * in.u};
  for (const Sample& k : in.history) {
    if (k.t_s > in.s.t_s) break;
    path.points.emplace_back(k.Family(kDlCp), k.Family(kDrCp));
  }
  if (!path.points.empty()) c.markers.push_back({path.points.back(), kSat2, 4.0f * in.u});
  c.markers.push_back({{0.0, 0.0}, kText, 3.0f * in.u});
  c.series.push_back(std::move(path));
  c.series.push_back({"", kText, {{0.0, 0.0}}, 1.0f * in.u});  // the target stays in the y range
  return c;
}

chart::Chart AmplitudesPlot(const PlotInput& in) {
  chart::Chart c = in.Make("amplitudes l, l_z [K]");
  c.y_min = 0.0;
  c.series.push_back(in.SeriesOf("l", kSat1, [](const Sample& k) { return k.Family(kL); }));
  c.series.push_back(in.SeriesOf("l_z", kSat2, [](const Sample& k) { return k.Family(kLz); }));
  return c;
}

chart::Chart ThrustAnglesPlot(const PlotInput& in) {
  chart::Chart c = in.Make("thrust angles α, β [deg]");
  c.y_min = -180.0;
  c.y_max = 180.0;
  c.series.push_back(in.SeriesOf("α", kSat1, [](const Sample& k) { return k.Family(kAlphaDeg); }));
  c.series.push_back(in.SeriesOf("β", kSat2, [](const Sample& k) { return k.Family(kBetaDeg); }));
  return c;
}

// the review page's: the thrust's acceleration stands for its angles (the secular drift and the
// amplitudes are functions of the state, not columns)
constexpr ReviewPlot kReviewPlots[] = {
    {"thrust_angles", "thrust acceleration [m/s²]", {"du_x_mps2", "du_y_mps2", "du_z_mps2"}},
};

constexpr NamedPlot kPlots[] = {
    {"secular", SecularPlot},
    {"amplitudes", AmplitudesPlot},
    {"thrust_angles", ThrustAnglesPlot},
};

}  // namespace

const FamilyView kThrustView{
    .family = "thrust",
    .close_up = CloseUp,
    .numbers = Numbers,
    .control_arrow = Thrust,
    .sampled = kSampled,
    .sample = SampleOf,
    .plots = kPlots,
    .review_plots = kReviewPlots,
};

}  // namespace aeroform::dashboard
