#pragma once
// The repository's scene files, for the tests that check every shipped scene's pictures.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace aeroform::testing {

/// The shipped scene files in name order: the study files (kind = "study") or the runs.
inline std::vector<std::filesystem::path> ShippedScenes(bool studies) {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::directory_iterator(AEROFORM_SOURCE_DIR "/scenes")) {
    if (e.path().extension() != ".toml") continue;
    std::ifstream in(e.path());
    std::stringstream text;
    text << in.rdbuf();
    if ((text.str().find("kind = \"study\"") != std::string::npos) == studies) out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace aeroform::testing
