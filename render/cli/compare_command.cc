#include "render/cli/compare_command.h"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <set>
#include <utility>
#include <vector>

#include "engine/output/files.h"
#include "render/cli/common.h"
#include "render/image/image.h"

namespace aeroform::cli {

// Compares two PNGs or two folders of them; 0 when they agree, 1 when not.
int Compare(const std::string& a, const std::string& b, int tolerance, double max_fraction,
            const std::string& diff) {
  namespace fs = std::filesystem;
  std::vector<std::pair<fs::path, fs::path>> pairs;
  const bool dirs = fs::is_directory(a) && fs::is_directory(b);
  if (dirs) {
    std::set<std::string> names;
    for (const std::string& d : {a, b}) {
      for (const auto& e : fs::directory_iterator(d)) {
        if (e.path().extension() == ".png") names.insert(e.path().filename().string());
      }
    }
    for (const std::string& n : names) pairs.emplace_back(fs::path(a) / n, fs::path(b) / n);
  } else if (fs::is_regular_file(a) && fs::is_regular_file(b)) {
    pairs.emplace_back(a, b);
  } else {
    std::cerr << "aeroform: compare needs two PNG files or two folders, got '" << a << "' and '"
              << b << "'\n";
    return kExitBadInput;
  }
  if (dirs && !diff.empty()) {
    try {
      PrepareOutputDir(diff);
    } catch (const IoError& e) {
      std::cerr << "aeroform: " << e.what() << "\n";
      return kExitIo;
    }
  }
  int mismatches = 0;
  for (const auto& [pa, pb] : pairs) {
    const std::string name = dirs ? pa.filename().string() : pa.string() + " vs " + pb.string();
    if (!fs::exists(pa) || !fs::exists(pb)) {
      std::cout << name << ": only in " << (fs::exists(pa) ? a : b) << "\n";
      ++mismatches;
      continue;
    }
    image::Difference d;
    try {
      d = image::Compare(image::ReadPng(pa.string()),
                                   image::ReadPng(pb.string()), tolerance);
    } catch (const std::runtime_error& e) {
      std::cerr << "aeroform: " << e.what() << "\n";
      return kExitBadInput;
    }
    const bool ok = d.same_size && d.differing_fraction <= max_fraction;
    char line[256];
    if (d.same_size) {
      std::snprintf(line, sizeof line, "%s: max %d, mean %.4f, differing %.4f %% %s", name.c_str(),
                    d.max_channel, d.mean_channel, 100.0 * d.differing_fraction, ok ? "ok" : "MISMATCH");
    } else {
      std::snprintf(line, sizeof line, "%s: sizes differ MISMATCH", name.c_str());
    }
    std::cout << line << "\n";
    if (!ok) {
      ++mismatches;
      if (!diff.empty() && d.same_size) {
        const fs::path out = dirs ? fs::path(diff) / ("diff_" + pa.filename().string()) : fs::path(diff);
        try {
          WriteFileAtomic(out, image::EncodePng(d.diff));
        } catch (const std::exception& e) {
          std::cerr << "aeroform: " << e.what() << "\n";
          return kExitIo;
        }
      }
    }
  }
  std::cout << pairs.size() - static_cast<size_t>(mismatches) << " agree, " << mismatches
            << " differ\n";
  return mismatches == 0 ? kExitOk : kExitRunFailed;
}

}  // namespace aeroform::cli
