#pragma once
// A run's output folder as the review page reads it: the telemetry, the summary, the resolved scene
// and which frames are there, checked to be of one run (docs/manual.md, "Review pages").
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace aeroform::review {

/// A folder that cannot be reviewed (exit code 2 at the command line); the message names the folder.
class ReviewError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// telemetry.csv as numbers, row-major; an empty cell is NaN.
struct Telemetry {
  std::vector<std::string> columns;
  std::vector<double> values;  // rows × columns
  int64_t rows = 0;

  double At(int64_t row, size_t column) const { return values[row * columns.size() + column]; }
  /// The column's index, or -1.
  int Find(std::string_view name) const;
};

/// Parses telemetry.csv's text; throws ReviewError naming `file` and the line.
Telemetry ParseTelemetry(std::string_view text, const std::string& file);

struct RunFolder {
  std::filesystem::path dir;
  std::string name;                 // the scene's name
  nlohmann::ordered_json summary;   // summary.json as written
  std::string scene_toml;           // scene.resolved.toml as written
  Telemetry telemetry;
  std::vector<std::string> plots;   // view.plots of the resolved scene
  double step_s = 1.0;
  double period_s = 0.0;            // the orbital period, for times in orbits
  double video_fps = 30.0;
  int64_t frame_interval_steps = 1;
  int64_t frame_count = 0;          // frames the run drew (summary valid_frames); 0: a run without frames
  std::vector<bool> frame_present;  // frames/frame_NNNNNN.png exists, per frame
  int width_px = 0, height_px = 0;  // of the frames (the resolved scene's view)

  /// The relative path of frame i from the run folder.
  static std::string FrameFile(int64_t i);
};

/// Reads and checks a run folder: throws ReviewError when something needed is missing, or when its
/// files are not of one run (telemetry and summary end at different times, frames of another size,
/// frames beyond the run's count).
RunFolder LoadRunFolder(const std::filesystem::path& dir);

}  // namespace aeroform::review
