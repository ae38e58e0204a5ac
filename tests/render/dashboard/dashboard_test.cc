// The dashboard's draw list for known snapshots, without GL.
#include "render/dashboard/dashboard.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <span>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "engine/core/units.h"
#include "engine/scene/family.h"
#include "engine/thrust/feature.h"
#include "engine/scene/spec.h"
#include "render/dashboard/family_view.h"
#include "render/dashboard/painter.h"
#include "render/dashboard/theme.h"

namespace aeroform::dashboard {
namespace {

// A snapshot as the engine would make it: satellite 2 at (x, z) = (−60, 80) m, plates at 30° and 90°.
Snapshot Synthetic(double zone_radius_m, bool violated) {
  Snapshot s;
  s.scene_name = "synthetic";
  s.controller_name = "scripted";
  s.t_s = 1000.0;
  s.duration_s = 5472.0;
  s.period_s = 5471.3;
  s.t_orbits = s.t_s / s.period_s;
  s.k_mps2 = 1.37e-5;
  s.rel_O << -60.0, 0.0, 80.0, 0.0, 0.0, 0.0;
  const PlateAngles a1{DegToRad(30.0), DegToRad(90.0)}, a2{DegToRad(90.0), 0.0};
  s.sat[0].n_O = s.sat[0].n_cmd_O = PlateNormal(a1);
  s.sat[1].n_O = s.sat[1].n_cmd_O = PlateNormal(a2);
  s.sat[0].angles = s.sat[0].angles_cmd = a1;
  s.sat[1].angles = s.sat[1].angles_cmd = a2;
  s.sat[0].f_O_mps2 = s.sat[1].f_O_mps2 = Eigen::Vector3d(-1e-5, 0, 2e-6);
  s.du_mps2 = Eigen::Vector3d(3e-6, 0, 1e-6);
  s.u = s.u_cmd = s.du_mps2 / s.k_mps2;
  s.u_dem.setConstant(std::nan(""));
  s.zone = {zone_radius_m, zone_radius_m, 100.0, 100.0 - zone_radius_m, violated};
  return s;
}

struct DashboardTest : ::testing::Test {
  text::GlyphAtlas atlas{text::AssetsDir()};
};

bool Inside(const draw::Rect& outer, const draw::Rect& r) {
  return r.x >= outer.x && r.y >= outer.y && r.x + r.w <= outer.x + outer.w && r.y + r.h <= outer.y + outer.h;
}

TEST_F(DashboardTest, TheZoneCircleHasTheSceneScale) {
  Dashboard d({1280, 720}, atlas);
  const Snapshot s = Synthetic(40.0, false);
  d.Observe(s);
  const draw::DrawList list = d.Compose(s);
  const Layout layout = LayoutOf({1280, 720});
  int rings = 0;
  for (const draw::Item& item : list.items) {
    const auto* disc = std::get_if<draw::Disc>(&item.shape);
    if (disc == nullptr || disc->inner_radius_px == 0.0f || disc->radius_px < 20.0f) continue;
    ++rings;
    EXPECT_NEAR(disc->radius_px, 40.0 * d.FormationScale(), 1e-3);
    EXPECT_NEAR(disc->center.x(), layout.formation.x + 0.5f * layout.formation.w, 1e-3);  // at satellite 1
    EXPECT_GT(disc->color.g, disc->color.r);  // teal while clear
  }
  EXPECT_EQ(rings, 1);
  // the auto-fit keeps satellite 2 (x = −60 m, z = 80 m from satellite 1) inside the view
  EXPECT_LT(80.0 * d.FormationScale(), 0.5 * layout.formation.h);
  EXPECT_LT(60.0 * d.FormationScale(), 0.5 * layout.formation.w);
}

// A converged plate's φ a hair below zero reads "φ 0.0°", never "-0.0°"; a real negative keeps its sign.
TEST_F(DashboardTest, ANumberThatShowsAsZeroHasNoMinusSign) {
  Dashboard d({1280, 720}, atlas);
  Snapshot s = Synthetic(40.0, false);
  s.sat[1].angles.phi_rad = -1e-6;
  s.sat[0].angles.phi_rad = DegToRad(-12.34);
  d.Observe(s);
  std::vector<std::string> texts;
  for (const draw::Item& item : d.Compose(s).items) {
    if (const auto* t = std::get_if<draw::Text>(&item.shape)) texts.push_back(t->utf8);
  }
  auto shown = [&](const std::string& part) {
    return std::any_of(texts.begin(), texts.end(), [&](const std::string& t) { return t.find(part) != std::string::npos; });
  };
  EXPECT_TRUE(shown("φ 0.0°"));
  EXPECT_TRUE(shown("φ -12.3°"));
  EXPECT_FALSE(shown("-0.0"));
  EXPECT_EQ(Format("%.1f", -0.04), "0.0");
  EXPECT_EQ(Format("%.1f", -0.05001), "-0.1");
  EXPECT_EQ(Format("%.2f m", -1e-9), "0.00 m");
}

// The header's first text is the scene name: whole when it fits, elided with "…" to the room the
// time and controller line leave when it does not (a 200,000-character name).
TEST_F(DashboardTest, ALongSceneNameIsElidedToTheHeader) {
  const Layout layout = LayoutOf({1280, 720});
  auto title_of = [&](const std::string& name) {
    Dashboard d({1280, 720}, atlas);
    Snapshot s = Synthetic(40.0, false);
    s.scene_name = name;
    d.Observe(s);
    const draw::DrawList list = d.Compose(s);
    for (const draw::Item& item : list.items) {
      if (const auto* t = std::get_if<draw::Text>(&item.shape)) return *t;
    }
    return draw::Text{};
  };
  EXPECT_EQ(title_of("synthetic").utf8, "synthetic");
  std::string name;
  for (int i = 0; i < 100000; ++i) name += "Ab";
  const draw::Text title = title_of(name);
  ASSERT_GT(title.utf8.size(), 10u);
  ASSERT_LT(title.utf8.size(), 400u);
  EXPECT_EQ(title.utf8.substr(title.utf8.size() - 3), "\u2026");
  EXPECT_EQ(name.compare(0, title.utf8.size() - 3, title.utf8, 0, title.utf8.size() - 3), 0);
  const float width = atlas.Measure(title.font, static_cast<int>(std::lround(title.size_px)), title.utf8).width;
  EXPECT_LT(title.pos.x() + width, 0.75f * layout.header.w);  // clear of the time and controller at the right
}

TEST_F(DashboardTest, AViolatedZoneTurnsRed) {
  Dashboard d({1280, 720}, atlas);
  const Snapshot s = Synthetic(150.0, true);
  d.Observe(s);
  bool red_ring = false;
  for (const draw::Item& item : d.Compose(s).items) {
    if (const auto* disc = std::get_if<draw::Disc>(&item.shape); disc && disc->inner_radius_px > 20.0f) {
      red_ring = disc->color.r > 0.8f && disc->color.g < 0.5f;
    }
  }
  EXPECT_TRUE(red_ring);
}

TEST_F(DashboardTest, PlateGlyphsAreAtLeast40PxAndEverythingIsInTheFrame) {
  Dashboard d({1280, 720}, atlas);
  const Snapshot s = Synthetic(40.0, false);
  d.Observe(s);
  const draw::DrawList list = d.Compose(s);
  const Layout layout = LayoutOf({1280, 720});
  int plates = 0, texts = 0;
  for (const draw::Item& item : list.items) {
    EXPECT_TRUE(Inside(list.Full(), item.clip));
    if (const auto* t = std::get_if<draw::Text>(&item.shape)) {
      ++texts;
      EXPECT_GE(t->size_px, 12.0f) << t->utf8;  // the legibility floor at 720p
      EXPECT_GE(t->pos.x(), 0.0f);
      EXPECT_LE(t->pos.x(), 1280.0f);
    }
    const auto* l = std::get_if<draw::Polyline>(&item.shape);
    if (l && l->closed && l->points.size() == 4 && Inside(layout.formation, item.clip) &&
        item.clip.w == layout.formation.w) {
      float longest = 0;
      for (size_t i = 0; i < 4; ++i) longest = std::max(longest, (l->points[i] - l->points[(i + 1) % 4]).norm());
      if (longest > 0) {
        ++plates;
        EXPECT_GE(longest, 40.0f);
      }
    }
  }
  EXPECT_EQ(plates, 2);  // both satellites' plates in the formation view
  EXPECT_GT(texts, 30);
}

TEST_F(DashboardTest, OptionalElementsAppearWhenTheSnapshotHasThem) {
  Dashboard d({1280, 720}, atlas);
  Snapshot s = Synthetic(40.0, false);
  d.Observe(s);
  auto count = [&](const Snapshot& snap, const std::string& text) {
    int n = 0;
    for (const draw::Item& item : d.Compose(snap).items) {
      if (const auto* t = std::get_if<draw::Text>(&item.shape); t && t->utf8 == text) ++n;
    }
    return n;
  };
  EXPECT_EQ(count(s, "planned"), 0);
  EXPECT_EQ(count(s, "tangency"), 0);
  s.planned_path = {{-60, 0, 80}, {-40, 0, 60}, {-30, 0, 40}};
  s.SetMarker("tangency", {-30, 0, 40});
  s.SetMarker("entry", {-10, 0, 20});
  s.SetMarker("tangency", {-30, 0, 40});  // moves it, adds none
  s.reference_path = {{0, 0, 100}, {100, 0, 0}, {0, 0, -100}};
  EXPECT_EQ(count(s, "planned"), 1);  // its legend entry
  EXPECT_EQ(count(s, "tangency"), 1);
  EXPECT_EQ(count(s, "entry"), 1);
  EXPECT_EQ(count(s, "reference orbit"), 1);
  s.u_dem = Eigen::Vector3d(0.2, 0, 0);
  d.Observe(s);
  EXPECT_EQ(count(s, "demanded"), 1);  // the control plot shows a demand once there is one
}

TEST_F(DashboardTest, TheThreeDViewDrawsTheZoneAsASphereAndAllThreeAxes) {
  ViewOptions v{1280, 720, true, 35.0, 25.0};
  Dashboard d(v, atlas);
  const Snapshot s = Synthetic(40.0, false);
  d.Observe(s);
  int meshes = 0, axis_labels = 0;
  for (const draw::Item& item : d.Compose(s).items) {
    if (const auto* m = std::get_if<draw::Mesh>(&item.shape)) {
      ++meshes;
      // the sphere's silhouette is the zone's ring: its radius in clip units × half the view width
      const Eigen::Vector4f edge = m->view_projection * Eigen::Vector4f(40.0f * std::cos(0.3f), 0, 0, 1);
      const Layout layout = LayoutOf(v);
      EXPECT_NEAR(std::abs(edge.x()) * 0.5f * layout.formation.w,
                  40.0 * std::cos(0.3) * d.FormationScale() * std::abs(std::cos(DegToRad(35.0))), 0.5);
    }
    if (const auto* t = std::get_if<draw::Text>(&item.shape)) {
      axis_labels += t->utf8 == "x along-track" || t->utf8 == "y normal" || t->utf8 == "z radial";
    }
  }
  EXPECT_EQ(meshes, 1);
  EXPECT_EQ(axis_labels, 3);
  // the Oxz preset shows y as a dot: two axis labels
  Dashboard oxz({1280, 720}, atlas);
  oxz.Observe(s);
  int oxz_labels = 0;
  for (const draw::Item& item : oxz.Compose(s).items) {
    if (const auto* t = std::get_if<draw::Text>(&item.shape)) {
      oxz_labels += t->utf8 == "x along-track" || t->utf8 == "y normal" || t->utf8 == "z radial";
    }
  }
  EXPECT_EQ(oxz_labels, 2);
}

TEST_F(DashboardTest, WithTheAirOffThereAreNoStreaksFlowArrowsOrPlateForces) {
  // what a frame draws in the air's colour, and the labels that speak of the air
  auto air_things = [&](const Snapshot& s) {
    Dashboard d({1280, 720}, atlas);
    d.Observe(s);
    int flow = 0, forces = 0;
    std::vector<std::string> labels;
    for (const draw::Item& item : d.Compose(s).items) {
      if (const auto* t = std::get_if<draw::Text>(&item.shape)) {
        if (t->utf8.find("air") != std::string::npos || t->utf8 == "drag" || t->utf8 == "lift") labels.push_back(t->utf8);
      }
      const draw::Color* c = nullptr;
      if (const auto* l = std::get_if<draw::Polyline>(&item.shape)) c = &l->color;
      if (const auto* f = std::get_if<draw::Triangles>(&item.shape)) c = &f->color;
      if (c == nullptr) continue;
      flow += c->r == theme::kFlow.r && c->g == theme::kFlow.g && c->b == theme::kFlow.b;
      forces += (c->r == theme::kDrag.r && c->g == theme::kDrag.g && c->b == theme::kDrag.b) ||
                (c->r == theme::kLift.r && c->g == theme::kLift.g && c->b == theme::kLift.b);
    }
    return std::tuple{flow, forces, labels};
  };
  Snapshot s = Synthetic(0.0, false);
  const auto [flow_on, forces_on, labels_on] = air_things(s);
  EXPECT_GT(flow_on, 20);  // streaks and the close-up's arrows
  EXPECT_GT(forces_on, 2);
  EXPECT_EQ(labels_on, (std::vector<std::string>{"← oncoming air", "← air", "drag", "lift"}));
  s.air = false;
  const auto [flow_off, forces_off, labels_off] = air_things(s);
  EXPECT_EQ(flow_off, 0);
  EXPECT_EQ(forces_off, 0);
  EXPECT_EQ(labels_off, (std::vector<std::string>{"air off (gravity alone)", "air off: no plate forces"}));
}

TEST_F(DashboardTest, EveryPlotTheSceneAcceptsDrawsItsOwnTitleAndNoOtherNameDraws) {
  std::set<std::string> titles;
  for (const std::string_view name : PlotNames()) {
    ViewOptions view{1280, 720};
    view.plots = {std::string(name)};
    Dashboard d(view, atlas);
    const Snapshot s = Synthetic(10.0, false);
    d.Observe(s);
    const draw::DrawList list = d.Compose(s);
    const Layout l = LayoutOf(view);
    // the chart's title: bold text in the strip
    std::string title;
    for (const draw::Item& item : list.items) {
      const auto* t = std::get_if<draw::Text>(&item.shape);
      if (t && t->font == draw::Font::kSansBold && Inside(l.plots, {t->pos.x(), t->pos.y(), 0, 0})) title = t->utf8;
    }
    EXPECT_FALSE(title.empty()) << name;
    titles.insert(title);
  }
  EXPECT_EQ(titles.size(), PlotNames().size());  // sixteen different charts, none drawn in place of another
  ViewOptions bad{1280, 720};
  bad.plots = {"wind"};
  Dashboard d(bad, atlas);
  const Snapshot s = Synthetic(10.0, false);
  d.Observe(s);
  EXPECT_THROW(d.Compose(s), std::invalid_argument);
}

TEST(PlotTable, HoldsTheNamesTheSceneAcceptsInTheirOrderAndNoOther) {
  // the common charts, then each family's
  std::vector<std::string_view> names;
  const auto add = [&](std::span<const NamedPlot> table) {
    for (const auto& [name, plot] : table) {
      names.push_back(name);
      EXPECT_EQ(FindPlot(name), plot) << name;
    }
  };
  // the common charts, then each family's, in the order the families register
  add(PlotTable());
  for (const ControllerFamily* family : ControllerFamilies()) {
    const FamilyView* view = FamilyViewOf(family->name);
    std::vector<std::string_view> drawn;
    if (view) {
      add(view->plots);
      for (const auto& [name, plot] : view->plots) drawn.push_back(name);
    }
    // a view draws exactly the plots its family declares
    EXPECT_EQ(drawn, std::vector<std::string_view>(family->plots.begin(), family->plots.end())) << family->name;
  }
  EXPECT_EQ(names, std::vector<std::string_view>(PlotNames().begin(), PlotNames().end()));
  EXPECT_EQ(FindPlot("wind"), nullptr);
}

TEST(FamilyViews, EachIsOfAFamilyTheSceneCompilesAndFoundByItsName) {
  std::set<std::string_view> engine_families;
  for (const ControllerFamily* family : ControllerFamilies()) engine_families.insert(family->name);
  for (const FamilyView* view : FamilyViews()) {
    EXPECT_EQ(engine_families.count(view->family), 1u) << view->family;
    EXPECT_EQ(FamilyViewOf(view->family), view);
  }
  EXPECT_EQ(FamilyViewOf(""), nullptr);
  EXPECT_EQ(FamilyViewOf("avoidance"), nullptr);  // draws with the common parts only
}

TEST_F(DashboardTest, AThrustManoeuvreShowsItsEngineInsteadOfThePlates) {
  // §8's engine at 1e-4 m/s², burning for the 1000 s so far along α = 30°, β = 10°
  Snapshot s = Synthetic(0.0, false);
  Vector6d secular_m;
  secular_m << 3 * 151.7, 0, 0, 4 * 151.7, 0, 0;  // |X| = 5 K
  s.family = "thrust";
  s.family_state = std::make_shared<const ThrustShown>(151.7, 1e-4, secular_m);
  s.control_effort_s = 1000.0;
  const double a = DegToRad(30.0), b = DegToRad(10.0);
  s.u = s.u_cmd = s.u_dem = Eigen::Vector3d(std::cos(a) * std::cos(b), std::sin(b), std::sin(a) * std::cos(b));
  Dashboard d({1280, 720}, atlas);
  d.Observe(s);
  std::map<std::string, std::string> numbers;  // label → the value right of it on its row
  std::vector<std::string> texts;  // of the close-up and the numbers
  const draw::DrawList list = d.Compose(s);
  const Layout l = LayoutOf({1280, 720});
  std::map<float, std::string> row_label;
  for (const draw::Item& item : list.items) {
    const auto* t = std::get_if<draw::Text>(&item.shape);
    if (t == nullptr) continue;
    if (Inside(l.close_up, {t->pos.x(), t->pos.y(), 0, 0})) texts.push_back(t->utf8);
    if (!Inside(l.numbers, {t->pos.x(), t->pos.y(), 0, 0})) continue;
    texts.push_back(t->utf8);
    if (t->halign == draw::Align::kStart) row_label[t->pos.y()] = t->utf8;
    else numbers[row_label[t->pos.y()]] = t->utf8;
  }
  EXPECT_EQ(numbers["thrust-on time"], "1000 s");
  EXPECT_EQ(numbers["Δv used"], "0.100 m/s");  // a · t
  EXPECT_EQ(numbers["to the target |X|"], "5.000 K");
  for (const char* gone : {"J = ∫|u|² dt", "u realised", "Δα = θ1 − θ2", "drag", "lift", "commanded"}) {
    EXPECT_EQ(std::count(texts.begin(), texts.end(), gone), 0) << gone;
  }
  EXPECT_EQ(std::count(texts.begin(), texts.end(), "α (in the orbit plane) = +30.0°"), 1);
  EXPECT_EQ(std::count(texts.begin(), texts.end(), "β (out of the plane) = +10.0°"), 1);
  EXPECT_EQ(std::count(texts.begin(), texts.end(), "engine on, a = 1.00e-04 m/s²"), 1);
  // the close-up's arrows point along α and β: the one of the α dial from its centre at 30° up
  int along_alpha = 0;
  for (const draw::Item& item : list.items) {
    const auto* line = std::get_if<draw::Polyline>(&item.shape);
    if (line == nullptr || line->points.size() != 2 || !Inside(l.close_up, {line->points[0].x(), line->points[0].y(), 0, 0})) continue;
    const draw::Vec2 v = line->points[1] - line->points[0];
    along_alpha += line->color.r == theme::kDrag.r && std::abs(std::atan2(-v.y(), v.x()) - a) < 1e-4;
  }
  EXPECT_EQ(along_alpha, 1);
  // and once the engine is off, no arrows and "engine off"
  s.u = s.u_cmd = s.u_dem = Eigen::Vector3d::Zero();
  texts.clear();
  for (const draw::Item& item : d.Compose(s).items) {
    if (const auto* t = std::get_if<draw::Text>(&item.shape)) texts.push_back(t->utf8);
  }
  EXPECT_EQ(std::count(texts.begin(), texts.end(), "engine off, a = 1.00e-04 m/s²"), 1);
  EXPECT_EQ(std::count(texts.begin(), texts.end(), "α (in the orbit plane)"), 1);
}

}  // namespace
}  // namespace aeroform::dashboard
