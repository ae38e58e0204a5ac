// Flies the scene given on the command line and prints the final relative state r = r2 − r1 in
// frame O ([x, y, z, x', y', z'], m and m/s), as summary.json's final_relative_state has it.
#include <iostream>

#include "engine/core/number_text.h"
#include "engine/core/sim.h"
#include "engine/scene/scene.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: fly SCENE\n";
    return 2;
  }
  const auto scene = aeroform::LoadScene(argv[1]);
  if (!scene.ok()) {
    std::cerr << aeroform::FormatAll(scene.diagnostics);
    return 2;
  }
  const auto model = aeroform::CompileScene(*scene.value);
  if (!model.ok()) {
    std::cerr << aeroform::FormatAll(model.diagnostics);
    return 2;
  }
  aeroform::RunObserver observer;
  const aeroform::RunResult run = aeroform::Run(**model.value, observer, /*frames=*/false);
  const aeroform::Vector6d rel_O = run.final_state.sat[1].x_O - run.final_state.sat[0].x_O;
  for (int i = 0; i < 6; ++i) std::cout << (i > 0 ? "," : "") << aeroform::FormatNumber(rel_O[i]);
  std::cout << "\n";
  return run.status == aeroform::RunResult::Status::kComplete ? 0 : 1;
}
