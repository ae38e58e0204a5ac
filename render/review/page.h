#pragma once
// The review page of one run, or of several side by side: one HTML file with the page's script,
// uPlot (assets/review/) and the runs' data inlined, the frames referenced relatively
// (docs/manual.md, "Review pages").
#include <filesystem>
#include <span>
#include <string>

#include <nlohmann/json.hpp>

#include "render/review/run_folder.h"

namespace aeroform::review {

/// What the page's script reads of one run: its frames, the telemetry at the cursor's positions
/// (exact) and decimated for the plots, its events and spans, the summary and the scene.
/// `page_dir` is where the page will be, for the frames' relative paths.
nlohmann::ordered_json RunData(const RunFolder& run, const std::filesystem::path& page_dir);

/// The whole page for `runs` (one or more), to be written into `page_dir`; reads its script,
/// styles and uPlot from `assets_dir`/review.
std::string ReviewPage(std::span<const RunFolder> runs, const std::filesystem::path& page_dir,
                       const std::string& assets_dir);

/// Loads each folder, builds the page and writes it atomically to `page_file`. Throws ReviewError
/// for a folder that cannot be reviewed (nothing written), IoError when the page cannot be written.
void WriteReviewPage(std::span<const std::filesystem::path> run_dirs, const std::filesystem::path& page_file);

}  // namespace aeroform::review
