// libFuzzer target: the command line. Each line of the input is one argument of
// `aeroform LINE1 LINE2 ...`, run in process (aeroform::cli::Main) in a scratch folder that holds a
// small run scene s.toml (20 s), a study st.toml over it and two PNGs a.png, b.png; whatever a run
// writes there is removed after it. Arguments that pace, stream or spawn (--realtime, -o -,
// --video) or lengthen runs (duration) are skipped: they only make the fuzzer wait.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include "render/cli/main.h"
#include "render/image/image.h"
#include "tests/fuzz/scratch.h"

namespace {

namespace fs = std::filesystem;

const fs::path& Scratch() {
  static const fs::path dir = [] {
    const fs::path d = aeroform::fuzz::MakeScratch("aeroform_cli_fuzz");
    std::ofstream(d / "s.toml") << "[time]\nduration_s = 20\n[view]\nwidth_px = 64\nheight_px = 64\n";
    std::ofstream(d / "st.toml") << "kind = \"study\"\n[study]\nbase = \"s.toml\"\nparameter = "
                                    "\"satellites.sat2.theta0_deg\"\nvalues = [0, 45]\ncollect = [\"min_distance_m\"]\n";
    aeroform::image::Rgb8 image{4, 4, std::vector<uint8_t>(48, 128)};
    auto write_png = [&](const char* name) {
      const std::vector<uint8_t> bytes = aeroform::image::EncodePng(image);
      std::ofstream(d / name, std::ios::binary)
          .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    };
    write_png("a.png");
    image.pixels[5] = 0;  // b.png differs from a.png in one channel of one pixel
    write_png("b.png");
    return d;
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  if (input.find('\0') != std::string_view::npos || size > 512) return 0;
  for (const char* slow : {"realtime", "video", "duration", "-o\n-", "--output\n-"}) {
    if (input.find(slow) != std::string_view::npos) return 0;
  }
  std::vector<std::string> args = {"aeroform"};
  for (size_t start = 0; start <= input.size();) {
    const size_t end = std::min(input.find('\n', start), input.size());
    args.emplace_back(input.substr(start, end - start));
    start = end + 1;
  }
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const fs::path dir = Scratch();
  const fs::path here = fs::current_path();
  fs::current_path(dir);
  (void)aeroform::cli::Main(static_cast<int>(args.size()), argv.data());
  fs::current_path(here);
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name != "s.toml" && name != "st.toml" && name != "a.png" && name != "b.png") fs::remove_all(e.path());
  }
  return 0;
}
