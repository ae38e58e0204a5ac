// libFuzzer target: scene text → parse and validate, then the resolved scene must parse back to
// the same resolved scene (the writer and the reader agree). Fast; scene_fuzz.cc also compiles.
#include <cstdio>
#include <cstdlib>

#include "tests/fuzz/scene_fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (!aeroform::fuzz::ResolvedSceneParsesBack(data, size)) std::abort();  // a finding
  return 0;
}
