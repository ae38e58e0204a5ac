#include "render/dashboard/plots.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "engine/core/units.h"
#include "render/dashboard/theme.h"

namespace aeroform::dashboard {
namespace {

using namespace theme;  // NOLINT: the palette

chart::Chart ControlPlot(const PlotInput& in) {
  chart::Chart c = in.Make("control u1 (along-track)");
  c.series.push_back(in.SeriesOf("commanded", kMuted, [](const Sample& k) { return k.u_cmd.x(); }, 5, 3));
  c.series.push_back(in.SeriesOf("realised", kSat2, [](const Sample& k) { return k.u.x(); }));
  bool has_demand = false;
  for (const Sample& k : in.history) has_demand = has_demand || std::isfinite(k.u_dem.x());
  if (has_demand) {
    c.series.push_back(in.SeriesOf("demanded", kText, [](const Sample& k) { return k.u_dem.x(); }, 2, 3));
  }
  return c;
}

chart::Chart AnglesPlot(const PlotInput& in) {
  chart::Chart c = in.Make("plate angle θ [deg]");
  c.y_min = 0.0;
  c.y_max = 90.0;
  c.series.push_back(in.SeriesOf("θ1 cmd", kSat1.WithAlpha(0.6f), [](const Sample& k) { return k.theta1_cmd_deg; }, 5, 3));
  c.series.push_back(in.SeriesOf("θ1", kSat1, [](const Sample& k) { return k.theta1_deg; }));
  c.series.push_back(in.SeriesOf("θ2", kSat2, [](const Sample& k) { return k.theta2_deg; }));
  return c;
}

chart::Chart PhiPlot(const PlotInput& in) {
  chart::Chart c = in.Make("plate angle φ [deg]");
  c.y_min = 0.0;
  c.y_max = 360.0;
  c.series.push_back(in.SeriesOf("φ1", kSat1, [](const Sample& k) { return k.phi1_deg; }));
  c.series.push_back(in.SeriesOf("φ2", kSat2, [](const Sample& k) { return k.phi2_deg; }));
  return c;
}

chart::Chart RatesPlot(const PlotInput& in) {
  // how busy the plates are: chatter shows as a dense band, a settled law as a flat line
  chart::Chart c = in.Make("plate slew rate [deg/s]");
  c.y_min = 0.0;
  c.series.push_back(in.SeriesOf("plate 1", kSat1, [](const Sample& k) { return k.rate1_deg_s; }));
  c.series.push_back(in.SeriesOf("plate 2", kSat2, [](const Sample& k) { return k.rate2_deg_s; }));
  return c;
}

chart::Chart DistancePlot(const PlotInput& in) {
  chart::Chart c = in.Make(in.s.zone.radius_m > 0.0 ? "distance in Oxz and zone [m]" : "distance |r| [m]");
  c.y_min = 0.0;
  c.series.push_back(in.SeriesOf("distance", kText, [](const Sample& k) { return k.distance_m; }));
  if (in.s.zone.radius_m > 0.0) {
    c.series.push_back(in.SeriesOf("zone R", kZone, [](const Sample& k) { return k.zone_radius_m; }, 6, 4));
  }
  return c;
}

chart::Chart ClearancePlot(const PlotInput& in) {
  // distance − R near the zone: the skim is a small fraction of the approach, so the range is
  // chosen (to 3R) and says so; the approach above it is marked on the top edge
  chart::Chart c = in.Make("clearance to the zone, near 0 [m]");
  double lowest = -1.0;
  for (const Sample& k : in.history) lowest = std::min(lowest, k.distance_m - k.zone_radius_m);
  c.y_min = 1.15 * lowest;
  c.y_max = std::max(1.0, 3.0 * in.s.zone.radius_m);
  c.bands.push_back({*c.y_min, 0.0, kViolated.WithAlpha(0.16f)});
  c.series.push_back(in.SeriesOf("distance − R", kText, [](const Sample& k) { return k.distance_m - k.zone_radius_m; }));
  return c;
}

chart::Chart ZonePlot(const PlotInput& in) {
  chart::Chart c = in.Make("zone radius [m]");
  c.y_min = 0.0;
  c.series.push_back(in.SeriesOf("R(t)", kZone, [](const Sample& k) { return k.zone_radius_t_m; }));
  c.series.push_back(in.SeriesOf("R used", kText, [](const Sample& k) { return k.zone_radius_m; }, 6, 4));
  return c;
}

chart::Chart LateralPlot(const PlotInput& in) {
  chart::Chart c = in.Make("lateral control ũ2, ũ3");
  c.series.push_back(in.SeriesOf("ũ2 dem", kSat1.WithAlpha(0.7f), [](const Sample& k) { return k.u_dem.y(); }, 5, 3));
  c.series.push_back(in.SeriesOf("ũ2", kSat1, [](const Sample& k) { return k.u.y(); }));
  c.series.push_back(in.SeriesOf("ũ3 dem", kSat2.WithAlpha(0.7f), [](const Sample& k) { return k.u_dem.z(); }, 5, 3));
  c.series.push_back(in.SeriesOf("ũ3", kSat2, [](const Sample& k) { return k.u.z(); }));
  return c;
}

chart::Chart ErrorPlot(const PlotInput& in) {
  chart::Chart c = in.Make("error |r − r_ref| [m]");
  c.y_min = 0.0;
  c.series.push_back(in.SeriesOf("error", kText, [](const Sample& k) { return k.error_m; }));
  return c;
}

chart::Chart HodographPlot(const PlotInput& in) {
  // the tips of both plate normals seen along the flow, over the last orbit: (n_y, n_z) is
  // cos θ (cos φ, sin φ), so the radius is how edge-on a plate is and the angle its φ
  chart::Chart c = in.Make("normal hodograph (n_y, n_z), 1 orbit");
  c.x_label = "n_y";
  c.x_min = -1.15;
  c.x_max = 1.15;
  c.y_min = -1.1;
  c.y_max = 1.1;
  c.cursor_x.reset();
  chart::Series circle{"", kGrid.WithAlpha(1.0f), {}, 1.2f * in.u};
  for (int i = 0; i <= 96; ++i) circle.points.emplace_back(std::cos(2 * kPi * i / 96), std::sin(2 * kPi * i / 96));
  c.series.push_back(std::move(circle));
  const double since = in.s.t_s - in.s.period_s;
  for (const auto& [label, color, pick] :
       {std::tuple{"n1", kSat1, &Sample::n1_O}, std::tuple{"n2", kSat2, &Sample::n2_O}}) {
    chart::Series tip{label, color, {}, 1.6f * in.u};
    for (const Sample& k : in.history) {
      if (k.t_s > in.s.t_s) break;
      if (k.t_s >= since) tip.points.emplace_back((k.*pick).y(), (k.*pick).z());
    }
    if (!tip.points.empty()) c.markers.push_back({tip.points.back(), color, 4.0f * in.u});
    c.series.push_back(std::move(tip));
  }
  return c;
}

chart::Chart DensityPlot(const PlotInput& in) {
  // the truth's density at satellite 1 against the constant the controller assumes
  chart::Chart c = in.Make("density at satellite 1 [1e-12 kg/m³]");
  c.y_min = 0.0;
  c.series.push_back(in.SeriesOf("truth", kText, [](const Sample& k) { return 1e12 * k.density1_kg_m3; }));
  const double assumed = 1e12 * in.s.assumed_density_kg_m3;
  double highest = assumed;  // and headroom above it for the legend
  for (const Sample& k : in.history) highest = std::max(highest, 1e12 * k.density1_kg_m3);
  c.y_max = 1.45 * highest;
  c.series.push_back({"assumed", kZone, {{0.0, assumed}, {in.TimeEnd(), assumed}}, 1.8f * in.u, 6 * in.u, 4 * in.u});
  return c;
}

chart::Chart AltitudePlot(const PlotInput& in) {
  chart::Chart c = in.Make("geodetic height of satellite 1 [km]");
  c.series.push_back(in.SeriesOf("", kText, [](const Sample& k) { return 1e-3 * k.height1_m; }));
  return c;
}

chart::Chart LinearDifferencePlot(const PlotInput& in) {
  chart::Chart c = in.Make("|r − r_linear| [m]");
  c.y_min = 0.0;
  c.series.push_back(in.SeriesOf("", kText, [](const Sample& k) { return k.linear_difference_m; }));
  return c;
}

constexpr NamedPlot kTable[] = {
    {"control", ControlPlot},
    {"angles", AnglesPlot},
    {"phi", PhiPlot},
    {"rates", RatesPlot},
    {"distance", DistancePlot},
    {"clearance", ClearancePlot},
    {"zone", ZonePlot},
    {"lateral", LateralPlot},
    {"error", ErrorPlot},
    {"hodograph", HodographPlot},
    {"density", DensityPlot},
    {"altitude", AltitudePlot},
    {"linear_difference", LinearDifferencePlot},
};

}  // namespace

chart::Chart PlotInput::Make(std::string title) const {
  chart::Chart c;
  c.area = area;
  c.title = std::move(title);
  c.x_label = "t [s]";
  c.x_min = 0.0;
  c.x_max = TimeEnd();
  c.cursor_x = s.t_s;
  c.font_px = 12.0f * u;
  return c;
}

chart::Series PlotInput::SeriesOf(const char* label, draw::Color color, double (*value)(const Sample&), float on,
                                  float off) const {
  chart::Series ser{label, color, {}, 1.8f * u, on * u, off * u};
  ser.points.reserve(history.size());
  for (const Sample& k : history) {
    if (k.t_s > s.t_s) break;
    ser.points.emplace_back(k.t_s, value(k));
  }
  return ser;
}

std::span<const NamedPlot> PlotTable() { return kTable; }

}  // namespace aeroform::dashboard
