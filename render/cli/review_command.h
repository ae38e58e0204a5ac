#pragma once
// `aeroform review DIR... [-o FILE.html]`: a review page of one run folder, or of several side by
// side (render/review/page.h).
#include <filesystem>
#include <string>
#include <vector>

namespace aeroform::cli {

/// Writes the page (default DIR/review.html for one folder; -o is needed for several); 0 on
/// success, 2 when a folder cannot be reviewed (nothing written), 3 when the page cannot be written.
int Review(const std::vector<std::string>& dirs, const std::string& out, bool quiet);

}  // namespace aeroform::cli
