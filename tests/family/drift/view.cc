// The toy family's view: its own close-up panel, Numbers lines, plot and review plot.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "render/dashboard/painter.h"
#include "render/dashboard/theme.h"
#include "tests/family/drift/family.h"

namespace aeroform::drift {
namespace {

using namespace dashboard;       // NOLINT: the view's kit
using namespace dashboard::theme;  // NOLINT: the palette

const Shown* ShownOf(const Snapshot& s) { return dynamic_cast<const Shown*>(s.family_state.get()); }

double OmegaOf(const Snapshot& s) { return s.period_s > 0.0 ? 2.0 * std::numbers::pi / s.period_s : 0.0; }

// the burn's window as a bar, filled up to now
void CloseUp(const Snapshot& s, const draw::Rect& box, float u, draw::DrawList& list) {
  Painter p{list, box, u};
  const Shown* shown = ShownOf(s);
  if (!shown) return;
  const bool burning = s.t_s >= shown->start_s && s.t_s < shown->start_s + shown->burn_s;
  p.Label({box.x + 12 * u, box.y + 10 * u}, burning ? "drift burn: on" : "drift burn: off", 13,
          burning ? kDrag : kMuted);
  const float x0 = box.x + 12 * u, w = box.w - 24 * u, y = box.y + 0.5f * box.h;
  const double done = std::clamp((s.t_s - shown->start_s) / shown->burn_s, 0.0, 1.0);
  p.Line({{x0, y}, {x0 + w, y}}, 6.0f, kGrid);
  if (done > 0.0) p.Line({{x0, y}, {x0 + static_cast<float>(done) * w, y}}, 6.0f, kDrag);
}

void Numbers(const Snapshot& s, const NumbersLine& line) {
  line("drift rate", Format("%.4f m/s", DriftRate_mps(s.rel_O, OmegaOf(s))), kText);
  line("distance |r|", Format("%.2f m", s.rel_O.head<3>().norm()), kText);
}

constexpr std::string_view kSampled[] = {"drift_rate_mps"};

void Sample(const Snapshot& s, std::span<double> values) { values[0] = DriftRate_mps(s.rel_O, OmegaOf(s)); }

chart::Chart DriftPlot(const PlotInput& in) {
  chart::Chart c = in.Make("along-track drift rate [m/s]");
  c.series.push_back(in.SeriesOf("drift", kSat2, [](const dashboard::Sample& k) { return k.Family(0); }));
  return c;
}

constexpr NamedPlot kDrawn[] = {{"drift", DriftPlot}};
constexpr ReviewPlot kReviewed[] = {{"drift", "along-track drift rate [m/s]", {"drift_rate_mps"}}};

}  // namespace

const dashboard::FamilyView kView{
    .family = "drift",
    .close_up = CloseUp,
    .numbers = Numbers,
    .sampled = kSampled,
    .sample = Sample,
    .plots = kDrawn,
    .review_plots = kReviewed,
};

}  // namespace aeroform::drift
