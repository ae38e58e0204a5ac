#include "render/cli/compare_command.h"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <set>
#include <utility>
#include <vector>

#include "engine/io/files.h"
#include "render/cli/common.h"
#include "render/image/image.h"

namespace aeroform::cli {
namespace {

// "counted 152 px, largest cluster 48 px at (612, 300) 20x6, edges 30 px, max 37, mean 0.0123"
std::string Describe(const image::Comparison& d) {
  if (!d.same_size) return "sizes differ";
  char line[256];
  std::snprintf(line, sizeof line, "counted %lld px, largest cluster %lld px", static_cast<long long>(d.counted_px),
                static_cast<long long>(d.largest_cluster_px));
  std::string text = line;
  if (d.largest_cluster_px > 0) {
    std::snprintf(line, sizeof line, " at (%d, %d) %dx%d", d.cluster_x, d.cluster_y, d.cluster_w, d.cluster_h);
    text += line;
  }
  std::snprintf(line, sizeof line, ", edges %lld px, max %d, mean %.4f", static_cast<long long>(d.edge_px),
                d.max_channel, d.mean_channel);
  return text + line;
}

}  // namespace

// Compares two PNGs or two folders of them; 0 when they agree, 1 when not.
int Compare(const std::string& a, const std::string& b, const image::CompareOptions& options,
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
    image::Rgb8 expected;
    image::Comparison d;
    try {
      expected = image::ReadPng(pa.string());
      d = image::CompareImages(expected, image::ReadPng(pb.string()), options);
    } catch (const std::runtime_error& e) {
      std::cerr << "aeroform: " << e.what() << "\n";
      return kExitBadInput;
    }
    std::cout << name << ": " << Describe(d) << (d.agree ? " ok" : " MISMATCH") << "\n";
    if (d.agree) continue;
    ++mismatches;
    if (diff.empty() || !d.same_size) continue;
    const fs::path out = dirs ? fs::path(diff) / ("diff_" + pa.filename().string()) : fs::path(diff);
    try {
      WriteFileAtomic(out, image::EncodePng(image::DiffImage(expected, d)));
    } catch (const std::exception& e) {
      std::cerr << "aeroform: " << e.what() << "\n";
      return kExitIo;
    }
  }
  std::cout << pairs.size() - static_cast<size_t>(mismatches) << " agree, " << mismatches
            << " differ\n";
  return mismatches == 0 ? kExitOk : kExitRunFailed;
}

}  // namespace aeroform::cli
