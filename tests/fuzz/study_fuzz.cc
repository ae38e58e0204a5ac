// libFuzzer target: a study and its base as one input, "STUDY TEXT\0BASE TEXT", written to
// study.toml and base.toml in a scratch folder; the study is planned (which follows its chain of
// bases: cycles, depth) and, when small (at most 4 points over a run of at most 300 steps), run.
// Seeds: each shipped study with its base (docs/development.md, "Fuzzing").
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "engine/scene/scene.h"
#include "engine/scene/study.h"
#include "engine/study/study.h"
#include "tests/fuzz/scratch.h"

namespace {

namespace fs = std::filesystem;

const fs::path& Scratch() {
  static const fs::path dir = aeroform::fuzz::MakeScratch("aeroform_study_fuzz");
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const size_t nul = input.find('\0');
  const std::string_view study = input.substr(0, nul);
  const std::string_view base = nul == std::string_view::npos ? std::string_view() : input.substr(nul + 1);
  const fs::path dir = Scratch();
  std::ofstream(dir / "study.toml", std::ios::binary | std::ios::trunc) << study;
  std::ofstream(dir / "base.toml", std::ios::binary | std::ios::trunc) << base;
  const auto parsed = aeroform::LoadScene((dir / "study.toml").string());
  if (!parsed.ok() || parsed.value->spec.kind != "study") return 0;
  const auto plan = aeroform::CompileStudy(*parsed.value);
  if (!plan.ok() || plan.value->values.size() > 4) return 0;
  const auto base_scene = aeroform::LoadScene(plan.value->base_file, plan.value->OverridesOf(0));
  if (!base_scene.ok() || base_scene.value->spec.kind != "run") return 0;
  const auto model = aeroform::CompileScene(*base_scene.value);
  if (!model.ok() || (*model.value)->n_ticks > 300) return 0;
  (void)aeroform::RunStudy(*plan.value, 1);
  return 0;
}
