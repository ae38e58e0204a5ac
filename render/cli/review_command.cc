#include "render/cli/review_command.h"

#include <iostream>

#include "engine/io/files.h"
#include "render/cli/common.h"
#include "render/review/page.h"

namespace aeroform::cli {
namespace fs = std::filesystem;

int Review(const std::vector<std::string>& dirs, const std::string& out, bool quiet) {
  if (dirs.size() > 1 && out.empty()) {
    std::cerr << "aeroform review: -o FILE.html is needed for " << dirs.size() << " folders\n";
    return kExitBadInput;
  }
  const fs::path page = out.empty() ? fs::path(dirs.front()) / "review.html" : fs::path(out);
  if (fs::is_directory(page)) {
    std::cerr << "aeroform review: -o " << out << ": a folder; give the page's file name, e.g. " << (page / "review.html").string()
              << "\n";
    return kExitBadInput;
  }
  const std::vector<fs::path> folders(dirs.begin(), dirs.end());
  try {
    review::WriteReviewPage(folders, page);
  } catch (const review::ReviewError& e) {
    std::cerr << "aeroform review: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const IoError& e) {
    std::cerr << "aeroform review: " << e.what() << "\n";
    return kExitIo;
  }
  if (!quiet) std::cout << "review page: " << page.string() << "\n";
  return kExitOk;
}

}  // namespace aeroform::cli
