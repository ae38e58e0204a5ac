#include "render/review/run_folder.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>

#include "engine/scene/scene.h"
#include "render/frames/frame_sink.h"
#include "render/image/image.h"

namespace aeroform::review {
namespace fs = std::filesystem;
namespace {

std::string ReadWhole(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ReviewError(file.string() + ": cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// A number of the summary, or `fallback` when it is absent or null.
double NumberAt(const nlohmann::ordered_json& j, const char* section, const char* key, double fallback) {
  if (!j.contains(section) || !j[section].is_object() || !j[section].contains(key)) return fallback;
  const auto& v = j[section][key];
  return v.is_number() ? v.get<double>() : fallback;
}

// Which frames are on disk; a frame file beyond the run's count is from another run.
void FindFrames(RunFolder& r) {
  r.frame_present.assign(r.frame_count, false);
  const fs::path frames = r.dir / "frames";
  if (!fs::is_directory(frames)) return;
  for (const fs::directory_entry& e : fs::directory_iterator(frames)) {
    const std::string name = e.path().filename().string();
    const std::optional<int64_t> i = frames::FrameIndexOf(name);
    if (!i) continue;
    if (*i >= r.frame_count) {
      throw ReviewError((frames / name).string() + ": beyond the run's " + std::to_string(r.frame_count) +
                        " frames (summary.json valid_frames): the frames and the summary are not of one run");
    }
    r.frame_present[*i] = true;
  }
}

// Every frame must be the size the resolved scene draws (read from the PNG headers alone).
void CheckFrameSizes(const RunFolder& r) {
  for (int64_t i = 0; i < r.frame_count; ++i) {
    if (!r.frame_present[i]) continue;
    const fs::path file = r.dir / RunFolder::FrameFile(i);
    std::pair<int, int> size;
    try {
      size = image::ReadPngSize(file.string());
    } catch (const std::runtime_error& e) {
      throw ReviewError(e.what());
    }
    if (size != std::pair{r.width_px, r.height_px}) {
      throw ReviewError(file.string() + ": " + std::to_string(size.first) + "×" + std::to_string(size.second) +
                        " px, but scene.resolved.toml draws " + std::to_string(r.width_px) + "×" +
                        std::to_string(r.height_px) + ": the frames are not of this run");
    }
  }
}

// The telemetry must start at 0, step by the run's step and end where the summary says.
void CheckTelemetryTimes(const RunFolder& r) {
  const Telemetry& t = r.telemetry;
  const std::string file = (r.dir / "telemetry.csv").string();
  const int time = t.Find("t_s");
  if (time < 0) throw ReviewError(file + ": no t_s column");
  if (t.rows == 0) throw ReviewError(file + ": no rows");
  const double last = t.At(t.rows - 1, time);
  const double end = NumberAt(r.summary, "results", "final_time_s",
                              r.summary.value("valid_until_s", std::numeric_limits<double>::quiet_NaN()));
  const auto near = [](double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b)); };
  // a row per step taken, at the step's start; the summary's final time is after the last step
  if (std::isfinite(end) && !near(last + r.step_s, end) && !near(last, end)) {
    std::ostringstream m;
    m.precision(17);
    m << file << ": ends at t = " << last << " s, but summary.json at " << end
      << " s: the telemetry and the summary are not of one run";
    throw ReviewError(m.str());
  }
  if (t.rows > 1 && !near(t.At(1, time) - t.At(0, time), r.step_s)) {
    throw ReviewError(file + ": its step is not the summary's step_s: the telemetry and the summary are not of one run");
  }
  // the last frame may be the state after the last step, which has no row
  if (r.frame_count > 0 && (r.frame_count - 1) * r.frame_interval_steps > t.rows) {
    throw ReviewError(file + ": " + std::to_string(t.rows) + " rows, too few for the summary's " +
                      std::to_string(r.frame_count) + " frames: the telemetry and the summary are not of one run");
  }
}

void ReadScene(RunFolder& r) {
  const fs::path file = r.dir / "scene.resolved.toml";
  if (!fs::is_regular_file(file)) throw ReviewError(r.dir.string() + ": no scene.resolved.toml");
  r.scene_toml = ReadWhole(file);
  const Result<ParsedScene> scene = ParseScene(r.scene_toml, file.string());
  if (!scene.ok()) throw ReviewError(FormatAll(scene.diagnostics));
  const SceneSpec& s = scene.value->spec;
  if (s.kind == "study") throw ReviewError(r.dir.string() + ": a study's folder; a review page shows runs");
  r.name = s.name;
  r.plots = s.view.plots;
  r.width_px = static_cast<int>(s.view.width_px);
  r.height_px = static_cast<int>(s.view.height_px);
  r.video_fps = s.view.video_fps;
}

}  // namespace

int Telemetry::Find(std::string_view name) const {
  for (size_t i = 0; i < columns.size(); ++i) {
    if (columns[i] == name) return static_cast<int>(i);
  }
  return -1;
}

Telemetry ParseTelemetry(std::string_view text, const std::string& file) {
  Telemetry t;
  size_t line_start = 0;
  int line = 0;
  while (line_start < text.size()) {
    size_t line_end = text.find('\n', line_start);
    if (line_end == std::string_view::npos) line_end = text.size();
    const std::string_view row = text.substr(line_start, line_end - line_start);
    line_start = line_end + 1;
    ++line;
    size_t column = 0, field_start = 0;
    while (field_start <= row.size()) {
      size_t field_end = row.find(',', field_start);
      if (field_end == std::string_view::npos) field_end = row.size();
      const std::string_view field = row.substr(field_start, field_end - field_start);
      field_start = field_end + 1;
      if (line == 1) {
        t.columns.emplace_back(field);
        continue;
      }
      if (column >= t.columns.size()) break;
      double v = std::numeric_limits<double>::quiet_NaN();
      if (!field.empty()) {
        const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), v);
        if (ec != std::errc() || end != field.data() + field.size()) {
          throw ReviewError(file + ":" + std::to_string(line) + ": " + t.columns[column] + ": not a number: '" +
                            std::string(field) + "'");
        }
      }
      t.values.push_back(v);
      ++column;
    }
    if (line > 1 && column != t.columns.size()) {
      throw ReviewError(file + ":" + std::to_string(line) + ": " + std::to_string(column) + " fields, expected " +
                        std::to_string(t.columns.size()));
    }
    if (line > 1) ++t.rows;
  }
  if (t.columns.empty()) throw ReviewError(file + ": empty");
  return t;
}

