// libFuzzer target: scene text → parse → compile. Build with
//   CC=clang CXX=clang++ cmake -B build-fuzz -DAEROFORM_FUZZ=ON -DAEROFORM_BUILD_TESTS=OFF -DAEROFORM_BUILD_BENCHMARKS=OFF
//   cmake --build build-fuzz --target aeroform_scene_fuzz
// and run it on a copy of the scenes and the regression corpus (docs/development.md).
#include "tests/fuzz/scene_fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  aeroform::fuzz::ParseAndCompile(data, size);
  return 0;
}
