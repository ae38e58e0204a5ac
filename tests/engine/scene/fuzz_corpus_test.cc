// The fuzzer's regression corpus (tests/fuzz/corpus/): inputs it found or that guard what it
// found, replayed through the fuzz target's own function in every build, ASan included.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/fuzz/scene_fuzz_target.h"

namespace aeroform {
namespace {

namespace fs = std::filesystem;

TEST(FuzzCorpus, EveryInputParsesOrIsRejectedWithMessages) {
  int inputs = 0;
  for (const auto& e : fs::directory_iterator(AEROFORM_SOURCE_DIR "/tests/fuzz/corpus")) {
    std::ifstream in(e.path(), std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    const std::string text = s.str();
    const auto* bytes = reinterpret_cast<const uint8_t*>(text.data());
    fuzz::ParseAndCompile(bytes, text.size());
    EXPECT_TRUE(fuzz::ResolvedSceneParsesBack(bytes, text.size())) << e.path();
    // and what the program would print: every problem has a message
    const auto parsed = ParseScene(text, e.path().filename().string());
    for (const Diagnostic& d : parsed.diagnostics) EXPECT_FALSE(d.message.empty()) << e.path();
    ++inputs;
  }
  EXPECT_GE(inputs, 1);
}

}  // namespace
}  // namespace aeroform