std::string RunFolder::FrameFile(int64_t i) { return "frames/" + frames::FrameFileName(i); }

RunFolder LoadRunFolder(const fs::path& dir) {
  RunFolder r;
  r.dir = dir;
  if (!fs::is_directory(dir)) throw ReviewError(dir.string() + ": not a folder");
  for (const char* needed : {"telemetry.csv", "summary.json"}) {
    if (!fs::is_regular_file(dir / needed)) {
      throw ReviewError(dir.string() + ": no " + needed + "; a review page reads a run's folder (aeroform run SCENE -o DIR)");
    }
  }
  ReadScene(r);
  try {
    r.summary = nlohmann::ordered_json::parse(ReadWhole(dir / "summary.json"));
  } catch (const nlohmann::json::parse_error& e) {
    throw ReviewError((dir / "summary.json").string() + ": not JSON: " + e.what());
  }
  r.step_s = NumberAt(r.summary, "settings", "step_s", 0.0);
  r.period_s = NumberAt(r.summary, "settings", "orbital_period_s", 0.0);
  r.frame_interval_steps = static_cast<int64_t>(NumberAt(r.summary, "settings", "frame_interval_steps", 0.0));
  r.frame_count = r.summary.value("valid_frames", int64_t{0});
  if (!(r.step_s > 0.0) || r.frame_interval_steps < 1 || r.frame_count < 0) {
    throw ReviewError((dir / "summary.json").string() + ": no settings.step_s, settings.frame_interval_steps or valid_frames");
  }
  r.telemetry = ParseTelemetry(ReadWhole(dir / "telemetry.csv"), (dir / "telemetry.csv").string());
  CheckTelemetryTimes(r);
  FindFrames(r);
  CheckFrameSizes(r);
  return r;
}

}  // namespace aeroform::review
