#include "engine/core/assets.h"

#include <cstdlib>

namespace aeroform {

std::string AssetsDir() {
  const char* env = std::getenv("AEROFORM_ASSETS");
  return env != nullptr && *env != '\0' ? env : AEROFORM_ASSETS_DIR;
}

}  // namespace aeroform
