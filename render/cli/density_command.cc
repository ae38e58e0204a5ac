#include "render/cli/density_command.h"

#include <iostream>

#include "engine/io/files.h"
#include "render/cli/common.h"

namespace aeroform::cli {

int Density(const run::DensityQuery& query) {
  try {
    const auto answer = run::DensityJson(query);
    if (!answer.ok()) {
      for (const Diagnostic& d : answer.diagnostics) std::cerr << "aeroform density: " << d.message << "\n";
      return kExitBadInput;
    }
    std::cout << answer.value->dump(2) << "\n";
  } catch (const IoError& e) {
    std::cerr << "aeroform density: " << e.what() << "\n";
    return kExitIo;
  }
  return kExitOk;
}

}  // namespace aeroform::cli
