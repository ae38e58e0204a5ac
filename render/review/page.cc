#include "render/review/page.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "engine/io/assets.h"
#include "engine/io/files.h"
#include "render/dashboard/family_view.h"
#include "render/review/base64.h"

namespace aeroform::review {
namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

// The page draws at most this many points per series: two per bucket (its lowest and highest, in
// the order they came) and the last row; a 1000-pixel plot shows no more.
constexpr int64_t kBuckets = 2048;
constexpr int64_t kCursorStops = 2000;  // cursor positions of a run without frames

// The dashboard's charts (render/dashboard/plots.cc) as telemetry columns; the hodograph is no
// time series, and the error |r − r_ref| is not in the telemetry, so "error" shows the position.
constexpr dashboard::ReviewPlot kPlots[] = {
    {"control", "control u1 (along-track)", {"u1_cmd", "u1", "u1_dem"}},
    {"angles", "plate angle θ [deg]", {"theta1_cmd_deg", "theta1_deg", "theta2_deg"}},
    {"phi", "plate angle φ [deg]", {"phi1_deg", "phi2_deg"}},
    {"rates", "plate slew rate [deg/s]", {"rate1_deg_s", "rate2_deg_s"}},
    {"distance", "distance in Oxz and zone [m]", {"distance_m", "zone_radius_m"}},
    {"clearance", "clearance to the zone [m]", {"clearance_m"}},
    {"zone", "zone radius [m]", {"zone_radius_t_m", "zone_radius_m"}},
    {"lateral", "lateral control ũ2, ũ3", {"u2_dem", "u2", "u3_dem", "u3"}},
    {"error", "relative position [m]", {"rel_x_m", "rel_y_m", "rel_z_m"}},
    {"density", "density [kg/m³]", {"rho1_kg_m3", "rho2_kg_m3"}},
    {"altitude", "geodetic height [m]", {"height1_m", "height2_m"}},
    {"linear_difference", "position and its linear twin [m]", {"rel_x_m", "linear_rel_x_m", "rel_z_m", "linear_rel_z_m"}},
};

// The review plot called `name`: a common one or a family's (render/dashboard/family_view.h), or null.
const dashboard::ReviewPlot* ReviewPlotOf(std::string_view name) {
  for (const dashboard::ReviewPlot& p : kPlots) {
    if (name == p.name) return &p;
  }
  for (const dashboard::FamilyView* view : dashboard::FamilyViews()) {
    for (const dashboard::ReviewPlot& p : view->review_plots) {
      if (name == p.name) return &p;
    }
  }
  return nullptr;
}

template <class T>
std::string Encode(const std::vector<T>& v) {
  return Base64(reinterpret_cast<const uint8_t*>(v.data()), v.size() * sizeof(T));
}

bool AllNan(const Telemetry& t, size_t c) {
  for (int64_t r = 0; r < t.rows; ++r) {
    if (!std::isnan(t.At(r, c))) return false;
  }
  return true;
}

// The rows the cursor stops at: the frames' rows, or evenly spaced rows of a run without frames.
std::vector<int64_t> CursorRows(const RunFolder& run) {
  std::vector<int64_t> rows;
  if (run.frame_count > 0) {
    for (int64_t i = 0; i < run.frame_count; ++i) rows.push_back(i * run.frame_interval_steps);
    return rows;
  }
  const int64_t n = run.telemetry.rows, stride = std::max<int64_t>(1, (n + kCursorStops - 1) / kCursorStops);
  for (int64_t r = 0; r < n; r += stride) rows.push_back(r);
  if (rows.back() != n - 1) rows.push_back(n - 1);
  return rows;
}

// For plots: every row of a short run; else per bucket of rows its lowest and highest value in the
// order they came (at the bucket's first and middle time), then the last row.
Json Display(const Telemetry& t, const std::vector<size_t>& kept, size_t time) {
  Json out = Json::object();
  if (t.rows <= 2 * kBuckets) {
    std::vector<double> x(t.rows);
    for (int64_t r = 0; r < t.rows; ++r) x[r] = t.At(r, time);
    out["t_s"] = Encode(x);
    for (size_t c : kept) {
      std::vector<float> y(t.rows);
      for (int64_t r = 0; r < t.rows; ++r) y[r] = static_cast<float>(t.At(r, c));
      out["columns"][t.columns[c]] = Encode(y);
    }
    return out;
  }
  const auto first = [&](int64_t b) { return b * t.rows / kBuckets; };
  std::vector<double> x;
  for (int64_t b = 0; b < kBuckets; ++b) {
    x.push_back(t.At(first(b), time));
    x.push_back(t.At((first(b) + first(b + 1)) / 2, time));
  }
  x.push_back(t.At(t.rows - 1, time));
  out["t_s"] = Encode(x);
  for (size_t c : kept) {
    std::vector<float> y;
    for (int64_t b = 0; b < kBuckets; ++b) {
      int64_t lo = -1, hi = -1;
      for (int64_t r = first(b); r < first(b + 1); ++r) {
        const double v = t.At(r, c);
        if (std::isnan(v)) continue;
        if (lo < 0 || v < t.At(lo, c)) lo = r;
        if (hi < 0 || v > t.At(hi, c)) hi = r;
      }
      const float nan = std::nanf("");
      const float a = lo < 0 ? nan : static_cast<float>(t.At(std::min(lo, hi), c));
      const float z = lo < 0 ? nan : static_cast<float>(t.At(std::max(lo, hi), c));
      y.push_back(a);
      y.push_back(z);
    }
    y.push_back(static_cast<float>(t.At(t.rows - 1, c)));
    out["columns"][t.columns[c]] = Encode(y);
  }
  return out;
}

// Where a flag column is set, as [from, to] in s; spans closer than a bucket's width join, so that
// chatter shows as one band, not thousands.
Json Spans(const Telemetry& t, size_t time, const char* flag) {
  Json out = Json::array();
  const int c = t.Find(flag);
  if (c < 0) return out;
  const double join_s = (t.At(t.rows - 1, time) - t.At(0, time)) / kBuckets;
  for (int64_t r = 0; r < t.rows; ++r) {
    if (!(t.At(r, c) > 0.5)) continue;
    const double from = t.At(r, time);
    while (r + 1 < t.rows && t.At(r + 1, c) > 0.5) ++r;
    const double to = t.At(r, time);
    if (!out.empty() && from - out.back()[1].get<double>() <= join_s) {
      out.back()[1] = to;
    } else {
      out.push_back({from, to});
    }
  }
  return out;
}

void AddEvent(Json& events, double t_s, const std::string& kind, const std::string& label) {
  if (std::isfinite(t_s)) events.push_back({{"t_s", t_s}, {"kind", kind}, {"label", label}});
}

// The moments a reviewer looks for: the manoeuvre's start and tangency, zone entries, re-plans and
// the closest approach (the largest violation when the zone was entered).
Json Events(const RunFolder& run, size_t time) {
  Json events = Json::array();
  const Json results = run.summary.value("results", Json::object());
  const auto at = [&](const char* key) {
    return results.contains(key) && results[key].is_number() ? results[key].get<double>() : std::nan("");
  };
  AddEvent(events, at("start_time_s"), "start", "manoeuvre start");
  AddEvent(events, at("tangency_time_s"), "tangency", "tangency");
  if (results.contains("replan_times_s") && results["replan_times_s"].is_array()) {
    for (const Json& t : results["replan_times_s"]) AddEvent(events, t.get<double>(), "replan", "re-plan");
  }
  const Telemetry& t = run.telemetry;
  if (const int v = t.Find("zone_violated"); v >= 0) {
    for (int64_t r = 0; r < t.rows; ++r) {
      if (t.At(r, v) > 0.5 && (r == 0 || !(t.At(r - 1, v) > 0.5))) AddEvent(events, t.At(r, time), "entry", "zone entry");
    }
  }
  const int clearance = t.Find("clearance_m");
  int64_t worst = -1;
  for (int64_t r = 0; clearance >= 0 && r < t.rows; ++r) {
    const double c = t.At(r, clearance);
    if (!std::isnan(c) && (worst < 0 || c < t.At(worst, clearance))) worst = r;
  }
  if (worst >= 0 && t.At(worst, clearance) < 0.0) {
    std::ostringstream label;
    label.precision(3);
    label << "largest violation (" << -t.At(worst, clearance) << " m inside)";
    AddEvent(events, t.At(worst, time), "violation", label.str());
  } else {
    AddEvent(events, at("min_distance_time_s"), "closest", "closest approach");
  }
  std::stable_sort(events.begin(), events.end(),
                   [](const Json& a, const Json& b) { return a["t_s"].get<double>() < b["t_s"].get<double>(); });
  return events;
}

Json Plots(const RunFolder& run, const std::vector<size_t>& kept) {
  const auto has = [&](const char* name) {
    for (size_t c : kept) {
      if (run.telemetry.columns[c] == name) return true;
    }
    return false;
  };
  Json plots = Json::array();
  for (const std::string& name : run.plots) {
    const dashboard::ReviewPlot* p = ReviewPlotOf(name);
    if (!p) continue;
    Json columns = Json::array();
    for (const char* c : p->columns) {
      if (c && has(c)) columns.push_back(c);
    }
    // without a zone the distance is drawn alone, as the dashboard titles it then
    const bool alone = name == "distance" && columns.size() == 1;
    if (!columns.empty()) plots.push_back({{"title", alone ? "distance [m]" : p->title}, {"columns", columns}});
  }
  if (plots.empty() && has("distance_m")) plots.push_back({{"title", "distance [m]"}, {"columns", {"distance_m"}}});
  return plots;
}

std::string ReadAsset(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw IoError("cannot read the review page's asset '" + file.string() + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void ReplaceOnce(std::string& text, std::string_view marker, const std::string& with) {
  const size_t at = text.find(marker);
  if (at == std::string::npos) throw IoError("the review page's template has no " + std::string(marker));
  text.replace(at, marker.size(), with);
}

std::string EscapeHtml(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace

Json RunData(const RunFolder& run, const fs::path& page_dir) {
  const Telemetry& t = run.telemetry;
  const size_t time = static_cast<size_t>(t.Find("t_s"));
  std::vector<size_t> kept;  // columns with a number somewhere
  for (size_t c = 0; c < t.columns.size(); ++c) {
    if (c != time && !AllNan(t, c)) kept.push_back(c);
  }
  std::error_code ec;
  const fs::path from = fs::weakly_canonical(fs::absolute(page_dir), ec);
  std::string dir = fs::relative(fs::weakly_canonical(fs::absolute(run.dir), ec), from, ec).generic_string();
  if (dir.empty()) dir = ".";

  Json j;
  j["name"] = run.name;
  j["dir"] = dir;
  j["step_s"] = run.step_s;
  j["period_s"] = run.period_s;
  j["video_fps"] = run.video_fps;
  j["frames"] = {{"count", run.frame_count}, {"width_px", run.width_px}, {"height_px", run.height_px},
                 {"missing", Json::array()}};
  for (int64_t i = 0; i < run.frame_count; ++i) {
    if (!run.frame_present[i]) j["frames"]["missing"].push_back(i);
  }
  // a frame of the state after the last step has no row: its time, and no values (NaN)
  const std::vector<int64_t> rows = CursorRows(run);
  const double nan = std::nan("");
  std::vector<double> cursor_t;
  const double last_t = t.At(t.rows - 1, time);
  for (int64_t r : rows) cursor_t.push_back(r < t.rows ? t.At(r, time) : last_t + static_cast<double>(r - t.rows + 1) * run.step_s);
  j["cursor"]["t_s"] = Encode(cursor_t);
  j["cursor"]["columns"] = Json::object();
  for (size_t c : kept) {
    std::vector<double> v;
    for (int64_t r : rows) v.push_back(r < t.rows ? t.At(r, c) : nan);
    j["cursor"]["columns"][t.columns[c]] = Encode(v);
  }
  j["display"] = Display(t, kept, time);
  j["plots"] = Plots(run, kept);
  j["events"] = Events(run, time);
  j["spans"] = {{"saturated", Spans(t, time, "saturated")}, {"unrealisable", Spans(t, time, "unrealisable")},
                {"zone_violated", Spans(t, time, "zone_violated")}};
  j["summary"] = run.summary;
  j["scene_toml"] = run.scene_toml;
  return j;
}

std::string ReviewPage(std::span<const RunFolder> runs, const fs::path& page_dir, const std::string& assets_dir) {
  const fs::path dir = fs::path(assets_dir) / "review";
  Json data;
  data["format"] = 1;
  data["runs"] = Json::array();
  std::string title;
  for (const RunFolder& run : runs) {
    data["runs"].push_back(RunData(run, page_dir));
    title += (title.empty() ? "" : " · ") + run.name;
  }
  std::string text = data.dump(-1, ' ', false, Json::error_handler_t::replace);
  // inside <script>, "</" could end the element; "<\/" is the same JSON
  for (size_t at = text.find("</"); at != std::string::npos; at = text.find("</", at + 3)) text.replace(at, 2, "<\\/");
  std::string page = ReadAsset(dir / "review.html");
  ReplaceOnce(page, "@TITLE@", EscapeHtml("aeroform review: " + title));
  ReplaceOnce(page, "/*@UPLOT_CSS@*/", ReadAsset(dir / "uplot" / "uPlot.min.css"));
  ReplaceOnce(page, "/*@STYLE@*/", ReadAsset(dir / "review.css"));
  ReplaceOnce(page, "/*@UPLOT@*/", ReadAsset(dir / "uplot" / "uPlot.iife.min.js"));
  ReplaceOnce(page, "/*@SCRIPT@*/", ReadAsset(dir / "review.js"));
  ReplaceOnce(page, "@DATA@", text);
  return page;
}

void WriteReviewPage(std::span<const fs::path> run_dirs, const fs::path& page_file) {
  std::vector<RunFolder> runs;
  for (const fs::path& d : run_dirs) runs.push_back(LoadRunFolder(d));
  const fs::path page_dir = page_file.has_parent_path() ? page_file.parent_path() : fs::path(".");
  WriteFileAtomic(page_file, ReviewPage(runs, page_dir, AssetsDir()));
}

}  // namespace aeroform::review
